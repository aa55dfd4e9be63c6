// Case files: round trips, defaults, one row per validation rule, unknown keys, schema
// migration and --set overrides.
#include <QtTest/QtTest>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/case_json.hpp"
#include "core/model/errors.hpp"

using namespace shellsph;

namespace {

// A small valid case that names every kind of cross-reference (probe, line, reaction, curve).
const char* kBase = R"({
  "schema": 1, "name": "base",
  "geometry": {"type": "plate", "portion": "quarter", "thickness": 0.1},
  "discretisation": {"spacing": 0.05},
  "supports": [{"edge": "x_min", "type": "symmetry"}, {"edge": "x_max", "type": "clamped"}],
  "loads": [{"type": "pressure", "magnitude": 1e6}],
  "analysis": {"type": "static", "nonlinear": false},
  "outputs": {"probes": [{"name": "centre", "location": [0, 0, 0]}],
              "lines": [{"name": "diag", "from": [0, 0], "to": [0.5, 0.5]}],
              "reactions": ["x_max"]},
  "references": [{"name": "w", "probe": "centre", "component": "uz", "expected": -1e-3}],
  "reference_curves": [{"name": "c", "target": "line:diag", "component": "uz",
                        "x": [0, 1], "y": [0, 1]}]
})";

// A case with a non-default value in every field, to prove the round trip is total.
Case all_fields_case() {
  Case c;
  c.name = "every_field";
  c.description = "non-default \"quoted\" text\nwith a newline";
  // (the mesh fields' round trip: tests/io/test_mesh_case.cpp, which has a file to read)
  GeometrySpec& g = c.geometry;
  g.type = GeometryType::Cylinder, g.portion = Portion::Half, g.thickness = 0.0123;
  g.size_x = 2.5, g.size_y = 3.5, g.radius = 7.62, g.length = 15.24, g.half_angle_deg = 33.3;
  g.bottom_radius = 0.06, g.top_radius = 0.03, g.height = 0.02;
  c.material = {2.068e10, 0.1234, 5766.55, 0.8};
  c.discretisation = {0.1 / 3.0, 11, 13, 3, 2.7, StressPointLayout::CellCentres, 0.2, 42};
  c.supports = {{"x_min", SupportType::PrescribedVelocity, {0.1, -0.2, 1e-17}, true, true},
                {"phi_max", SupportType::SimplySupportedSoft, {0, 0, 0}, false, false}};
  LoadSpec gravity;
  gravity.type = LoadType::Gravity;
  gravity.direction = {0, 0, -9.80665};
  gravity.time_function = TimeFunction::Ramp;
  gravity.ramp_time = 1e-4;
  c.loads = {gravity,
             {LoadType::Pressure, -4.1369e6, true, {0, 0, 0}, {0, 0, 0}, TimeFunction::Step, 0}};
  c.analysis = {AnalysisType::Dynamic,
                true,
                2.5e-3,
                0.7,
                1e-8,
                4.0,
                StaticMethod::Implicit,
                0.3,
                1e-6,
                1e-9,
                12345,
                7,
                PathFollowing::Riks,
                solve::LinearSolver::Direct,
                RebuildTrigger::Displacement,
                100,
                0.25,
                0.1};
  c.outputs.probes = {{"A", {3.81, 0, 7.62}},
                      {"B", {3.81, 7.62 * std::sin(0.58), 7.62 * std::cos(0.58)}}};
  c.outputs.lines = {{"AB", {3.81, 0}, {3.81, 33.3}, 17}};
  c.outputs.reactions = {"x_min"};
  c.outputs.frame_interval = 1e-4;
  c.outputs.frame_every_steps = 50;
  c.outputs.history = false;
  c.references = {
      {"B vertical", "B", Component::Uy, Measure::TimeOfMin, 1e-4, 2e-4, -0.09184, 0.02, "src"},
      {"pull", "x_min", Component::Fz, Measure::Max, 0, 0, 1e3, 0.5, ""}};
  c.reference_curves = {
      {"AB Mindlin", "line:AB", Component::Umag, {0, 0.5, 1.0}, {1e-3, -2e-3, 0.1}, "b"},
      {"pull", "reaction:x_min", Component::Fz, {0, 1}, {-1, 1}, ""}};
  return c;
}

}  // namespace

class TestCaseJson : public QObject {
  Q_OBJECT

 private slots:
  void round_trip_is_exact() {
    const Case c = all_fields_case();
    validate_case(c);
    const std::string text = case_to_json(c);
    const Case back = case_from_json(text);
    QCOMPARE(case_to_json(back), text);
    // Spot checks that the values, not only the text, survive.
    QCOMPARE(back.discretisation.spacing, 0.1 / 3.0);
    QCOMPARE(back.supports[0].velocity[2], 1e-17);
    QCOMPARE(back.geometry.type, GeometryType::Cylinder);
    QCOMPARE(back.analysis.type, AnalysisType::Dynamic);
    QCOMPARE(back.references[0].measure, Measure::TimeOfMin);
    QCOMPARE(back.reference_curves[0].y[2], 0.1);
    QCOMPARE(back.description, c.description);
    QCOMPARE(back.discretisation.jitter_seed, 42u);
    // The keys that apply are written (a few in each section), the others left out: this
    // dynamic cylinder has no plate or cone sizes, no static settings, no frame step count.
    for (const char* key : {"\"half_angle_deg\"", "\"rotary_inertia_scale\"", "\"frame_interval\"",
                            "\"jitter_seed\"", "\"radial_free\"", "\"window_from\""})
      QVERIFY2(text.find(key) != std::string::npos, key);
    for (const char* key : {"\"size_x\"", "\"bottom_radius\"", "\"static_method\"", "\"zeta\"",
                            "\"frame_every_steps\"", "\"load_steps\""})
      QVERIFY2(text.find(key) == std::string::npos, key);
  }

  // A written file holds only the keys that apply to its shape, analysis, method and load types
  // (plus schema and name); reading it back gives the same case for those keys.
  void written_files_hold_only_what_applies() {
    Case c;
    c.name = "plate";
    c.loads.push_back({});
    c.loads[0].magnitude = 1e3;
    const std::string text = case_to_json(c);
    for (const char* key : {"\"schema\"", "\"name\"", "\"size_x\"", "\"thickness\"", "\"zeta\"",
                            "\"magnitude\"", "\"frame_every_steps\""})
      QVERIFY2(text.find(key) != std::string::npos, key);
    for (const char* key :
         {"\"radius\"", "\"bottom_radius\"", "\"half_angle_deg\"", "\"end_time\"", "\"load_steps\"",
          "\"ramp_time\"", "\"location\"", "\"frame_interval\"", "\"rebuild_interval\"",
          "\"jitter_seed\"", "\"description\"", "\"supports\""})
      QVERIFY2(text.find(key) == std::string::npos, key);
    // The implicit method: no explicit-step keys, the load steps instead.
    c.analysis.static_method = StaticMethod::Implicit;
    c.analysis.load_steps = 4;
    const std::string implicit = case_to_json(c);
    QVERIFY(implicit.find("\"dt_safety\"") == std::string::npos);
    QVERIFY(implicit.find("\"zeta\"") == std::string::npos);
    const Case back = case_from_json(implicit);
    QCOMPARE(back.analysis.static_method, StaticMethod::Implicit);
    QCOMPARE(back.analysis.load_steps, 4);
    QCOMPARE(case_to_json(back), implicit);
  }

  void missing_keys_take_the_struct_defaults() {
    Case expected;
    expected.name = "d";
    const Case c = case_from_json(R"({"name": "d"})");
    QCOMPARE(case_to_json(c), case_to_json(expected));
    const Case d = case_from_json(R"({"schema": 1, "name": "d", "geometry": {}, "outputs": {}})");
    QCOMPARE(case_to_json(d), case_to_json(expected));
  }

  void write_case_replaces_the_file_atomically() {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "shellsph_test_case_json";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "c.json").string();
    write_case(file, all_fields_case());
    Case c = read_case(file);
    c.name = "second";
    write_case(file, c);
    QCOMPARE(read_case(file).name, std::string("second"));
    int entries = 0;
    for (auto& e : std::filesystem::directory_iterator(dir)) entries += e.is_regular_file();
    QCOMPARE(entries, 1);  // no temporary left behind
    QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                             write_case((dir / "no/such/dir/c.json").string(), c));
    std::filesystem::remove_all(dir);
  }

  void errors_name_path_and_rule_data() {
    QTest::addColumn<QString>("setting");  // "--set" assignments separated by ';'
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("fragment");
    auto row = [](const char* tag, const char* set, const char* path, const char* fragment) {
      QTest::newRow(tag) << set << path << fragment;
    };
    row("name empty", "name=", "name", "non-empty name");
    row("name slash", "name=a/b", "name", "letters, digits");
    row("thickness <= 0", "geometry.thickness=-0.01", "geometry.thickness", "must be > 0 m");
    row("thickness thick", "geometry.thickness=0.3", "geometry.thickness", "at most half");
    row("thickness type", "geometry.thickness=[1]", "geometry.thickness", "expected a number");
    row("geometry type", "geometry.type=sphere", "geometry.type", "use one of: plate, cylinder");
    row("enum as text", "geometry.type=3", "geometry.type",
        "'3' is not allowed; use one of: plate");
    row("enum not string", "supports.0={\"edge\":\"x_min\",\"type\":3}", "supports.0.type",
        "expected a name, one of: free, clamped");
    row("size_x", "geometry.size_x=0", "geometry.size_x", "> 0");
    row("radius",
        "geometry.type=cylinder;geometry.portion=full;geometry.radius=-1;supports=[];"
        "outputs.probes=[];outputs.lines=[];outputs.reactions=[];references=[];reference_curves=[]",
        "geometry.radius", "must be > 0 m");
    row("cyl angle", "geometry.type=cylinder;geometry.half_angle_deg=190",
        "geometry.half_angle_deg", "(0, 180]");
    row("cyl 180 full", "geometry.type=cylinder;geometry.portion=full;geometry.half_angle_deg=180",
        "geometry.half_angle_deg", "straight edges would coincide");
    row("cone apex", "geometry.type=cone;geometry.portion=full;geometry.top_radius=0",
        "geometry.top_radius", "must be > 0 m");
    row("cap angle", "geometry.type=spherical_cap;geometry.half_angle_deg=95",
        "geometry.half_angle_deg", "(0, 90]");
    row("cap half", "geometry.type=spherical_cap;geometry.portion=half", "geometry.portion",
        "full or quarter");
    row("cone portion", "geometry.type=cone", "geometry.portion", "use full");
    row("cone height", "geometry.type=cone;geometry.portion=full;geometry.height=0",
        "geometry.height", "> 0");
    row("E", "material.youngs_modulus=0", "material.youngs_modulus", "> 0 Pa");
    row("nu high", "material.poisson_ratio=0.5", "material.poisson_ratio", "(-1, 0.5)");
    row("nu low", "material.poisson_ratio=-1", "material.poisson_ratio", "(-1, 0.5)");
    row("density", "material.density=-7800", "material.density", "> 0 kg/m^3");
    row("shear factor", "material.shear_factor=1.2", "material.shear_factor", "(0, 1]");
    row("spacing", "discretisation.spacing=0", "discretisation.spacing", "> 0 m");
    row("spacing coarse", "discretisation.spacing=0.4", "discretisation.spacing", "too coarse");
    row("spacing fine", "discretisation.spacing=1e-4", "discretisation.spacing",
        "particles is not allowed");
    row("count", "discretisation.count_u=1", "discretisation.count_u", "[2, 5000]");
    row("count int", "discretisation.count_v=2.5", "discretisation.count_v", "expected an integer");
    row("mls low", "discretisation.mls_order=0", "discretisation.mls_order", "1, 2, 3 or 4");
    row("mls high", "discretisation.mls_order=5", "discretisation.mls_order", "1, 2, 3 or 4");
    row("support factor", "discretisation.support_factor=0.5", "discretisation.support_factor",
        "[1, 8]");
    row("jitter", "discretisation.jitter=0.5", "discretisation.jitter", "[0, 0.45]");
    row("seed", "discretisation.jitter_seed=-1", "discretisation.jitter_seed",
        "non-negative integer");
    row("shear alpha", "discretisation.shear_stabilization=2", "discretisation.shear_stabilization",
        "-1 (automatic) or in [0, 1]");
    row("layout", "discretisation.stress_points=gauss", "discretisation.stress_points",
        "cell_centres, gauss_2x2");
    row("edge", "supports.0.edge=rim", "supports.0.edge", "edges: x_min, x_max, y_min, y_max");
    row("edge twice", "supports.1.edge=x_min", "supports.1.edge", "already has a support");
    row("support type", "supports.0.type=fixed", "supports.0.type", "clamped");
    row("radial free", "supports.0.radial_free=true", "supports.0.radial_free",
        "only prescribed_velocity");
    row("velocity static", "supports.0.type=prescribed_velocity", "supports.0.type",
        "static analysis");
    row("velocity finite",
        "analysis.type=dynamic;supports.0.type=prescribed_velocity;supports.0.velocity=[0,0,1e400]",
        "supports.0.velocity.2", "beyond the range of a double");
    row("velocity size", "supports.0.velocity=[0,0]", "supports.0.velocity", "list of 3 numbers");
    row("cap sym edge", "geometry.type=spherical_cap;geometry.portion=full;supports.0.edge=sym_x",
        "supports.0.edge", "edges: rim");
    row("pressure zero", "loads.0.magnitude=0", "loads.0.magnitude", "0 is not allowed");
    row("gravity zero", "loads.0.type=gravity", "loads.0.direction", "acceleration vector");
    row("point force zero", "loads.0.type=point_force", "loads.0.direction", "force vector");
    row("follower gravity",
        "loads.0.type=gravity;loads.0.direction=[0,0,-9.8];loads.0.follower=true;analysis."
        "nonlinear=true",
        "loads.0.follower", "only pressure and point_force follow");
    row("follower linear", "loads.0.follower=true", "loads.0.follower", "linear analysis");
    row("ramp time", "loads.0.time_function=ramp", "loads.0.ramp_time", "a ramp needs a duration");
    row("ramp negative", "loads.0.time_function=ramp;loads.0.ramp_time=-1", "loads.0.ramp_time",
        ">= 0 s");
    row("end time", "analysis.type=dynamic;analysis.end_time=0", "analysis.end_time", "> 0 s");
    row("dt safety", "analysis.dt_safety=1.6", "analysis.dt_safety", "(0, 1]");
    row("dt safety 1.8", "analysis.dt_safety=1.8", "analysis.dt_safety", "(0, 1]");
    row("dt safety 0", "analysis.dt_safety=0", "analysis.dt_safety", "(0, 1]");
    row("dt override", "analysis.dt_override=-1", "analysis.dt_override", "0 (computed) or > 0 s");
    row("rotary", "analysis.rotary_inertia_scale=0.5", "analysis.rotary_inertia_scale",
        "0 (automatic) or >= 1");
    row("zeta", "analysis.zeta=1.5", "analysis.zeta", "[0, 1]");
    row("tol residual", "analysis.tol_residual=0", "analysis.tol_residual", "(0, 1)");
    row("tol kinetic", "analysis.tol_kinetic=1", "analysis.tol_kinetic", "(0, 1)");
    row("max steps", "analysis.max_steps=0", "analysis.max_steps", ">= 1");
    row("load steps", "analysis.static_method=implicit;analysis.load_steps=0",
        "analysis.load_steps", "[1, 100000]");
    row("static method", "analysis.static_method=newton", "analysis.static_method",
        "velocity_smoothing");
    row("rebuild interval", "analysis.rebuild=interval", "analysis.rebuild_interval", ">= 1");
    row("rebuild threshold", "analysis.rebuild=displacement", "analysis.rebuild_threshold", "> 0");
    row("energy tol", "analysis.energy_tolerance=0", "analysis.energy_tolerance", "(0, 1]");
    row("nonlinear type", "analysis.nonlinear=1", "analysis.nonlinear", "true or false");
    row("probe name", "outputs.probes.0.name=", "outputs.probes.0.name", "non-empty name");
    row("probe twice", "outputs.probes.1={\"name\":\"centre\"}", "outputs.probes.1.name",
        "used twice");
    row("probe off surface", "outputs.probes.0.location=[0,0,0.5]", "outputs.probes.0.location",
        "from the modelled surface");
    row("probe outside", "outputs.probes.0.location=[-0.3,0,0]", "outputs.probes.0.location",
        "from the modelled surface");
    row("line range", "outputs.lines.0.to=[0.5,0.7]", "outputs.lines.0.to.1",
        "must be in [0, 0.5]");
    row("line samples", "outputs.lines.0.samples=1", "outputs.lines.0.samples", "[2, 10000]");
    row("line degenerate", "outputs.lines.0.to=[0,0]", "outputs.lines.0.to", "two distinct ends");
    row("line size", "outputs.lines.0.from=[0,0,0]", "outputs.lines.0.from", "list of 2 numbers");
    row("reaction edge", "outputs.reactions.0=top", "outputs.reactions.0", "not an edge");
    row("reaction twice", "outputs.reactions.1=x_max", "outputs.reactions.1", "listed twice");
    row("frame interval", "analysis.type=dynamic;outputs.frame_interval=-1",
        "outputs.frame_interval", "0 (about 50 frames) or > 0 s");
    row("frame interval dyn", "analysis.type=dynamic;outputs.frame_interval=1",
        "outputs.frame_interval", "analysis.end_time");
    row("frame steps", "outputs.frame_every_steps=-5", "outputs.frame_every_steps",
        "0 (about 50 frames) or >= 1");
    row("ref probe", "references.0.probe=apex", "references.0.probe", "outputs.probes: centre");
    row("ref reaction", "references.0.component=fz", "references.0.probe",
        "outputs.reactions: x_max");
    row("ref component", "references.0.component=uw", "references.0.component", "ux, uy, uz");
    row("ref name", "references.0.name=", "references.0.name", "give the quantity a name");
    row("ref timed static", "references.0.measure=time_of_min", "references.0.measure",
        "static analysis");
    row("ref window",
        "references.0.measure=max;references.0.window_from=2;references.0.window_to=1",
        "references.0.window_to", ">= window_from");
    row("ref expected", "references.0.expected=0", "references.0.expected", "relative");
    row("ref tolerance", "references.0.tolerance=0", "references.0.tolerance", "(0, 1]");
    row("curve target", "reference_curves.0.target=probe:centre", "reference_curves.0.target",
        "history:PROBE");
    row("curve line", "reference_curves.0.target=line:AB", "reference_curves.0.target",
        "lines: diag");
    row("curve history", "reference_curves.0.target=history:apex", "reference_curves.0.target",
        "probes: centre");
    row("curve reaction", "reference_curves.0.target=reaction:y_min", "reference_curves.0.target",
        "outputs.reactions: x_max");
    row("curve comp line", "reference_curves.0.component=rx", "reference_curves.0.component",
        "use ux, uy, uz or umag");
    row("curve comp reaction", "reference_curves.0.target=reaction:x_max",
        "reference_curves.0.component", "use fx, fy or fz");
    row("curve sizes", "reference_curves.0.y=[0,1,2]", "reference_curves.0.y", "x has 2");
    row("curve short", "reference_curves.0.x=[0];reference_curves.0.y=[0]", "reference_curves.0.x",
        "at least 2");
    row("curve order", "reference_curves.0.x=[1,0]", "reference_curves.0.x.1", "increase strictly");
    row("curve number", "reference_curves.0.x=[0,\"a\"]", "reference_curves.0.x.1",
        "expected a number");
    row("unknown key", "geometry.thicknes=0.1", "geometry.thicknes", "did you mean 'thickness'?");
    row("unknown root", "refrences=[]", "refrences", "did you mean 'references'?");
    row("unknown far", "geometry.colour=red", "geometry.colour", "allowed here: type, portion");
    row("unknown in list", "supports.0.edje=x_min", "supports.0.edje", "did you mean 'edge'?");
    row("section type", "material=1", "material", "expected an object");
    row("list type", "supports={}", "supports", "expected a list");
    row("schema new", "schema=2", "schema", "newer");
    row("set syntax", "geometry.thickness", "--set", "PATH=VALUE");
    row("set empty segment", "geometry..thickness=1", "--set", "empty path segment");
    row("set index", "supports.5.type=free", "supports.5", "past the end");
    row("set not index", "supports.first.type=free", "supports.first", "not an index");
    row("set into scalar", "name.x=1", "name", "has no field 'x'");
  }

  void errors_name_path_and_rule() {
    QFETCH(QString, setting);
    QFETCH(QString, path);
    QFETCH(QString, fragment);
    std::vector<std::string> overrides;
    for (const QString& s : setting.split(';')) overrides.push_back(s.toStdString());
    try {
      case_from_json(kBase, overrides);
      QFAIL("accepted");
    } catch (const InputError& e) {
      const QString what = QString::fromStdString(e.what());
      QCOMPARE(QString::fromStdString(e.path()), path);
      QVERIFY2(what.contains(fragment), qPrintable(what));
    }
  }

  void base_case_is_valid_and_overrides_apply() {
    const Case c = case_from_json(
        kBase, {"geometry.thickness=0.01", "discretisation.count_u=11", "supports.0.type=free",
                "supports.2.edge=y_max", "name=123", "analysis.nonlinear=true"});
    QCOMPARE(c.geometry.thickness, 0.01);
    QCOMPARE(c.discretisation.count_u, 11);
    QCOMPARE(c.supports[0].type, SupportType::Free);
    QCOMPARE(c.supports.size(), std::size_t(3));
    QCOMPARE(c.supports[2].edge, std::string("y_max"));
    QCOMPARE(c.supports[2].type, SupportType::Clamped);  // appended element takes the defaults
    QCOMPARE(c.name, std::string("123"));                // a string field stays a string
    QVERIFY(c.analysis.nonlinear);
    QCOMPARE(case_from_json(kBase).geometry.thickness, 0.1);
  }

  void malformed_text_is_an_input_error() {
    for (const char* text : {"", "{", "[1, 2]", "{\"name\": \"x\",}", "\"case\""}) {
      try {
        case_from_json(text, {}, "my.json");
        QFAIL(text);
      } catch (const InputError& e) {
        QCOMPARE(e.path(), std::string("my.json"));
      }
    }
    QVERIFY_THROWS_EXCEPTION(InputError, read_case("/nonexistent/case.json"));
  }

  void schema_0_migrates_and_newer_is_refused() {
    const Case c = case_from_json(R"({"schema": 0, "name": "old",
      "geometry": {"type": "plate"}, "material": {"thickness": 0.02, "density": 1000}})");
    QCOMPARE(c.schema, 1);
    QCOMPARE(c.geometry.thickness, 0.02);
    QCOMPARE(c.material.density, 1000.0);
    QVERIFY(case_to_json(c).find("\"schema\": 1") != std::string::npos);
    try {
      case_from_json(R"({"schema": 0, "name": "old", "geometry": {"thickness": 0.01},
        "material": {"thickness": 0.02}})");
      QFAIL("accepted two thicknesses");
    } catch (const InputError& e) {
      QCOMPARE(e.path(), std::string("material.thickness"));
    }
    // Schema 1 has no material.thickness: the migration is the only way in.
    try {
      case_from_json(R"({"schema": 1, "name": "x", "material": {"thickness": 0.02}})");
      QFAIL("accepted");
    } catch (const InputError& e) {
      QCOMPARE(e.path(), std::string("material.thickness"));
    }
    try {
      case_from_json(R"({"schema": 7, "name": "future"})");
      QFAIL("accepted");
    } catch (const InputError& e) {
      QVERIFY(std::string(e.what()).find("upgrade ShellSPH") != std::string::npos);
    }
  }

  void edit_distance_is_levenshtein() {
    QCOMPARE(edit_distance("", ""), 0);
    QCOMPARE(edit_distance("kitten", "sitting"), 3);
    QCOMPARE(edit_distance("thicknes", "thickness"), 1);
    QCOMPARE(edit_distance("abc", ""), 3);
    QCOMPARE(edit_distance("spacnig", "spacing"), 2);
  }

  void shipped_cases_load_and_are_canonical() {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(SHELLSPH_SOURCE_DIR "/cases")) {
      if (entry.path().extension() != ".json") continue;
      const std::string file = entry.path().string();
      const Case c = read_case(file);
      std::ifstream in(file);
      std::ostringstream text;
      text << in.rdbuf();
      // Shipped cases are in canonical form (the keys that apply, in schema order). After a hand
      // edit, rewrite them with
      // SHELLSPH_REWRITE_CASES=1 ctest -R io_case_json (write_case keeps the values exactly).
      if (qEnvironmentVariableIsSet("SHELLSPH_REWRITE_CASES")) write_case(file, c);
      QVERIFY2(
          case_to_json(c) == text.str() || qEnvironmentVariableIsSet("SHELLSPH_REWRITE_CASES"),
          qPrintable(
              "not in canonical form (rewrite: SHELLSPH_REWRITE_CASES=1 ctest -R io_case_json): " +
              QString::fromStdString(file)));
      QCOMPARE(c.name, entry.path().stem().string());
      QVERIFY(!c.description.empty());
      ++count;
    }
    QVERIFY(count >= 5);
  }

  // The reference values copied into the cases agree with the reference curves copied beside
  // them (two transcriptions of docs/benchmarks.md checked against each other).
  void shipped_references_agree_with_their_curves() {
    const Case cap = read_case(SHELLSPH_SOURCE_DIR "/cases/spherical_cap.json");
    const ReferenceCurve& h = cap.reference_curves.at(0);
    for (const ReferenceValue& r : cap.references) {
      double best = 1e300, when = 0;
      for (std::size_t k = 0; k < h.x.size(); ++k)
        if (h.x[k] >= r.window_from && h.x[k] <= r.window_to && h.y[k] < best)
          best = h.y[k], when = h.x[k];
      // The curve is sampled every 20 us: its minimum lies within one sample of the true time,
      // and its value within the reference tolerance.
      if (r.measure == Measure::Min)
        QVERIFY2(std::abs(best - r.expected) <= r.tolerance * std::abs(r.expected), r.name.c_str());
      else
        QVERIFY2(std::abs(when - r.expected) <= h.x[1] - h.x[0], r.name.c_str());
    }
    const Case plate = read_case(SHELLSPH_SOURCE_DIR "/cases/clamped_plate.json");
    const double d = plate.geometry.thickness, nu = plate.material.poisson_ratio;
    const double D = plate.material.youngs_modulus * d * d * d / (12 * (1 - nu * nu));
    const double q = plate.loads.at(0).magnitude, a = plate.geometry.size_x;
    QCOMPARE(plate.references.at(0).expected, -0.0015046 * q * a * a * a * a / D);
    const Case roof = read_case(SHELLSPH_SOURCE_DIR "/cases/scordelis_lo_roof.json");
    QCOMPARE(roof.reference_curves.at(0).y.back(), roof.references.at(0).expected);  // AB ends at B
    QCOMPARE(roof.reference_curves.at(1).y.back(), roof.references.at(1).expected);  // CA ends at A
    QCOMPARE(roof.reference_curves.at(0).x.back(), roof.geometry.radius * 40 * M_PI / 180);
  }

  void edges_per_geometry() {
    Case c;
    GeometrySpec& g = c.geometry;
    g.type = GeometryType::SphericalCap;
    QCOMPARE(edge_names(c), (std::vector<std::string>{"rim"}));
    g.portion = Portion::Quarter;
    QCOMPARE(edge_names(c), (std::vector<std::string>{"rim", "sym_x", "sym_y"}));
    g.type = GeometryType::Cone;
    QCOMPARE(edge_names(c), (std::vector<std::string>{"bottom", "top"}));
    g.type = GeometryType::Cylinder;
    QCOMPARE(edge_names(c), (std::vector<std::string>{"x_min", "x_max", "phi_min", "phi_max"}));
  }
};

QTEST_GUILESS_MAIN(TestCaseJson)
#include "test_case_json.moc"
