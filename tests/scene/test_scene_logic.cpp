// Scene logic without rendering: field values and names, display units, plot builders
// ("only what the case has"), and what a Scene reports it shows (warp factor, colour range,
// annotations). Expected values come from the closed-form synthetic fields, not from the code.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>

#include "core/model/errors.hpp"
#include "tests/scene/synthetic.hpp"
#include "ui/scene/display_model.hpp"
#include "ui/scene/plots.hpp"
#include "ui/scene/scene.hpp"
#include "ui/scene/section.hpp"

using namespace shellsph;
using namespace shellsph::scene;

namespace {
// The scene's scalar bar among the renderer's props (nullptr when it has none).
vtkScalarBarActor* scalar_bar(vtkRenderer* renderer) {
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal();
  for (vtkProp* p = props->GetNextProp(); p; p = props->GetNextProp())
    if (auto* bar = vtkScalarBarActor::SafeDownCast(p)) return bar;
  return nullptr;
}

// The synthetic plate's last frame with both signs: w in [-0.02, 0], one corner lifted to
// +0.005; shown as uz without mirroring.
Frame two_signed_frame(const testing::SyntheticRun& s, SceneOptions& o) {
  Frame f = s.run.frames.back();
  f.displacement[0][2] = 0.005;
  o.field.field = Field::DisplacementZ;
  o.mirror = false;
  return f;
}
}  // namespace

class SceneLogic : public QObject {
  Q_OBJECT
 private slots:
  void field_values_follow_the_frame() {
    const auto s = testing::plate_run(11, 3);
    const Frame& f = s.run.frames.back();
    const auto uz = field_values(f, {Field::DisplacementZ});
    const auto um = field_values(f, {Field::DisplacementMagnitude});
    const auto ry = field_values(f, {Field::RotationY});
    const int centre = 5 + 11 * 5;
    QCOMPARE(uz[centre], -0.02);  // w = -w0 cos(0) cos(0) at the last frame (ramp = 1)
    QCOMPARE(um[centre], 0.02);
    QCOMPARE(ry[centre], 0.0);  // slope zero at the centre
    const auto vm_mid = field_values(f, {Field::VonMises, ShellSurface::Mid});
    const auto vm_top = field_values(f, {Field::VonMises, ShellSurface::Top});
    QCOMPARE(vm_mid[centre], 0.0);
    QVERIFY(vm_top[centre] > 1e8);
  }
  void missing_field_is_an_input_error() {
    Frame f;
    f.displacement = {{0, 0, 0}};
    QVERIFY_THROWS_EXCEPTION(InputError, field_values(f, {Field::VonMises, ShellSurface::Top}));
  }
  void field_names_round_trip_and_errors_list_allowed() {
    for (Field fl : all_fields()) QCOMPARE(field_from_string(field_info({fl}).key), fl);
    try {
      field_from_string("stress");
      QFAIL("no exception");
    } catch (const InputError& e) {
      QCOMPARE(QString::fromStdString(e.path()), QString("--field"));
      QVERIFY(std::string(e.what()).find("von_mises") != std::string::npos);
    }
    QCOMPARE(field_info({Field::VonMises, ShellSurface::Top}).title(),
             std::string("von Mises stress (top) [Pa]"));
    QCOMPARE(camera_view_from_string("side"), CameraView::Right);
    QVERIFY_THROWS_EXCEPTION(InputError, camera_view_from_string("diagonal"));
  }
  void display_units_pick_prefixes() {
    QCOMPARE(display_unit("m", 0.02).unit, std::string("mm"));
    QCOMPARE(display_unit("m", 0.02).scale, 1000.0);
    QCOMPARE(display_unit("m", 3.0).unit, std::string("m"));
    QCOMPARE(display_unit("m", 3000.0).unit, std::string("m"));  // lengths never in km
    QCOMPARE(display_unit("Pa", 2.8e8).unit, std::string("MPa"));
    QCOMPARE(display_unit("Pa", 0.5).unit, std::string("Pa"));  // stresses never in mPa
    QCOMPARE(display_unit("N m/m", 1500.0).unit, std::string("kN m/m"));
    QCOMPARE(display_unit("m", 0.0).unit, std::string("m"));
  }
  void ranges_over_frame_and_run() {
    const auto s = testing::plate_run(11, 3);
    const auto last = field_range(s.run.frames.back(), {Field::DisplacementZ});
    QCOMPARE(last.first, -0.02);
    const auto first = field_range(s.run.frames.front(), {Field::DisplacementZ});
    QCOMPARE(first.first, 0.0);  // ramp starts at zero
    QCOMPARE(first.second, 0.0);
    const auto all = field_range(s.run.frames, {Field::DisplacementZ});
    QCOMPARE(all.first, -0.02);
  }

  void history_plot_has_reference_only_when_defined() {
    const auto s = testing::plate_run(11, 3);
    const PlotSpec centre = history_plot(s.run, "centre");
    QCOMPARE(centre.series.size(), std::size_t(2));
    QVERIFY(centre.series[1].reference);
    QCOMPARE(centre.x_title, std::string("Time [ms]"));
    QCOMPARE(centre.y_title, std::string("Displacement z [mm]"));
    QCOMPARE(centre.series[0].y.back(), -20.0);  // mm
    const PlotSpec quarter = history_plot(s.run, "quarter");
    QCOMPARE(quarter.series.size(), std::size_t(1));  // no reference curve for this probe
  }
  void plots_the_case_lacks_are_errors() {
    const auto s = testing::plate_run(11, 3, false, false);
    QVERIFY_THROWS_EXCEPTION(InputError, history_plot(s.run, "centre"));  // no probes
    QVERIFY_THROWS_EXCEPTION(InputError, line_plot(s.run, "CA"));
    QVERIFY_THROWS_EXCEPTION(InputError, line_plot(s.run, "AB", 7));  // only 3 frames
    RunResult empty;
    QVERIFY_THROWS_EXCEPTION(InputError, energy_plot(empty));
    QVERIFY_THROWS_EXCEPTION(InputError, convergence_plot(empty));
  }
  void convergence_plot_is_logarithmic_with_tolerance() {
    const auto s = testing::plate_run(11, 3);
    const PlotSpec p = convergence_plot(s.run);
    QVERIFY(p.log_y);
    QCOMPARE(p.series.size(), std::size_t(2));
    QCOMPARE(p.series[1].y.front(), 1e-4);
  }
  void validate_rejects_bad_series() {
    PlotSpec p{"t", "x [m]", "y [m]", false, true, {{"a", {1, 2}, {1, -1}}}, std::nullopt, ""};
    QVERIFY_THROWS_EXCEPTION(InputError, validate(p));  // y <= 0 on a log axis
    p.log_y = false;
    validate(p);
    p.series[0].y.pop_back();
    QVERIFY_THROWS_EXCEPTION(InputError, validate(p));
    p.series.clear();
    QVERIFY_THROWS_EXCEPTION(InputError, validate(p));
  }

  void auto_warp_scales_largest_displacement_to_fraction_of_size() {
    const auto s = testing::plate_run(11, 3);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    o.field.field = Field::DisplacementZ;
    o.mirror = false;  // the factor follows the displayed size: here the 1 m x 1 m plate alone
    scene.show(s.run.frames.back(), o);
    // 1 m x 1 m plate: 0.1 x sqrt(2) / 0.02 = 7.07, rounded down to the 1-2-5 series: 5
    QCOMPARE(scene.state().warp_factor, 5.0);
    QCOMPARE(scene.state().field_label, std::string("Displacement z [mm]"));
    QCOMPARE(scene.state().range_min, -0.02);  // w <= 0 everywhere: one-signed range [min, 0]
    QCOMPARE(scene.state().range_max, 0.0);
    QCOMPARE(scene.state().probe_markers, 2);
    // y_max is a symmetry edge: mirrored about y = 0.5 it lies inside the shape and gets none
    QCOMPARE(scene.state().support_glyphs, 4);
    o.mirror = true;
    scene.show(s.run.frames.back(), o);
    QCOMPARE(scene.state().mirror_copies, 2);
    QCOMPARE(scene.state().support_glyphs, 3);
    // Another displayed shape, another factor: 1 m x 2 m shown, 0.1 x sqrt(5) / 0.02 = 11.2
    QCOMPARE(scene.state().warp_factor, 10.0);
    o.warp.mode = WarpMode::True;
    scene.show(s.run.frames.back(), o);
    QCOMPARE(scene.state().warp_factor, 1.0);
  }
  void whole_run_and_user_ranges() {
    const auto s = testing::plate_run(11, 3);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;  // displacement magnitude: non-negative, viridis
    scene.show(s.run.frames[1], o);
    const double mid = scene.state().range_max;
    QVERIFY(mid < 0.02 && mid > 0.0);
    o.range.mode = RangeMode::WholeRun;
    scene.show(s.run.frames[1], o, &s.run);
    QCOMPARE(scene.state().range_max, 0.02);
    o.range = {RangeMode::User, 0.001, 0.005};
    scene.show(s.run.frames[1], o);
    QCOMPARE(scene.state().range_min, 0.001);
    QCOMPARE(scene.state().range_max, 0.005);
  }
  void no_annotations_when_the_case_has_none() {
    const auto s = testing::plate_run(11, 3, false, false);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    scene.show(s.run.frames.back(), SceneOptions{});
    QCOMPARE(scene.state().probe_markers, 0);
    QCOMPARE(scene.state().support_glyphs, 0);
  }
  void mismatched_frame_is_rejected() {
    const auto s = testing::plate_run(11, 3);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    Frame wrong = s.run.frames.back();
    wrong.displacement.pop_back();
    QVERIFY_THROWS_EXCEPTION(InputError, scene.show(wrong, SceneOptions{}));
  }
  // Item 1: one factor per run, true scale for large displacements, no jumps in playback.
  void auto_warp_rule() {
    QCOMPARE(auto_warp_factor(0.02, std::sqrt(2.0)), 5.0);  // 7.07 -> 5
    QCOMPARE(auto_warp_factor(1e-4, 1.0), 1000.0);          // 1000 exactly
    QCOMPARE(auto_warp_factor(3e-4, 1.0), 200.0);           // 333 -> 200
    QCOMPARE(auto_warp_factor(0.051, 0.146), 1.0);          // cone inversion: true scale
    QCOMPARE(auto_warp_factor(0.0146, 0.146), 1.0);         // exactly 10 %: true scale
    QCOMPARE(auto_warp_factor(0.0, 1.0), 1.0);              // nothing moves
  }
  void auto_warp_is_one_factor_for_the_whole_run() {
    const auto s = testing::plate_run(11, 5);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    o.mirror = false;
    std::vector<double> factors;
    for (const Frame& f : s.run.frames) {  // playback: frame amplitudes 0 .. 0.02 m
      scene.show(f, o, &s.run);
      factors.push_back(scene.state().warp_factor);
      QCOMPARE(scene.state().warp_basis, std::string("run"));
    }
    for (double f : factors) QCOMPARE(f, 5.0);
    // A live run (frames arriving one by one, run not passed): the factor never increases.
    Scene live(renderer);
    live.set_model(s.model, s.run);
    double previous = 1e300;
    for (std::size_t k = 1; k < s.run.frames.size(); ++k) {
      live.show(s.run.frames[k], o);
      QVERIFY(live.state().warp_factor <= previous);
      previous = live.state().warp_factor;
    }
    QCOMPARE(previous, 5.0);
  }
  // Item 3: the quarter plate mirrored about x = 0 and y = 0 reproduces the closed-form fields
  // of the whole plate at the mirrored points (independent reference: full_plate_fields).
  void mirror_reproduces_the_full_plate_fields() {
    const auto s = testing::quarter_plate_run(11);
    const auto planes = symmetry_planes(s.model, s.run.input.supports);
    QCOMPARE(planes.size(), std::size_t(2));
    QCOMPARE(QString::fromStdString(planes[0].description), QString("x = 0"));
    QCOMPARE(QString::fromStdString(planes[1].description), QString("y = 0"));
    const DisplayModel d = make_display_model(s.model, s.run.input.supports, true);
    QCOMPARE(d.copies.size(), std::size_t(4));
    QCOMPARE(d.position.size(), 4 * s.model.particles.size());
    const Frame& f = s.run.frames.back();
    const std::vector<Field> fields = {Field::DisplacementX, Field::DisplacementZ, Field::RotationX,
                                       Field::RotationY,     Field::MembraneN11,   Field::MomentM11,
                                       Field::MomentM12,     Field::ShearQ1};
    int checked_negative_x = 0;
    for (Field fl : fields) {
      const std::vector<double> v = displayed_values(d, f, {fl});
      for (std::size_t i = 0; i < d.position.size(); ++i) {
        const Vec3& x = d.position[i];
        const auto ref = testing::full_plate_fields(x[0], x[1]);
        double expected = 0;
        switch (fl) {
          case Field::DisplacementX:
            expected = ref.displacement[0];
            break;
          case Field::DisplacementZ:
            expected = ref.displacement[2];
            break;
          case Field::RotationX:
            expected = ref.rotation[0];
            break;
          case Field::RotationY:
            expected = ref.rotation[1];
            break;
          case Field::MembraneN11:
            expected = ref.membrane[0];
            break;
          case Field::MomentM11:
            expected = ref.moment[0];
            break;
          case Field::MomentM12:
            expected = ref.moment[2];
            break;
          default:
            expected = ref.shear[0];
            break;
        }
        const double scale = std::max(1e-12, std::abs(expected));
        if (std::abs(v[i] - expected) > 1e-9 * scale + 1e-15) {
          QFAIL(qPrintable(QString("field %1 at (%2, %3): %4, expected %5")
                               .arg(QString::fromStdString(field_info({fl}).key))
                               .arg(x[0])
                               .arg(x[1])
                               .arg(v[i])
                               .arg(expected)));
        }
        checked_negative_x += x[0] < -1e-9 && fl == Field::MomentM12;
      }
    }
    QVERIFY(checked_negative_x > 50);
    // The mirrored local frame stays right-handed and continuous: here it is (x, y, z) everywhere.
    for (std::size_t i = 0; i < d.position.size(); ++i) {
      QVERIFY(std::abs(d.tangent1[i][0] - 1) < 1e-12);
      QVERIFY(std::abs(d.tangent2[i][1] - 1) < 1e-12);
      QVERIFY(std::abs(d.normal[i][2] - 1) < 1e-12);
    }
    // No mirror: the model only.
    QCOMPARE(make_display_model(s.model, s.run.input.supports, false).copies.size(),
             std::size_t(1));
  }
  void scene_reports_the_mirror_and_extrema() {
    const auto s = testing::quarter_plate_run(11);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    o.field.field = Field::DisplacementX;  // odd in x: the full shape has both signs
    scene.show(s.run.frames.back(), o, &s.run);
    QCOMPARE(scene.state().mirror_copies, 4);
    QCOMPARE(scene.state().mirror_planes.size(), std::size_t(2));
    QCOMPARE(scene.state().support_glyphs, 2);  // the clamped edges; symmetry edges are inside
    QVERIFY(std::abs(scene.state().max_value - 0.004) < 1e-4);
    QVERIFY(std::abs(scene.state().min_value + 0.004) < 1e-4);
    QCOMPARE(scene.state().range_min, scene.state().min_value);  // both signs: the data range
    QCOMPARE(scene.state().range_max, scene.state().max_value);
    QVERIFY(scene.state().max_at.hit && scene.state().max_at.copy == 0);  // modelled part first
    QVERIFY(scene.state().min_at.copy > 0);
    // value_at: the displayed point nearest to a world point, with the field value.
    const PickedValue p = scene.value_at(scene.state().max_at.position);
    QCOMPARE(p.particle, scene.state().max_at.particle);
    QCOMPARE(p.value, scene.state().max_value);
    QVERIFY(p.text.find("ux = ") == 0);
    o.mirror = false;
    scene.show(s.run.frames.back(), o, &s.run);
    QCOMPARE(scene.state().mirror_copies, 1);
    QCOMPARE(scene.state().range_min, 0.0);  // the quarter alone: ux >= 0, one-signed
  }
  // Item 4: a mirrored extremum is marked on the copy nearest the camera (the one in sight), not
  // always on the modelled part. ux = u0 sin(2 pi x / L) is largest along x = L/4 on the two
  // copies with x > 0, equal there (y -> -y keeps ux); seen from -y (front) the y < 0 copy is
  // nearer, from +y (back) the modelled part.
  void extremum_markers_sit_on_the_copy_in_sight() {
    const auto s = testing::quarter_plate_run(11);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    o.field.field = Field::DisplacementX;
    scene.show(s.run.frames.back(), o, &s.run);
    scene.reset_camera(CameraView::Front);
    const PickedValue front_max = scene.state().max_marker;
    QVERIFY(front_max.hit);
    QCOMPARE(front_max.value, scene.state().max_value);
    QVERIFY(front_max.position[1] < -0.4);  // the near edge y = -L/2 of the mirrored copy
    QVERIFY(front_max.copy > 0);
    QVERIFY(scene.state().min_marker.position[1] < -0.4);
    QCOMPARE(scene.state().min_marker.value, scene.state().min_value);
    scene.reset_camera(CameraView::Back);
    QVERIFY(scene.state().max_marker.position[1] > 0.4);
    QCOMPARE(scene.state().max_marker.copy, 0);
    // The same particle of the model either way (a copy of the same extremum).
    QVERIFY(std::abs(scene.state().max_marker.reference[0] - front_max.reference[0]) < 1e-12);
    o.show_extrema = false;
    scene.show(s.run.frames.back(), o, &s.run);
    QVERIFY(!scene.state().max_marker.hit);
  }
  // A probe off the symmetry planes of a quarter model is on every mirrored copy: its marker
  // and label sit on the copy nearest the camera (front view: the y < 0 copy; back view: the
  // modelled part), always the probe's own particle. A probe on both planes (the centre) has
  // all its copies at one point: the modelled part's.
  void probe_markers_sit_on_the_copy_in_sight() {
    auto s = testing::quarter_plate_run(11);
    const int n = 11, q = 8 * n + 5;  // particle (0.25, 0.4)
    s.run.probes.push_back({"Q", q, s.model.particles.position[q]});
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    o.field.field = Field::DisplacementZ;
    scene.show(s.run.frames.back(), o, &s.run);
    QCOMPARE(scene.state().mirror_copies, 4);
    QCOMPARE(scene.state().probe_markers, 2);
    QCOMPARE(int(scene.state().probe_marker_at.size()), 2);
    scene.reset_camera(CameraView::Front);
    const PickedValue front = scene.state().probe_marker_at[1];
    QVERIFY(front.hit);
    QCOMPARE(front.particle, q);
    QVERIFY(front.copy > 0);
    QVERIFY(std::abs(front.reference[1] + 0.4) < 1e-12);  // the near copy, y = -0.4
    QVERIFY(std::abs(std::abs(front.reference[0]) - 0.25) < 1e-12);
    QCOMPARE(scene.state().probe_marker_at[0].copy, 0);  // the centre: one point, copy 0
    QCOMPARE(scene.state().probe_marker_at[0].particle, 0);
    scene.reset_camera(CameraView::Back);
    const PickedValue back = scene.state().probe_marker_at[1];
    QCOMPARE(back.particle, q);
    QVERIFY(std::abs(back.reference[1] - 0.4) < 1e-12);
    QVERIFY(std::abs(back.reference[0] - 0.25) < 1e-12);
    QCOMPARE(back.copy, 0);
    // Re-placed on every render (the renderer's StartEvent), not only on a camera reset: the
    // camera turned to the front by hand.
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetFocalPoint(0, 0, 0);
    cam->SetPosition(0, -5, 1);
    renderer->InvokeEvent(vtkCommand::StartEvent);
    QVERIFY(scene.state().probe_marker_at[1].reference[1] < -0.39);
    o.show_probes = false;
    scene.show(s.run.frames.back(), o, &s.run);
    QCOMPARE(scene.state().probe_markers, 0);
    QVERIFY(scene.state().probe_marker_at.empty());
  }
  // Issue 18: the run's stability mode is shown like a frame, at its own amplitude (the
  // normalised mode at true scale; the run's automatic factor stays that of its frames) and
  // with its own colour range (not the run's, even for "whole run").
  void stability_mode_is_shown_with_its_own_scale_and_range() {
    auto s = testing::quarter_plate_run(11, 3);  // frames: uz <= 0, largest 20 mm
    testing::add_stability_mode(s, 0.2);         // mode: uz >= 0, largest 0.2 m
    QVERIFY(has_stability_mode(s.run));
    QCOMPARE(stability_mode_label(s.run.stability),
             std::string("Stability mode (unstable): lowest tangent eigenvalue -2.5 N/m"));
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    o.field.field = Field::DisplacementZ;
    o.range.mode = RangeMode::WholeRun;
    scene.show(s.run.frames.back(), o, &s.run);
    QVERIFY(!scene.state().stability_mode);
    const double run_factor = scene.state().warp_factor;
    QVERIFY(run_factor > 1.0);  // 20 mm on a 1.4 m (mirrored) plate is magnified
    scene.show(s.run.stability.mode, o, &s.run);
    QVERIFY(scene.state().stability_mode);
    QCOMPARE(scene.state().warp_basis, std::string("mode"));
    QCOMPARE(scene.state().warp_factor, 1.0);
    QCOMPARE(scene.state().range_min, 0.0);  // one-signed: the mode's [0, 0.2], not the run's
    QVERIFY(std::abs(scene.state().range_max - 0.2) < 1e-12);
    scene.show(s.run.frames.back(), o, &s.run);  // back to the frames: the same factor
    QCOMPARE(scene.state().warp_factor, run_factor);
    QVERIFY(scene.state().range_min < 0);
    o.warp.mode = WarpMode::Factor;  // a factor the user chose applies to the mode too
    o.warp.factor = 3;
    scene.show(s.run.stability.mode, o, &s.run);
    QCOMPARE(scene.state().warp_factor, 3.0);
    // A copy of the mode frame is a frame like any other (the run's factor and range).
    const Frame copy = s.run.stability.mode;
    o.warp = Warp{};
    scene.show(copy, o, &s.run);
    QVERIFY(!scene.state().stability_mode);
  }

  // Item 14: plot titles and legend labels are shortened, at a word, to the width they have,
  // so the chart never cuts them; what fits is left alone.
  void long_plot_labels_are_fitted_not_cut() {
    const std::string label = "Reference: apex nonlinear, follower pressure (a long remark)";
    QCOMPARE(fit_text(label, 11, false, 4000), label);
    const std::string narrow = fit_text(label, 11, false, 150);
    const std::string ellipsis = "\u2026";
    QVERIFY2(narrow.size() < label.size(), narrow.c_str());
    QVERIFY(narrow.size() > ellipsis.size());
    QCOMPARE(narrow.substr(narrow.size() - ellipsis.size()), ellipsis);
    const std::string kept = narrow.substr(0, narrow.size() - ellipsis.size());
    QCOMPARE(label.substr(0, kept.size()), kept);                     // a start of the label
    QVERIFY(label[kept.size()] == ' ' || label[kept.size()] == ',');  // cut at a word
    QCOMPARE(fit_text(narrow, 11, false, 150), narrow);               // and it fits
    QVERIFY(fit_text(label, 11, false, 300).size() > narrow.size());  // more room, more text
    QVERIFY(fit_text(label, 22, true, 150).size() < narrow.size());   // bigger font, less
  }

  // Issue 16: particle dots follow the shape shown: on every mirrored copy, none when off.
  void particle_dots_on_every_copy() {
    const auto s = testing::quarter_plate_run(11);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    scene.show(s.run.frames.back(), o, &s.run);
    QCOMPARE(scene.state().particle_dots, 0);  // off by default
    o.show_particles = true;
    scene.show(s.run.frames.back(), o, &s.run);
    QCOMPARE(scene.state().mirror_copies, 4);
    QCOMPARE(scene.state().particle_dots, 4 * 121);
    o.mirror = false;
    scene.show(s.run.frames.back(), o, &s.run);
    QCOMPARE(scene.state().particle_dots, 121);
    // Clipped at y = 0 (normal +y): the kept side y <= 0 holds the two copies mirrored about
    // y = 0 and, of the other two, the row of 11 on the plane (uy = 0: nothing moves in y).
    o.mirror = true;
    o.section.enabled = true;
    o.section.origin = {0, 0, 0};
    o.section.normal = {0, 1, 0};
    scene.show(s.run.frames.back(), o, &s.run);
    QVERIFY(scene.state().clipped);
    QCOMPARE(scene.state().particle_dots, 2 * 121 + 2 * 11);
  }

  // Item 12: identically zero fields and one-signed fields.
  void zero_and_one_signed_fields() {
    const auto s = testing::plate_run(11, 3);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    o.field.field = Field::MembraneN11;  // the synthetic plate has no membrane forces
    scene.show(s.run.frames.back(), o);
    QVERIFY(scene.state().zero_field);
    o.field.field = Field::DisplacementZ;
    scene.show(s.run.frames.back(), o);
    QVERIFY(!scene.state().zero_field);
    QVERIFY(scene.state().range_min < 0);
    QCOMPARE(scene.state().range_max, 0.0);
    scene.show(s.run.frames.front(), o);  // frame 0: nothing has moved yet
    QVERIFY(scene.state().zero_field);
    QCOMPARE(field_info({Field::MomentM11}).sign_note,
             std::string("m11 > 0: tension on the top (+n) face along 1"));
  }
  // Item 12: a field with both signs gets the data range [min, max] (ParaView's and PrePoMax's
  // default), not a symmetric one; the diverging map keeps white at zero, so the bar shows the
  // blue end at the minimum and only the part of the red half the maximum reaches.
  void two_signed_fields_get_the_data_range() {
    const auto s = testing::plate_run(11, 3);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    const Frame f = two_signed_frame(s, o);
    scene.show(f, o);
    QCOMPARE(scene.state().range_min, -0.02);
    QCOMPARE(scene.state().range_max, 0.005);
    vtkScalarBarActor* bar = scalar_bar(renderer);
    QVERIFY(bar);
    vtkScalarsToColors* lut = bar->GetLookupTable();
    QVERIFY(lut);
    double lo_hi[2];
    std::copy_n(lut->GetRange(), 2, lo_hi);
    QCOMPARE(lo_hi[0], -20.0);  // the bar is in mm
    QCOMPARE(lo_hi[1], 5.0);
    // Moreland (2009): blue end (0.230, 0.299, 0.754), neutral middle grey 0.865 (his table,
    // 221/255); a table of 256 entries is within 1/255 of a colour between entries, 0.02 allows
    // two entries' steps.
    double c[3];
    lut->GetColor(-20.0, c);
    QVERIFY(std::abs(c[0] - 0.230) < 0.02 && std::abs(c[2] - 0.754) < 0.02);
    lut->GetColor(0.0, c);
    QVERIFY(std::abs(c[0] - 0.865) < 0.02 && std::abs(c[1] - 0.865) < 0.02 &&
            std::abs(c[2] - 0.865) < 0.02);
    lut->GetColor(5.0, c);  // a quarter of the way from grey to the red end: light red
    QVERIFY(c[0] > c[2] && c[0] > 0.8 && c[2] > 0.5);
    // The user's range keeps the whole map over [user_min, user_max].
    o.range = {RangeMode::User, -0.01, 0.01};
    scene.show(f, o);
    QCOMPARE(scene.state().range_min, -0.01);
    QCOMPARE(scene.state().range_max, 0.01);
  }
  // Item 12: a two-signed bar is labelled at its ends and at round values with 0 among them
  // (ParaView's range labels with its automatic ones); a round value that would touch an end's
  // label is left out. One-signed bars and banded ones keep their even labels.
  void two_signed_bars_have_a_zero_tick() {
    using V = std::vector<double>;
    QCOMPARE(zero_tick_labels(-91.8, 13.7, 4.0), (V{-91.8, -80, -60, -40, -20, 0, 13.7}));
    QCOMPARE(zero_tick_labels(-91.8, 13.7, 12.0), (V{-91.8, -60, -40, -20, 0, 13.7}));
    // The step grows (20 -> 50) until the round values are 25 apart; 0 would touch 13.7.
    QCOMPARE(zero_tick_labels(-91.8, 13.7, 25.0), (V{-91.8, -50, 13.7}));
    QCOMPARE(zero_tick_labels(0.0, 5.0, 0.1), (V{0.0, 5.0}));
    const V small = zero_tick_labels(-0.0031, 0.0472, 0.001);  // steps of 0.01
    QCOMPARE(small.size(), std::size_t(7));
    QCOMPARE(small[1], 0.0);
    QVERIFY(std::abs(small[5] - 0.04) < 1e-15);

    const auto s = testing::plate_run(11, 3);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    Frame f = two_signed_frame(s, o);
    auto bar_labels = [&]() -> V {
      renderer->InvokeEvent(vtkCommand::StartEvent);  // labels are laid out per render
      vtkScalarBarActor* bar = scalar_bar(renderer);
      if (!bar || !bar->GetUseCustomLabels() || !bar->GetCustomLabels()) return {};
      V v;
      for (vtkIdType k = 0; k < bar->GetCustomLabels()->GetNumberOfValues(); ++k)
        v.push_back(bar->GetCustomLabels()->GetValue(k));
      return v;
    };
    scene.show(f, o);
    QCOMPARE(bar_labels(), (V{-20, -15, -10, -5, 0, 5}));  // mm
    o.bands = 5;                                           // band edges stay the labels
    scene.show(f, o);
    QVERIFY(bar_labels().empty());
    o.bands = 0;
    f.displacement[0][2] = 0.0;  // one-signed: even labels
    scene.show(f, o);
    QVERIFY(bar_labels().empty());
  }
  void parallel_projection_for_axis_views() {
    const auto s = testing::plate_run(11, 3);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    scene.show(s.run.frames.back(), o);
    scene.reset_camera(CameraView::Top);
    QVERIFY(scene.state().parallel_projection);
    scene.reset_camera(CameraView::Iso);
    QVERIFY(!scene.state().parallel_projection);
    o.projection = Projection::Parallel;
    scene.show(s.run.frames.back(), o);
    scene.reset_camera(CameraView::Iso);
    QVERIFY(scene.state().parallel_projection);
    QVERIFY_THROWS_EXCEPTION(InputError, projection_from_string("fisheye"));
  }
  // Items 2 + 4: principal lines and local-axis arrows together are drawn at alternate sample
  // points (the arrows at the same point covered the lines), about as many of each as alone.
  void principal_lines_and_local_axes_do_not_overlap() {
    const auto s = testing::plate_run(21, 5);
    vtkNew<vtkRenderer> renderer;
    Scene scene(renderer);
    scene.set_model(s.model, s.run);
    SceneOptions o;
    o.mirror = false;
    o.field.field = Field::MomentM1;
    scene.show(s.run.frames.back(), o);
    const int lines_alone = scene.state().principal_glyphs;
    QVERIFY(lines_alone > 10);
    QCOMPARE(scene.state().local_axis_glyphs, 0);
    o.show_local_axes = true;
    scene.show(s.run.frames.back(), o);
    const int lines = scene.state().principal_glyphs, arrows = scene.state().local_axis_glyphs;
    QVERIFY(lines > 0 && arrows > 0);
    QVERIFY(std::abs(lines - arrows) <= 1);  // alternate points of one sample
    // Twice the points at 1/sqrt(2) of the spacing: each kind within 40 % of the count alone
    // (greedy sampling on a 21 x 21 grid does not scale exactly).
    QVERIFY2(std::abs(lines - lines_alone) <= 0.4 * lines_alone,
             qPrintable(QString("%1 lines with arrows, %2 alone").arg(lines).arg(lines_alone)));
    o.field.field = Field::MomentM11;  // not a principal field: arrows only
    scene.show(s.run.frames.back(), o);
    QCOMPARE(scene.state().principal_glyphs, 0);
  }
  void principal_values_and_angle() {
    Frame f;
    f.displacement = {{0, 0, 0}};
    f.membrane = {{3, 1, 1}};
    f.moment = {{0, 0, -2}};
    const double r = std::sqrt(2.0);
    QVERIFY(std::abs(field_values(f, {Field::MembraneN1})[0] - (2 + r)) < 1e-12);
    QVERIFY(std::abs(field_values(f, {Field::MembraneN2})[0] - (2 - r)) < 1e-12);
    QVERIFY(std::abs(principal_angles(f, {Field::MembraneN1})[0] - std::atan(1.0) / 2) < 1e-12);
    QVERIFY(std::abs(field_values(f, {Field::MomentM1})[0] - 2) < 1e-12);  // pure twist: +-2
    QVERIFY(std::abs(field_values(f, {Field::MomentM2})[0] + 2) < 1e-12);
    // Top-surface stress of n = (3, 1, 1) N/m, m = (0, 0, -2) N m/m, h = 0.1 m:
    // s = n / h + 6 m / h^2 = (30, 10, 10 - 1200)
    const double s11 = 30, s22 = 10, s12 = 10 - 1200;
    const double c = 0.5 * (s11 + s22), rr = std::hypot(0.5 * (s11 - s22), s12);
    const auto s1 = field_values(f, {Field::StressS1, ShellSurface::Top}, {0.1});
    QVERIFY(std::abs(s1[0] - (c + rr)) < 1e-9 * rr);
    // Direction I of the top-surface stress: the normal stress along it is the value I.
    const double th = principal_angles(f, {Field::StressS1, ShellSurface::Top}, {0.1})[0];
    const double cs = std::cos(th), sn = std::sin(th);
    const double along = s11 * cs * cs + s22 * sn * sn + 2 * s12 * sn * cs;
    QVERIFY(std::abs(along - s1[0]) < 1e-9 * rr);
    QVERIFY_THROWS_EXCEPTION(InputError, principal_angles(f, {Field::StressS1, ShellSurface::Top}));
    QVERIFY_THROWS_EXCEPTION(InputError, field_values(f, {Field::StressS1, ShellSurface::Top}));
  }
  void smoothing_keeps_linear_fields_and_damps_spikes() {
    const auto s = testing::plate_run(11, 3);
    std::vector<double> linear, spike(s.model.particles.size(), 0.0);
    for (const Vec3& x : s.model.particles.position) linear.push_back(2 * x[0] - 3 * x[1]);
    const auto sl = smooth_values(linear, s.model.triangles, 3);
    for (int j = 3; j < 8; ++j)
      for (int i = 3; i < 8; ++i) QVERIFY(std::abs(sl[i + 11 * j] - linear[i + 11 * j]) < 1e-12);
    spike[5 + 11 * 5] = 1.0;
    const auto ss = smooth_values(spike, s.model.triangles, 1);
    QVERIFY(ss[5 + 11 * 5] < 0.5 && ss[5 + 11 * 5] > 0.0);
    double total = 0;
    for (double v : ss) total += v;
    QVERIFY(total > 0.9);  // spread, not lost
  }
  void section_of_the_plate_is_a_straight_cut() {
    const auto s = testing::plate_run(21, 3);
    const Frame& f = s.run.frames.back();
    const auto uz = field_values(f, {Field::DisplacementZ});
    const SectionPlane p = section_from_string("x=0.26");
    QCOMPARE(QString::fromStdString(describe(p)), QString("x = 0.26 m"));
    const SectionCurve c = section_curve(s.model.particles.position, s.model.triangles, uz, p);
    QVERIFY(!c.closed);
    QVERIFY(std::abs(c.arc.back() - 1.0) < 1e-9);  // across the whole plate
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      QVERIFY(std::abs(c.points[k][0] - 0.26) < 1e-12);
      // Linear interpolation of w = -w0 cos(pi x) cos(pi y): error below h^2 / 8 |w''| (h = 0.05)
      const double w = -0.02 * std::cos(M_PI * 0.26) * std::cos(M_PI * c.points[k][1]);
      QVERIFY(std::abs(c.values[k] - w) < 0.05 * 0.05 / 8 * 0.02 * M_PI * M_PI * 2);
    }
    QVERIFY(
        section_curve(s.model.particles.position, s.model.triangles, uz, section_from_string("x=3"))
            .points.empty());
    // Across the seams of a mirrored quarter plate: one cut over the whole width, including a
    // cut exactly along a symmetry plane.
    const auto q = testing::quarter_plate_run(11);
    const DisplayModel d = make_display_model(q.model, q.run.input.supports, true);
    const auto v = displayed_values(d, q.run.frames.back(), {Field::DisplacementZ});
    for (const char* plane : {"y=0.13", "y=0"}) {
      const SectionCurve m = section_curve(d.position, d.triangles, v, section_from_string(plane));
      QVERIFY2(std::abs(m.arc.back() - 1.0) < 1e-6, plane);
    }
    QVERIFY_THROWS_EXCEPTION(InputError, section_from_string("w=1"));
    QVERIFY_THROWS_EXCEPTION(InputError, section_from_string("0,0,0:0,0,0"));
    const PlotSpec plot = section_plot(c, "Displacement z", "m", describe(p));
    QCOMPARE(plot.y_title, std::string("Displacement z [mm]"));
  }
  // Item 5: a static history is plotted against the iteration step, or refused clearly.
  void static_history_against_iteration_step() {
    const auto one = testing::quarter_plate_run(5, 1);
    try {
      history_plot(one.run, "centre");
      QFAIL("no exception");
    } catch (const InputError& e) {
      QVERIFY2(std::string(e.what()).find("static run has 1 point") != std::string::npos, e.what());
    }
    const auto many = testing::quarter_plate_run(5, 4);
    const PlotSpec p = history_plot(many.run, "centre", 2);
    QCOMPARE(p.x_title, std::string("Iteration step [-]"));
    QCOMPARE(p.series[0].x.front(), 250.0);
    QCOMPARE(p.series[0].x.back(), 1000.0);
    QVERIFY(p.series[0].x.front() < p.series[0].x.back());  // never an inverted axis
    QCOMPARE(p.cursor_x.value(), 750.0);
    QCOMPARE(p.cursor_label, std::string("frame 2"));
  }
  void reaction_plot_and_frame_titles() {
    const auto s = testing::quarter_plate_run(5, 4);
    const PlotSpec r = reaction_plot(s.run, "x_max");
    QCOMPARE(r.y_title, std::string("Reaction force z [kN]"));  // largest component, in kN
    QCOMPARE(r.series[0].y.back(), -2.5);
    QVERIFY_THROWS_EXCEPTION(InputError, reaction_plot(s.run, "y_max"));
    const auto d = testing::plate_run(11, 3);
    const PlotSpec line = line_plot(d.run, "AB", 1);
    QVERIFY2(line.title.find("frame 1 of 3, t = 1 ms") != std::string::npos, line.title.c_str());
    const PlotSpec h = history_plot(d.run, "centre", 2);
    QCOMPARE(h.cursor_x.value(), 2.0);  // ms, as the axis
  }
  void scene_removes_its_props() {
    const auto s = testing::plate_run(11, 3);
    vtkNew<vtkRenderer> renderer;
    {
      Scene scene(renderer);
      scene.set_model(s.model, s.run);
      scene.show(s.run.frames.back(), SceneOptions{});
      QVERIFY(renderer->GetViewProps()->GetNumberOfItems() > 5);
    }
    QCOMPARE(renderer->GetViewProps()->GetNumberOfItems(), 0);
  }
};

QTEST_GUILESS_MAIN(SceneLogic)
#include "test_scene_logic.moc"
