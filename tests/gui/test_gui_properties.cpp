// Property model, typed entry, undo/redo with merging, modified state. No GL: offscreen.
#include <QDir>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>

#include "ui/desktop/case_properties.hpp"
#include "ui/desktop/document.hpp"
#include "ui/desktop/file_io.hpp"
#include "ui/desktop/property_editor.hpp"

using namespace shellsph;
using namespace shellsph::desktop;

namespace {
bool has(const std::vector<Property>& props, const std::string& path) {
  for (const auto& p : props)
    if (p.path == path) return true;
  return false;
}
const NodeRef kGeometry{Section::Geometry, NodeKind::Section, -1};
const NodeRef kAnalysis{Section::Analysis, NodeKind::Section, -1};
}  // namespace

class TestGuiProperties : public QObject {
  Q_OBJECT
 private slots:
  void parsesScientificNotation() {
    double v = 0;
    QVERIFY(parse_number("2.1e11", &v));
    QCOMPARE(v, 2.1e11);
    QVERIFY(parse_number(" 1E-3 ", &v));
    QCOMPARE(v, 1e-3);
    QVERIFY(!parse_number("abc", &v));
    QVERIFY(!parse_number("1,5", &v));  // C locale: the comma is not a decimal separator
    QVERIFY(!parse_number("1e", &v));
    QVERIFY(!parse_number("nan", &v));
    Vec3 x;
    QVERIFY(parse_vector("0, 0, -9.81", &x));
    QCOMPARE(x[2], -9.81);
    QVERIFY(!parse_vector("1 2", &x));
  }

  // Editors show only what the chosen geometry and analysis use.
  void showsOnlyUsedParameters() {
    Case c = default_case();
    auto g = properties_for(c, kGeometry);
    QVERIFY(has(g, "geometry.size_x") && has(g, "geometry.thickness"));
    QVERIFY(!has(g, "geometry.radius") && !has(g, "geometry.top_radius"));
    c.geometry.type = GeometryType::Cylinder;
    g = properties_for(c, kGeometry);
    QVERIFY(has(g, "geometry.radius") && has(g, "geometry.length") &&
            has(g, "geometry.half_angle_deg"));
    QVERIFY(!has(g, "geometry.size_x"));
    c.geometry.type = GeometryType::Cone;
    g = properties_for(c, kGeometry);
    QVERIFY(has(g, "geometry.top_radius") && !has(g, "geometry.portion"));

    c.analysis.type = AnalysisType::Static;
    auto a = properties_for(c, kAnalysis);
    QVERIFY(has(a, "analysis.zeta") && has(a, "analysis.tol_residual"));
    QVERIFY(!has(a, "analysis.end_time"));
    c.analysis.type = AnalysisType::Dynamic;
    a = properties_for(c, kAnalysis);
    QVERIFY(has(a, "analysis.end_time") && !has(a, "analysis.zeta"));
    // Paths are the core's InputError paths for list items ("supports.0.type").
    const auto s = properties_for(c, {Section::Supports, NodeKind::Support, 0});
    QVERIFY(has(s, "supports.0.type") && has(s, "supports.0.edge"));
    QVERIFY(!has(s, "supports.0.velocity"));
  }

  // The implicit method's linear solver (analysis.linear_solver) is a choice of the three
  // solvers, in the Analysis panel of an implicit static case only; the panel is saved as
  // gui_analysis_linear_solver.png to be looked at.
  void implicitAnalysisOffersTheLinearSolver() {
    Case c = default_case();
    c.analysis.type = AnalysisType::Static, c.analysis.static_method = StaticMethod::Implicit;
    QVERIFY(has(properties_for(c, kAnalysis), "analysis.linear_solver"));
    const Property p = find_property(c, "analysis.linear_solver");
    QCOMPARE(p.choice_labels.size(), 3);
    QVERIFY(p.choice_labels.contains("Iterative (conjugate gradients)"));
    PropertyEditor editor;
    editor.resize(420, 640);
    editor.show(c, kAnalysis);
    QVERIFY(editor.editorFor("analysis.linear_solver"));
    const QString dir = qEnvironmentVariable("SHELLSPH_SCREENSHOT_DIR", QDir::currentPath());
    QVERIFY(editor.grab().save(QDir(dir).filePath("gui_analysis_linear_solver.png")));
    c.analysis.static_method = StaticMethod::KineticDamping;
    QVERIFY(!has(properties_for(c, kAnalysis), "analysis.linear_solver"));
  }

  // A surface-file geometry shows the file (with a chooser in the editor), its unit and options,
  // and none of the parametric shapes' parameters.
  void meshGeometryShowsTheFileWithAChooser() {
    Case c = default_case();
    c.geometry.type = GeometryType::Mesh;
    const auto g = properties_for(c, kGeometry);
    QVERIFY(has(g, "geometry.mesh_file") && has(g, "geometry.mesh_unit") &&
            has(g, "geometry.feature_angle_deg") && has(g, "geometry.remesh"));
    QVERIFY(!has(g, "geometry.size_x") && !has(g, "geometry.portion"));
    for (const Property& p : g)
      if (p.path == "geometry.mesh_file") {
        QVERIFY(p.file_filter.contains("*.stl") && p.file_filter.contains("*.step"));
        PropertyEditor editor;
        editor.show(c, kGeometry);
        auto* line = qobject_cast<QLineEdit*>(editor.editorFor("geometry.mesh_file"));
        QVERIFY(line);
        QCOMPARE(line->actions().size(), 1);  // the file chooser inside the field
      }
    const Property unit = find_property(c, "geometry.mesh_unit");
    QVERIFY(unit.choice_labels.contains("Millimetres (mm)"));
  }

  // A typing burst in one field is one undo step named after the field; undo restores the value
  // and the clean state; the modified flag follows.
  void typingBurstIsOneUndoStep() {
    Document doc;
    doc.reset(default_case(), nullptr, {});
    PropertyEditor editor;
    connect(&editor, &PropertyEditor::edited, &doc, &Document::editProperty);
    connect(&doc, &Document::caseChanged, &editor,
            [&] { editor.show(doc.currentCase(), editor.node()); });
    editor.show(doc.currentCase(), kGeometry);
    auto* e = qobject_cast<QLineEdit*>(editor.editorFor("geometry.thickness"));
    QVERIFY(e);
    QCOMPARE(e->text(), QString("0.1"));
    QVERIFY(!doc.isModified());
    e->setFocus();
    e->selectAll();
    QTest::keyClicks(e, "2.5e-2");  // passes through "2", "2.", "2.5", "2.5e" (not applied)...
    QCOMPARE(doc.currentCase().geometry.thickness, 2.5e-2);
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.undoStack()->undoText(), QString("Edit Thickness"));
    QVERIFY(doc.isModified());
    doc.undoStack()->undo();
    QCOMPARE(doc.currentCase().geometry.thickness, 0.1);
    QVERIFY(!doc.isModified());
    QCOMPARE(e->text(), QString("0.1"));  // the editor follows the undo (it has focus: see below)
    doc.undoStack()->redo();
    QCOMPARE(doc.currentCase().geometry.thickness, 2.5e-2);
  }

  void unparsableTextIsMarkedAndNotApplied() {
    Document doc;
    doc.reset(default_case(), nullptr, {});
    PropertyEditor editor;
    connect(&editor, &PropertyEditor::edited, &doc, &Document::editProperty);
    editor.show(doc.currentCase(), {Section::Material, NodeKind::Section, -1});
    auto* e = qobject_cast<QLineEdit*>(editor.editorFor("material.youngs_modulus"));
    QVERIFY(e);
    e->selectAll();
    QTest::keyClicks(e, "abc");
    QCOMPARE(doc.currentCase().material.youngs_modulus, 1.0e10);
    QCOMPARE(doc.undoStack()->count(), 0);
    QVERIFY(e->property("parseError").toBool());
  }

  // Separate bursts (beyond the merge window) or different fields are separate steps.
  void differentFieldsAreSeparateSteps() {
    Document doc;
    doc.reset(default_case(), nullptr, {});
    QVERIFY(doc.editProperty("geometry.size_x", 2.0, true));
    QVERIFY(doc.editProperty("geometry.size_x", 3.0, true));  // merges
    QVERIFY(doc.editProperty("geometry.size_y", 4.0, true));
    QVERIFY(!doc.editProperty("geometry.size_y", 4.0, true));  // unchanged: no step
    QVERIFY(!doc.editProperty("geometry.no_such_field", 1.0, true));
    QCOMPARE(doc.undoStack()->count(), 2);
    QTest::qWait(CaseEditCommand_window() + 100);
    QVERIFY(doc.editProperty("geometry.size_y", 5.0, true));
    QCOMPARE(doc.undoStack()->count(), 3);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.currentCase().geometry.size_y, 1.0);
    QCOMPARE(doc.currentCase().geometry.size_x, 3.0);
    doc.undoStack()->undo();
    QCOMPARE(doc.currentCase().geometry.size_x, 1.0);
  }

  void choiceChangesVisibleSet() {
    Document doc;
    doc.reset(default_case(), nullptr, {});
    QVERIFY(doc.editProperty("geometry.type", QString("cylinder"), false));
    QCOMPARE(doc.currentCase().geometry.type, GeometryType::Cylinder);
    QCOMPARE(doc.undoStack()->undoText(), QString("Edit Shape"));
    QVERIFY(!find_property(doc.currentCase(), "geometry.radius").path.empty());
  }

  // Issue 19 (UBSan on test_gui_post, test_gui_window, test_gui_attach: "member call on address
  // ... which does not point to an object of type 'MainWindow'"): the undo stack is a member of
  // the document and is destroyed after its path and result; clearing itself, it emitted
  // cleanChanged, and the document announced modifiedChanged(false) to the main window, itself
  // half destroyed, which read the destroyed document's title. A document being destroyed
  // announces nothing. Before the fix: spy.count() was 1.
  void destroyingAModifiedDocumentAnnouncesNothing() {
    auto* doc = new Document;
    doc->reset(default_case(), nullptr, {});
    QVERIFY(doc->editProperty("geometry.size_x", 2.0, false));
    QVERIFY(doc->isModified());
    QSignalSpy spy(doc, &Document::modifiedChanged);
    delete doc;
    QCOMPARE(spy.count(), 0);
  }

 private:
  static int CaseEditCommand_window();
};

#include "ui/desktop/edit_commands.hpp"
int TestGuiProperties::CaseEditCommand_window() {
  return CaseEditCommand::kMergeWindowMs;
}

QTEST_MAIN(TestGuiProperties)
#include "test_gui_properties.moc"
