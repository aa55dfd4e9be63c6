// Post-processing and document behaviour of the main window under Xvfb (issue 16, desktop
// side): static runs keep frames that play; nothing of one document leaks into the next;
// Ctrl+Z / Ctrl+Shift+Z reach the document while a property field has focus; progress, ETA and
// durations as people read them; the reference table with units and signed errors, nothing
// cut; the Plots tab in front when a run starts; the manual in the program; the view state in
// the project; stale references flagged; picking (value under the cursor, pinned picks with a
// plot, probe by Ctrl+click); the preview's support colours and legend are the results'; the
// live-view modes. Waits on state with generous timeouts; no wall-clock assertions.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSlider>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTreeWidget>
#include <QUndoStack>
#include <cmath>
#include <vtkCamera.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include "core/io/case_json.hpp"
#include "tests/gui/gui_test_support.hpp"
#include "ui/desktop/animation_export.hpp"
#include "ui/desktop/case_tree.hpp"
#include "ui/desktop/main_window.hpp"
#include "ui/desktop/property_editor.hpp"
#include "ui/desktop/results_panel.hpp"
#include "ui/desktop/study_panel.hpp"
#include "ui/desktop/surface_format.hpp"
#include "ui/desktop/vtk_view_widget.hpp"
#include "ui/scene/annotation_style.hpp"
#include "ui/scene/fields.hpp"
#include "ui/scene/scene.hpp"

using namespace shellsph;
using namespace shellsph::desktop;
using shellsph::test::idle;
using shellsph::test::out_dir;
using shellsph::test::run_to_end;
using shellsph::test::wait_for_preview;
using shellsph::test::wait_until;

namespace {

const QString kPlate = QString(SHELLSPH_SOURCE_DIR) + "/cases/clamped_plate.json";
const QString kRoof = QString(SHELLSPH_SOURCE_DIR) + "/cases/scordelis_lo_roof.json";

template <class T>
T* child(MainWindow& w, const char* name) {
  return w.findChild<T*>(name);
}
// The centre of the 3D view in VTK display coordinates.
QPoint view_centre(MainWindow& w) {
  const double dpr = w.view()->devicePixelRatioF();
  return {int(w.view()->width() * dpr / 2), int(w.view()->height() * dpr / 2)};
}
// Number of pixels of `img` within `tol` of the colour rgb (0..1) in each channel.
int count_colour(const QImage& img, const double rgb[3], double factor, int tol = 4) {
  const int r = int(std::lround(rgb[0] * factor * 255)),
            g = int(std::lround(rgb[1] * factor * 255)),
            b = int(std::lround(rgb[2] * factor * 255));
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = img.pixel(x, y);
      if (std::abs(qRed(p) - r) <= tol && std::abs(qGreen(p) - g) <= tol &&
          std::abs(qBlue(p) - b) <= tol)
        ++n;
    }
  return n;
}
bool has_tab(MainWindow& w, const QString& prefix) {
  for (int i = 0; i < w.plotTabs()->count(); ++i)
    if (w.plotTabs()->tabText(i).startsWith(prefix)) return true;
  return false;
}

}  // namespace

class TestGuiPost : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  // Item 5: a static run keeps about 50 frames and the GUI plays them.
  void staticRunFramesPlay() {
    MainWindow w;
    QVERIFY(test::show_case(w, test::small_plate_case()));
    QVERIFY(run_to_end(w));
    const auto r = w.document()->result();
    qInfo("static run: %zu frames", r->frames.size());
    QVERIFY2(r->frames.size() >= 20, qPrintable(QString::number(r->frames.size())));
    QCOMPARE(w.resultsPanel()->slider()->maximum(), int(r->frames.size()) - 1);
    QVERIFY(w.resultsPanel()->slider()->isEnabled());
    w.resultsPanel()->setCurrentFrame(0);
    w.action("play")->trigger();
    QVERIFY(wait_until([&] { return w.resultsPanel()->currentFrame() >= 3; }, 30000));
    w.action("play")->trigger();
    QVERIFY(!w.resultsPanel()->isPlaying());
    // The probe history of a static run has a sample per frame: its plot exists.
    QVERIFY(has_tab(w, "Probe centre"));
  }

  // Issue 18: a nonlinear static run's stability mode is offered beside the frames; selected,
  // the view shows it (its own amplitude, the eigenvalue in the label) and the project keeps
  // the choice. Issue 16: particle dots, when on, are drawn on every mirrored copy.
  void stabilityModeAndParticleDots() {
    const QString path = QDir(out_dir()).filePath("gui_stability_mode.shellsph.h5");
    {
      MainWindow w;
      Case c = read_case(kPlate.toStdString());  // the quarter plate: mirrored to 4 copies
      c.discretisation.spacing = 0.1;
      c.analysis.nonlinear = true;  // the stability check runs after nonlinear statics
      w.resize(1300, 900);
      QVERIFY(test::show_case(w, c));
      QVERIFY(run_to_end(w));
      const auto r = w.document()->result();
      QVERIFY2(scene::has_stability_mode(*r), r->stability.message.c_str());
      auto* mode = child<QCheckBox>(w, "stabilityMode");
      QVERIFY(mode && mode->isVisibleTo(&w) && !mode->isChecked());
      QVERIFY(!w.sceneState().stability_mode);
      const double run_factor = w.sceneState().warp_factor;
      mode->setChecked(true);
      QVERIFY(w.sceneState().stability_mode);
      QCOMPARE(w.sceneState().warp_basis, std::string("mode"));
      QVERIFY(!w.resultsPanel()->slider()->isEnabled());
      const QString label = child<QLabel>(w, "frameLabel")->text();
      QVERIFY2(label.contains("lowest tangent eigenvalue") && label.contains("N/m"),
               qPrintable(label));
      // The frame label names frames as the plots do (scene::frame_description).
      QTest::qWait(200);
      QVERIFY(w.view()->snapshot().save(QDir(out_dir()).filePath("gui_stability_mode.png")));
      QString error;
      QVERIFY2(w.saveTo(path, &error), qPrintable(error));
      mode->setChecked(false);
      QVERIFY(!w.sceneState().stability_mode);
      QCOMPARE(w.sceneState().warp_factor, run_factor);  // the run's factor is unchanged
      QVERIFY(w.resultsPanel()->slider()->isEnabled());
      QVERIFY2(child<QLabel>(w, "frameLabel")->text().startsWith("frame "),
               qPrintable(child<QLabel>(w, "frameLabel")->text()));
      // Particle dots on the full (mirrored) shape.
      QCOMPARE(w.sceneState().particle_dots, 0);
      w.action("showParticles")->trigger();
      QVERIFY(w.sceneState().mirror_copies > 1);
      QCOMPARE(w.sceneState().particle_dots,
               w.sceneState().mirror_copies * int(w.model()->particles.size()));
      QTest::qWait(200);
      QVERIFY(w.view()->snapshot().save(QDir(out_dir()).filePath("gui_particles_mirrored.png")));
      w.action("mirror")->trigger();
      QCOMPARE(w.sceneState().particle_dots, int(w.model()->particles.size()));
    }
    MainWindow w;
    w.setConfirmOnClose(false);
    w.show();
    QString error;
    QVERIFY2(w.openFile(path, &error), qPrintable(error));
    QVERIFY(wait_for_preview(w));
    QVERIFY(scene::has_stability_mode(*w.document()->result()));
    QVERIFY(child<QCheckBox>(w, "stabilityMode")->isChecked());
    QVERIFY(wait_until([&] { return w.sceneState().stability_mode; }, 10000));
  }

  // Items 6 and 11: after a run, New and Open reset status, progress, ETA, results controls,
  // plots, picks and the Study panel; the log gives durations in h/min/s.
  void noStateLeaksBetweenDocuments() {
    MainWindow w;
    QVERIFY(test::show_case_file(w, kPlate, 0.05));
    StudyPanel* study_before = w.studyPanel();
    QVERIFY(run_to_end(w));
    QTest::qWait(100);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_item6_plate_done.png")));
    auto* progress = child<QProgressBar>(w, "runProgress");
    QCOMPARE(progress->format(), QString("converged"));
    QVERIFY(!child<QLabel>(w, "warpLabel")->text().isEmpty());
    QVERIFY(!child<QLineEdit>(w, "rangeMax")->text().isEmpty());
    QVERIFY(w.pickAt(view_centre(w)) >= 0);
    QCOMPARE(w.picks().size(), std::size_t(1));
    // Durations: "in 3.2 s", never "e+03 s"; the GUI's own line too.
    const QString log = w.logPane()->toPlainText();
    QVERIFY2(!log.contains(QRegularExpression("in [0-9.]+e[+-]\\d+ s")), qPrintable(log));
    QVERIFY2(!log.contains(QRegularExpression("[0-9.]+e[+-]\\d+ s wall")), qPrintable(log));
    QVERIFY2(log.contains(QRegularExpression("finished: converged after \\d+ steps in [0-9.]+ s")),
             qPrintable(log));
    // A warp factor and a user range, then New from another case.
    auto* factor = child<QDoubleSpinBox>(w, "warpFactor");
    child<QComboBox>(w, "warpMode")->setCurrentIndex(2);
    factor->setValue(777);
    child<QComboBox>(w, "rangeMode")->setCurrentIndex(2);
    QString error;
    QVERIFY2(w.openFile(kRoof, &error), qPrintable(error));
    QVERIFY(wait_for_preview(w));
    w.studyDock()->raise();  // the review saw the plate's study here
    QTest::qWait(100);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_item6_roof_opened.png")));
    QCOMPARE(progress->format(), QString("idle"));
    QCOMPARE(progress->value(), 0);
    QCOMPARE(child<QLabel>(w, "stateLabel")->text(), QString("Ready"));
    QVERIFY(child<QLabel>(w, "etaLabel")->text().isEmpty());
    QVERIFY(child<QLabel>(w, "warpLabel")->text().isEmpty());
    QVERIFY(child<QLineEdit>(w, "rangeMax")->text().isEmpty());
    QCOMPARE(child<QComboBox>(w, "warpMode")->currentIndex(), 1);  // automatic
    QCOMPARE(child<QComboBox>(w, "rangeMode")->currentIndex(), 0);
    QCOMPARE(factor->value(), 1.0);
    QVERIFY(w.picks().empty());
    QCOMPARE(w.plotTabs()->count(), 0);
    QVERIFY(w.studyPanel() != study_before);  // the roof gets its own, empty Study panel
    QCOMPARE(w.studyPanel()->table()->rowCount(), 0);
    QVERIFY(!w.document()->result());
    QCOMPARE(w.resultsPanel()->currentFrame(), -1);
  }

  // Item 9: with the keyboard focus in a property field, Ctrl+Z undoes the document's last
  // edit and Ctrl+Shift+Z redoes it (before, the field's own text undo took the keys).
  void undoRedoWithFieldFocus() {
    MainWindow w;
    w.setConfirmOnClose(false);
    w.newFromCase(test::small_plate_case());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.activateWindow();
    QApplication::setActiveWindow(&w);
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QVERIFY(wait_for_preview(w));
    QVERIFY(w.document()->editProperty("discretisation.spacing", 0.05, false));
    QVERIFY(w.document()->editProperty("geometry.thickness", 0.05, false));
    // Focus a field of the editor (whichever node it shows).
    QWidget* field = nullptr;
    for (QWidget* c : w.propertyEditor()->findChildren<QWidget*>())
      if ((qobject_cast<QLineEdit*>(c) || qobject_cast<QAbstractSpinBox*>(c)) && c->isVisible() &&
          c->isEnabled()) {
        field = c;
        break;
      }
    QVERIFY(field);
    field->setFocus();
    QVERIFY(wait_until(
        [&] { return field->hasFocus() || field->isAncestorOf(QApplication::focusWidget()); },
        5000));
    QWidget* target = QApplication::focusWidget();
    QTest::keyClick(target, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w.document()->currentCase().geometry.thickness, 0.1);
    QTest::qWait(100);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_item9_undo_in_field.png")));
    QCOMPARE(w.document()->currentCase().discretisation.spacing, 0.05);
    // The editor was rebuilt for the restored case: focus a field again, then redo.
    field = nullptr;
    for (QWidget* c : w.propertyEditor()->findChildren<QWidget*>())
      if ((qobject_cast<QLineEdit*>(c) || qobject_cast<QAbstractSpinBox*>(c)) && c->isVisible() &&
          c->isEnabled()) {
        field = c;
        break;
      }
    QVERIFY(field);
    field->setFocus();
    QVERIFY(wait_until(
        [&] { return field->hasFocus() || field->isAncestorOf(QApplication::focusWidget()); },
        5000));
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z,
                    Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(w.document()->currentCase().geometry.thickness, 0.05);
  }

  // Items 14 and 15: the Plots tab comes in front of the Study tab when a run starts; the
  // reference table has units, signed errors and columns as wide as their text.
  void referenceTableAndPlotsInFront() {
    MainWindow w;
    QVERIFY(test::show_case_file(w, kPlate, 0.05, QSize(1500, 950)));
    QTableWidget* t = w.referenceTable();
    QVERIFY(t->item(0, 1)->text().endsWith(" µm"));  // before the run: the expected value
    QVERIFY(w.studyDock()->isVisible());
    w.studyDock()->raise();
    QVERIFY(run_to_end(w));
    auto* plot_dock = child<QDockWidget>(w, "plotDock");
    QVERIFY(wait_until([&] { return !plot_dock->visibleRegion().isEmpty(); }, 10000));
    QVERIFY(w.studyDock()->visibleRegion().isEmpty());  // behind the Plots tab
    // Expected -82.151 µm (Mindlin); the computed value in the same unit; signed error.
    QVERIFY2(t->item(0, 1)->text().contains("µm"), qPrintable(t->item(0, 1)->text()));
    QVERIFY2(t->item(0, 2)->text().contains("µm"), qPrintable(t->item(0, 2)->text()));
    const QString err = t->item(0, 3)->text();
    QVERIFY2(QRegularExpression("^[+-]\\d+\\.\\d\\d %$").match(err).hasMatch(), qPrintable(err));
    // Sign: (computed - expected) / |expected| from the result's numbers.
    const auto& q = w.document()->result()->reference.at(0);
    QCOMPARE(err.startsWith('-'), q.computed - q.expected < 0);
    for (int col = 0; col < t->columnCount(); ++col) {
      const QString text = t->item(0, col)->text();
      QVERIFY2(t->columnWidth(col) >= t->fontMetrics().horizontalAdvance(text),
               qPrintable(QString("column %1 cuts '%2'").arg(col).arg(text)));
    }
    QVERIFY(t->minimumHeight() >= t->rowHeight(0) * t->rowCount());
    // At 1500 px the dock is wide enough for the whole table: no sideways scrolling.
    QTest::qWait(100);
    QVERIFY(!t->horizontalScrollBar()->isVisible());
  }

  // Item 14 at 1300 px: the whole table fits the dock, no sideways scrolling; the quantity's
  // name wraps at its spaces rather than a column being cut.
  void referenceTableFitsAt1300() {
    MainWindow w;
    QVERIFY(test::show_case_file(w, kPlate, 0.05, QSize(1300, 900)));
    QVERIFY(run_to_end(w));
    QTableWidget* t = w.referenceTable();
    QVERIFY(wait_until([&] { return t->isVisible() && t->item(0, 4); }, 10000));
    QTest::qWait(200);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_reference_1300.png")));
    QVERIFY(!t->horizontalScrollBar()->isVisible());
    int used = 0;
    for (int col = 0; col < t->columnCount(); ++col) used += t->columnWidth(col);
    QVERIFY2(used <= t->viewport()->width(),
             qPrintable(
                 QString("columns %1 px in a %2 px table").arg(used).arg(t->viewport()->width())));
    for (int row = 0; row < t->rowCount(); ++row)
      for (int col = 0; col < t->columnCount(); ++col) {
        const QString text = t->item(row, col)->text();
        const bool wraps = col == 0;  // the name word by word
        int need = 0;                 // the numbers on one line
        for (const QString& word : wraps ? text.split(' ') : QStringList{text})
          need = std::max(need, t->fontMetrics().horizontalAdvance(word));
        QVERIFY2(t->columnWidth(col) >= need,
                 qPrintable(QString("column %1 cuts '%2'").arg(col).arg(text)));
        if (wraps) {  // tall enough for the wrapped text (6 px: the cell's margins)
          const QRect r = t->fontMetrics().boundingRect(QRect(0, 0, t->columnWidth(col) - 6, 1000),
                                                        Qt::TextWordWrap, text);
          QVERIFY2(t->rowHeight(row) >= r.height(),
                   qPrintable(QString("row %1: %2 px for '%3' (%4 px)")
                                  .arg(row)
                                  .arg(t->rowHeight(row))
                                  .arg(text)
                                  .arg(r.height())));
        }
      }
  }

  // At 1300 px the 3D view is about 500 px wide and the scalar bar with its labels takes 14 %
  // of it: the result (every 3D prop) keeps clear of the bar's rectangle, after the run and
  // after a standard view. Model pixels: those that change when the 3D props are hidden (the
  // 2D ones, bar and texts, hidden in both renders).
  void resultClearOfTheBarAt1300() {
    MainWindow w;
    QVERIFY(test::show_case_file(w, kPlate, 0.05, QSize(1300, 900)));
    QVERIFY(run_to_end(w));
    QTest::qWait(200);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_bar_clear_1300.png")));
    VtkViewWidget* view = w.view();
    const auto model_under_bar = [&](QString& what) {
      vtkRenderer* r = view->renderer();
      std::vector<vtkProp*> hidden2d, shown3d;
      vtkPropCollection* props = r->GetViewProps();
      props->InitTraversal();
      for (vtkProp* p = props->GetNextProp(); p; p = props->GetNextProp())
        if (p->GetVisibility()) (p->IsA("vtkActor2D") ? hidden2d : shown3d).push_back(p);
      for (vtkProp* p : hidden2d) p->VisibilityOff();
      const QImage model = view->snapshot().convertToFormat(QImage::Format_RGB32);
      for (vtkProp* p : shown3d) p->VisibilityOff();
      const QImage background = view->snapshot().convertToFormat(QImage::Format_RGB32);
      for (vtkProp* p : hidden2d) p->VisibilityOn();
      for (vtkProp* p : shown3d) p->VisibilityOn();
      view->requestRender();
      const int width = model.width(), height = model.height();
      const int bar_x = int(scene::Scene::bar_left(width, height) * width);
      const int top = int((1 - 0.84) * height), bottom = height - int(0.12 * height);
      int under = 0, right = -1;
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const QRgb a = model.pixel(x, y), b = background.pixel(x, y);
          if (std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
                  std::abs(qBlue(a) - qBlue(b)) <=
              6)
            continue;
          right = std::max(right, x);
          under += x >= bar_x && y >= top && y < bottom;
        }
      what = QString("%1 x %2 view: model to x %3, bar from x %4, %5 model pixels under it")
                 .arg(width)
                 .arg(height)
                 .arg(right)
                 .arg(bar_x)
                 .arg(under);
      qInfo("%s", qPrintable(what));
      return right > width / 3 ? under : -1;  // -1: no model drawn
    };
    QString what;
    QVERIFY(view->width() < 600);
    QVERIFY2(model_under_bar(what) == 0, qPrintable(what));
    w.action("view_top")->trigger();
    QVERIFY2(model_under_bar(what) == 0, qPrintable(what));
    w.action("view_iso")->trigger();
    QVERIFY2(model_under_bar(what) == 0, qPrintable(what));
  }

  // Item 15 on a small screen: below 1400 px the Log is a tab next to Plots and Study; a run
  // still brings the Plots tab in front (also when its plots appear only at the end).
  void plotsInFrontOnASmallScreen() {
    MainWindow w;
    QVERIFY(test::show_case_file(w, kPlate, 0.05, QSize(1300, 900)));
    QVERIFY(run_to_end(w));
    auto* plot_dock = child<QDockWidget>(w, "plotDock");
    auto* log_dock = child<QDockWidget>(w, "logDock");
    QVERIFY(w.tabifiedDockWidgets(plot_dock).contains(log_dock));
    QVERIFY(wait_until([&] { return !plot_dock->visibleRegion().isEmpty(); }, 10000));
    QVERIFY(log_dock->visibleRegion().isEmpty());
  }

  // Item 15: at 1280 x 720 the Study panel keeps its controls usable (screenshot to look at).
  void studyPanelAt1280x720() {
    MainWindow w;
    QVERIFY(test::show_case_file(w, kPlate, 0, QSize(1280, 720)));
    w.studyDock()->raise();
    QTest::qWait(300);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_study_1280x720.png")));
    StudyPanel* p = w.studyPanel();
    QVERIFY(p->height() >= 200);
    QVERIFY(w.view()->height() >= 250);
    QVERIFY(w.caseTree()->height() >= 120);
    // The study's buttons stay in sight (the inputs above them scroll).
    auto* start = p->findChild<QPushButton*>("studyStart");
    QVERIFY(start && !start->visibleRegion().isEmpty());
    QVERIFY(start->mapTo(p, QPoint(0, start->height())).y() <= p->height());
    // The window is as asked: no panel's minimum makes it taller than the screen.
    QVERIFY2(w.frameGeometry().height() <= 720 && w.height() <= 720,
             qPrintable(QString("window %1 px high").arg(w.height())));
  }

  // Item 16: the manual is in the program; its sections explain every result field and the
  // supports.
  void helpShowsTheManual() {
    MainWindow w;
    w.setConfirmOnClose(false);
    w.show();
    w.action("help")->trigger();
    QTextBrowser* b = w.helpBrowser();
    QVERIFY(b && b->isVisible());
    const QString text = b->toPlainText();
    QVERIFY(text.contains("Fields and sign conventions"));
    QVERIFY(text.contains("Supports and loads"));
    // Every field the Results panel offers is explained (by its key) in the field reference.
    const QString fields = text.mid(text.indexOf("Fields and sign conventions"));
    for (scene::Field f : scene::all_fields()) {
      const std::string key = scene::field_info({f, scene::ShellSurface::Mid}).key;
      if (key == "von_mises" || key == "displacement" || key == "rotation") continue;
      QVERIFY2(fields.contains(QString::fromStdString(key)), key.c_str());
    }
    QVERIFY(fields.contains("von Mises"));
    for (const char* s :
         {"clamped", "simply supported", "symmetry", "rigid diaphragm", "prescribed velocity"})
      QVERIFY2(text.mid(text.indexOf("Supports and loads")).contains(s), s);
    w.action("helpFields")->trigger();
    QVERIFY(b->verticalScrollBar()->value() > 0);
    QTest::qWait(100);
    QVERIFY(b->window()->grab().save(QDir(out_dir()).filePath("gui_item16_help_fields.png")));
  }

  // Item 17: the view state is saved in the project and restored on open.
  void viewStateInTheProject() {
    QTemporaryDir dir;
    const QString path = dir.filePath("view.shellsph.h5");
    double saved_pos[3];
    {
      MainWindow w;
      QVERIFY(test::show_case(w, test::small_plate_case()));
      QVERIFY(run_to_end(w));
      auto* field = child<QComboBox>(w, "fieldCombo");
      field->setCurrentIndex(field->findData(int(scene::Field::MomentM11)));
      child<QComboBox>(w, "warpMode")->setCurrentIndex(2);
      child<QDoubleSpinBox>(w, "warpFactor")->setValue(250);
      w.resultsPanel()->setCurrentFrame(3);
      w.action("view_top")->trigger();
      QVERIFY(w.pickAt(view_centre(w)) >= 0);
      vtkCamera* cam = w.view()->renderer()->GetActiveCamera();
      cam->Azimuth(20);
      cam->GetPosition(saved_pos);
      QString error;
      QVERIFY2(w.saveTo(path, &error), qPrintable(error));
    }
    MainWindow w;
    w.setConfirmOnClose(false);
    w.show();
    QString error;
    QVERIFY2(w.openFile(path, &error), qPrintable(error));
    QVERIFY(wait_for_preview(w));
    QVERIFY(wait_until([&] { return w.picks().size() == 1; }, 10000));
    const ResultsSettings s = w.resultsPanel()->settings();
    QCOMPARE(s.field.field, scene::Field::MomentM11);
    QCOMPARE(s.warp.mode, scene::WarpMode::Factor);
    QCOMPARE(s.warp.factor, 250.0);
    QCOMPARE(w.resultsPanel()->currentFrame(), 3);
    double pos[3];
    w.view()->renderer()->GetActiveCamera()->GetPosition(pos);
    for (int k = 0; k < 3; ++k)
      QVERIFY(std::abs(pos[k] - saved_pos[k]) < 1e-9 * (1 + std::abs(saved_pos[k])));
    QVERIFY(!w.isWindowModified());
    QTest::qWait(100);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_item17_restored.png")));
  }

  // Item 17: an edit of the physics flags the reference values as stale, naming the field; a
  // discretisation edit does not; undo clears the warning.
  void staleReferencesAreFlagged() {
    MainWindow w;
    w.setConfirmOnClose(false);
    QString error;
    QVERIFY2(w.openFile(kPlate, &error), qPrintable(error));
    w.show();
    auto* label = child<QLabel>(w, "staleReferenceLabel");
    QVERIFY(w.staleReferenceWarning().isEmpty());
    QVERIFY(w.document()->editProperty("discretisation.spacing", 0.05, false));
    QVERIFY(w.staleReferenceWarning().isEmpty());
    QVERIFY(w.document()->editProperty("geometry.thickness", 0.05, false));
    QVERIFY2(w.staleReferenceWarning().contains("geometry.thickness"),
             qPrintable(w.staleReferenceWarning()));
    QVERIFY(label->isVisibleTo(&w));
    QVERIFY(wait_for_preview(w));
    // Item 14 before a run: the table of a case opened before the window was shown fits its
    // dock too (no sideways scrolling at the default 1500 px).
    QTableWidget* t = w.referenceTable();
    QVERIFY(wait_until([&] { return !t->horizontalScrollBar()->isVisible(); }, 5000));
    QTest::qWait(100);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_item17_stale.png")));
    w.action("undo")->trigger();
    QVERIFY(w.staleReferenceWarning().isEmpty());
    QVERIFY(!label->isVisibleTo(&w));
  }

  // Item 4: the value under the cursor, a pinned pick with its plot over the frames, and a
  // probe added by Ctrl+click (undoable).
  void picking() {
    MainWindow w;
    w.setConfirmOnClose(false);
    w.newFromCase(test::small_plate_case());
    w.resize(1300, 900);
    w.show();
    QVERIFY(wait_for_preview(w));
    QVERIFY(run_to_end(w));
    w.action("view_top")->trigger();
    QTest::qWait(200);
    auto* field = child<QComboBox>(w, "fieldCombo");
    field->setCurrentIndex(field->findData(int(scene::Field::DisplacementZ)));
    const QPoint c = view_centre(w);
    const QString text = w.describeAt(c);
    QVERIFY2(text.contains("Displacement z = "), qPrintable(text));
    // Off the model: nothing.
    QVERIFY(w.describeAt({2, 2}).isEmpty());
    const int p = w.pickAt(c);
    QVERIFY(p >= 0);
    // The value shown is the frame's value at that particle.
    // The value shown is the frame's value at that particle, in the prefixed unit of the field.
    const auto r = w.document()->result();
    const double uz = r->frames.back().displacement[std::size_t(p)][2];
    double umax = 0;
    for (const auto& u : r->frames.back().displacement) umax = std::max(umax, std::abs(u[2]));
    const scene::DisplayUnit du = scene::display_unit("m", umax);
    const QString expected =
        QString::number(uz * du.scale, 'g', 5) + " " + QString::fromStdString(du.unit);
    QVERIFY2(w.pickLabel()->text().contains(expected),
             qPrintable(w.pickLabel()->text() + " vs " + expected));
    QVERIFY(has_tab(w, QString("Pick %1").arg(p)));
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_pick.png")));
    // Ctrl+click through the view: a probe is added to the case, undo removes it.
    const std::size_t probes = w.document()->currentCase().outputs.probes.size();
    const double dpr = w.view()->devicePixelRatioF();
    const QPoint widget_pos(int(c.x() / dpr), int(w.view()->height() - 1 - c.y() / dpr));
    QTest::mouseClick(w.view(), Qt::LeftButton, Qt::ControlModifier, widget_pos);
    QCOMPARE(w.document()->currentCase().outputs.probes.size(), probes + 1);
    w.action("undo")->trigger();
    QCOMPARE(w.document()->currentCase().outputs.probes.size(), probes);
  }

  // Issue 14's loads and supports in the property editor and the preview (screenshots to look
  // at): a line load in edge-local axes with a table time function shows its edge as a choice of
  // the plate's edges, its vector as a force per length in N/m and the two table lists; a point
  // constraint shows its point and components; the preview lists point supports in the legend.
  void newLoadsAndSupportsInTheEditor() {
    QTemporaryDir dir;
    Case c;
    c.name = "issue14_loads";
    c.geometry.size_x = 1.0, c.geometry.size_y = 0.4, c.geometry.thickness = 0.01;
    c.discretisation.spacing = 0.05;
    c.supports.push_back({"x_min", SupportType::Clamped});
    SupportSpec point;
    point.type = SupportType::Constraint, point.on = SupportTarget::Point;
    point.location = {0.5, 0.2, 0}, point.fix = {"u3", "r1"};
    c.supports.push_back(point);
    LoadSpec line;
    line.type = LoadType::LineLoad, line.edge = "x_max", line.axes = Axes::EdgeLocal;
    line.direction = {0, 0, -100};
    line.time_function = TimeFunction::Table;
    line.table_time = {0, 0.5, 1}, line.table_factor = {0, 1, 0.5};
    c.loads.push_back(line);
    c.analysis.type = AnalysisType::Static;
    const QString file = dir.filePath("issue14.json");
    write_case(file.toStdString(), c);
    MainWindow w;
    w.setConfirmOnClose(false);
    QString error;
    QVERIFY2(w.openFile(file, &error), qPrintable(error));
    w.resize(1400, 900);
    w.show();
    QVERIFY(wait_for_preview(w));
    w.caseTree()->selectNode({Section::Loads, NodeKind::Load, 0});
    QTest::qWait(300);
    PropertyEditor* ed = w.propertyEditor();
    QCOMPARE(ed->node().kind, NodeKind::Load);
    auto* edge = qobject_cast<QComboBox*>(ed->editorFor("loads.0.edge"));
    QVERIFY2(edge, "the edge of a line load is a choice");
    QStringList edges;
    for (int i = 0; i < edge->count(); ++i) edges << edge->itemText(i);
    QVERIFY2(edges.contains("x_max") && edges.contains("y_min"), qPrintable(edges.join(", ")));
    for (const char* path : {"loads.0.axes", "loads.0.direction", "loads.0.table_time",
                             "loads.0.table_factor", "loads.0.time_function"})
      QVERIFY2(ed->editorFor(path), path);
    QVERIFY(!ed->editorFor("loads.0.magnitude") && !ed->editorFor("loads.0.ramp_time"));
    bool per_length = false;
    for (QLabel* l : ed->findChildren<QLabel*>())
      per_length |= l->isVisible() && l->text().contains("N/m");
    QVERIFY2(per_length, "the line load's vector is labelled in N/m");
    // The tree names what each item is: the edge and the unit of a line load, the point of a
    // point support.
    const auto in_tree = [&](const QString& text) {
      return !w.caseTree()->findItems(text, Qt::MatchContains | Qt::MatchRecursive).isEmpty();
    };
    QVERIFY(in_tree("(0, 0, -100) N/m on x_max"));
    QVERIFY(in_tree("point (0.5, 0.2, 0): General constraint"));
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_line_load_editor.png")));
    w.caseTree()->selectNode({Section::Supports, NodeKind::Support, 1});
    QTest::qWait(300);
    for (const char* path : {"supports.1.on", "supports.1.location", "supports.1.fix"})
      QVERIFY2(ed->editorFor(path), path);
    QVERIFY(!ed->editorFor("supports.1.edge"));
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_point_constraint_editor.png")));
  }

  // Item 8: the preview's support legend uses the result scene's colours (one table): the
  // legend squares of the clamped plate's symmetry and clamped edges are found, in the same
  // colour, in the preview and in the result view.
  void supportColoursAreShared() {
    MainWindow w;
    QVERIFY(test::show_case_file(w, kPlate, 0.05, QSize(1300, 900)));
    QTest::qWait(200);
    const QImage preview = w.view()->snapshot();
    QVERIFY(preview.save(QDir(out_dir()).filePath("gui_preview_legend.png")));
    QVERIFY(run_to_end(w));
    QTest::qWait(200);
    const QImage result = w.view()->snapshot();
    QVERIFY(result.save(QDir(out_dir()).filePath("gui_result_legend.png")));
    // The result view is mirrored to the full model by default: its symmetry edges are then
    // interior and not in its legend, so symmetry is checked in the preview only.
    QVERIFY(count_colour(preview, scene::support_style(SupportType::Symmetry).rgb, 0.8) >= 20);
    for (SupportType t : {SupportType::Clamped}) {
      const scene::SupportStyle st = scene::support_style(t);
      const int in_preview = count_colour(preview, st.rgb, 0.8),
                in_result = count_colour(result, st.rgb, 0.8);
      qInfo("%s: %d pixels in the preview, %d in the result", st.name, in_preview, in_result);
      QVERIFY2(in_preview >= 20 && in_result >= 20, st.name);
    }
  }

  // Item 10 (GUI side): the axis views are parallel projections by default, the iso view is in
  // perspective; View > Projection forces one or the other.
  void parallelProjection() {
    MainWindow w;
    QVERIFY(test::show_case(w, test::small_plate_case()));
    w.action("view_top")->trigger();
    QVERIFY(w.view()->isParallel());
    w.action("view_iso")->trigger();
    QVERIFY(!w.view()->isParallel());
    w.action("projParallel")->trigger();
    QVERIFY(w.view()->isParallel());
    w.action("view_iso")->trigger();
    QVERIFY(w.view()->isParallel());
    w.action("projPerspective")->trigger();
    w.action("view_front")->trigger();
    QVERIFY(!w.view()->isParallel());
  }

  // Issue 16 items 2, 3, 4, 12 and the section plane (GUI side): View > Result display
  // switches the rendering layer's options, and what the scene shows follows them (SceneState).
  void resultDisplayToggles() {
    MainWindow w;
    QVERIFY(
        test::show_case_file(w, kPlate, 0.05, QSize(1300, 900)));  // quarter: symmetry x = 0, y = 0
    QVERIFY(run_to_end(w));
    // Defaults (the scene's): mirrored to the full plate, triad, min/max markers.
    QVERIFY(w.action("mirror")->isChecked() && w.action("showTriad")->isChecked() &&
            w.action("showExtrema")->isChecked() && !w.action("showLocalAxes")->isChecked());
    QCOMPARE(w.sceneState().mirror_copies, 4);
    QCOMPARE(int(w.sceneState().mirror_planes.size()), 2);
    w.action("mirror")->trigger();
    QCOMPARE(w.sceneState().mirror_copies, 1);
    w.action("mirror")->trigger();
    QCOMPARE(w.sceneState().mirror_copies, 4);
    QCOMPARE(w.sceneState().local_axis_glyphs, 0);
    w.action("showLocalAxes")->trigger();
    QVERIFY(w.sceneState().local_axis_glyphs > 0);
    // Colour bands with iso-lines at the band edges: 10 bands, 9 interior edges.
    QCOMPARE(w.sceneState().iso_line_levels, 0);
    w.action("bands10")->trigger();
    w.action("isoLines")->trigger();
    QCOMPARE(w.sceneState().iso_line_levels, 9);
    // Presentation smoothing applies to resultants only.
    auto* field = child<QComboBox>(w, "fieldCombo");
    w.action("smoothResultants")->trigger();
    field->setCurrentIndex(field->findData(int(scene::Field::MomentM11)));
    QVERIFY(w.sceneState().smoothed);
    field->setCurrentIndex(field->findData(int(scene::Field::DisplacementZ)));
    QVERIFY(!w.sceneState().smoothed);
    w.action("smoothResultants")->trigger();
    // Principal fields are offered, principal stresses too (they need the thickness).
    auto* items = qobject_cast<QStandardItemModel*>(field->model());
    QVERIFY(items);
    for (scene::Field f :
         {scene::Field::MembraneN1, scene::Field::MomentM1, scene::Field::StressS1})
      QVERIFY2(items->item(field->findData(int(f)))->isEnabled(), "principal field greyed out");
    field->setCurrentIndex(field->findData(int(scene::Field::StressS1)));
    QVERIFY(child<QComboBox>(w, "surfaceCombo")->isEnabled());  // top / mid / bottom
    QVERIFY2(w.sceneState().field_label.find("stress") != std::string::npos,
             w.sceneState().field_label.c_str());
    // Section plane: bad text is refused with the allowed forms; a plane clips the view and
    // adds the Section plot; none removes both.
    QString error;
    QVERIFY(!w.setSectionPlane("x=", &error));
    QVERIFY2(error.contains("x=VALUE"), qPrintable(error));
    QVERIFY(!w.sceneState().clipped);
    QVERIFY2(w.setSectionPlane("y=0.1", &error), qPrintable(error));
    QVERIFY(w.sceneState().clipped);
    QVERIFY(has_tab(w, "Section"));
    w.action("view_iso")->trigger();
    QTest::qWait(200);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_result_display.png")));
    // Kept in the project's view state, restored in another window.
    const QJsonObject state = w.viewState();
    QCOMPARE(state["display"].toObject()["section"].toString(), QString("y=0.1"));
    QVERIFY(w.setSectionPlane({}));
    QVERIFY(!w.sceneState().clipped);
    QVERIFY(!has_tab(w, "Section"));
    w.applyViewState(state);
    QVERIFY(w.sceneState().clipped && has_tab(w, "Section"));
    // (The mid-surface principal stress of this linear plate is zero everywhere: no iso-lines
    // are drawn for it, so the restored choices are checked on the actions.)
    QVERIFY(w.action("isoLines")->isChecked() && w.action("bands10")->isChecked());
    // A new document starts without the section.
    w.newFromCase(test::small_plate_case());
    QVERIFY(w.sectionPlaneText().isEmpty());
    QVERIFY(!has_tab(w, "Section"));
  }

  // Item 4 on a mirrored result: a click on a mirrored copy picks the model particle it comes
  // from, with the copy's position; the pick marker is drawn on that copy.
  void pickingOnMirroredCopies() {
    MainWindow w;
    QVERIFY(test::show_case_file(w, kPlate, 0.05, QSize(1300, 900)));
    QVERIFY(run_to_end(w));
    w.action("view_top")->trigger();
    QTest::qWait(200);
    auto* field = child<QComboBox>(w, "fieldCombo");
    field->setCurrentIndex(field->findData(int(scene::Field::DisplacementZ)));
    // The quarter is x, y in [0, 0.5]; its copy across x = 0 lies at x < 0, y > 0. Scan the
    // view for a pixel on that copy.
    const double dpr = w.view()->devicePixelRatioF();
    const int wpx = int(w.view()->width() * dpr), hpx = int(w.view()->height() * dpr);
    QPoint on_copy(-1, -1);
    scene::PickedValue picked;
    for (int y = 8; y < hpx && on_copy.x() < 0; y += 12)
      for (int x = 8; x < wpx && on_copy.x() < 0; x += 12) {
        const scene::PickedValue v = w.pickedAt({x, y});
        if (v.hit && v.copy > 0 && v.reference[0] < -0.1 && v.reference[1] > 0.1)
          on_copy = {x, y}, picked = v;
      }
    QVERIFY2(on_copy.x() >= 0, "no pixel on the copy across x = 0");
    // It comes from the model particle at the mirror image (-x, y).
    const Vec3 source = w.model()->particles.position[std::size_t(picked.particle)];
    QVERIFY(std::abs(source[0] + picked.reference[0]) < 1e-9);
    QVERIFY(std::abs(source[1] - picked.reference[1]) < 1e-9);
    // uz is even under the reflection: the copy shows the particle's value.
    const auto r = w.document()->result();
    const double uz = r->frames.back().displacement[std::size_t(picked.particle)][2];
    QVERIFY(std::abs(picked.value - uz) <= 1e-12 * std::max(1.0, std::abs(uz)));
    QVERIFY(w.describeAt(on_copy).contains("mirrored copy"));
    QCOMPARE(w.pickAt(on_copy), picked.particle);
    QCOMPARE(w.pickCopies().back(), picked.copy);
    QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_pick_mirrored.png")));
    // Without the mirror, the same pixel is off the model.
    w.action("mirror")->trigger();
    QVERIFY(!w.pickedAt(on_copy).hit);
  }

  // Animation export from the GUI: a PNG per saved frame into a folder, and a GIF through
  // ffmpeg (skipped where ffmpeg is not installed).
  void animationExport() {
    MainWindow w;
    QVERIFY(test::show_case(w, test::small_plate_case()));
    QVERIFY(run_to_end(w));
    const int frames = int(w.document()->result()->frames.size());
    QTemporaryDir dir;
    QString error;
    QCOMPARE(w.exportTo(MainWindow::Export::Animation, dir.filePath("png"), &error), frames);
    QCOMPARE(int(QDir(dir.filePath("png")).entryList({"frame_*.png"}).size()), frames);
    QCOMPARE(w.resultsPanel()->currentFrame(), frames - 1);  // the frame shown is restored
    if (ffmpeg_program().isEmpty()) QSKIP("ffmpeg not installed");
    QCOMPARE(w.exportTo(MainWindow::Export::Animation, dir.filePath("a.gif"), &error), frames);
    QFile gif(dir.filePath("a.gif"));
    QVERIFY2(gif.open(QIODevice::ReadOnly), qPrintable(error));
    QVERIFY(gif.read(6).startsWith("GIF8"));
  }

  // Item 11: during a static run (the roof at 0.3 m) the status bar shows the progress in per
  // cent and an ETA in s/min that is not 0 s while the run is between 10 % and 90 %
  // (screenshot gui_item11_static_eta.png); the log's durations are formatted.
  void progressAndEtaOfAStaticRun() {
    MainWindow w;
    QVERIFY(test::show_case_file(w, kRoof, 0, QSize(1500, 950), 60000));  // its 0.3 m
    // An explicit static run (the shipped roof is solved implicitly, in one Newton step).
    QVERIFY(w.document()->editProperty("analysis.static_method", "kinetic_damping", false));
    auto* progress = child<QProgressBar>(w, "runProgress");
    auto* eta = child<QLabel>(w, "etaLabel");
    w.action("live_unlimited")->trigger();  // the status at every update (the budget aside)
    w.action("run")->trigger();
    // format_duration's forms: 0.85 s, 3.2 s, 12 s, 1 min 5 s, 1 h 02 min.
    const QRegularExpression eta_text("^ETA (\\d+(\\.\\d+)? s|\\d+ min \\d+ s|\\d+ h \\d+ min)$");
    QString seen;
    const bool mid = wait_until(
        [&] {
          const int v = progress->value();  // per mille (range 0..1000)
          if (v <= 100 || v >= 900 || !eta->text().contains(QRegularExpression("\\d")))
            return false;
          seen = eta->text();
          return true;
        },
        240000);
    if (mid) QVERIFY(w.grab().save(QDir(out_dir()).filePath("gui_item11_static_eta.png")));
    QVERIFY(wait_until([&] { return idle(w); }, 240000));
    QVERIFY2(mid, "the run ended before the status showed its progress");
    QVERIFY2(eta_text.match(seen).hasMatch(), qPrintable(seen));
    QVERIFY2(!QRegularExpression("^ETA 0(\\.0+)? s$").match(seen).hasMatch(), qPrintable(seen));
    w.action("live_automatic")->trigger();
    QVERIFY(w.logPane()->toPlainText().contains(QRegularExpression("in [0-9.]+ (s|min)")));
  }

  // Item 7: Off shows no live frame, the result appears at the end; Unlimited shows them.
  void liveViewModes() {
    MainWindow w;
    w.setConfirmOnClose(false);
    Case c = test::small_plate_case();
    c.analysis.type = AnalysisType::Dynamic;
    c.analysis.end_time = 0.2;
    w.newFromCase(c);
    w.show();
    QVERIFY(wait_for_preview(w));
    w.action("live_off")->trigger();
    QCOMPARE(w.runController()->liveMode(), LiveMode::Off);
    QVERIFY(run_to_end(w));
    QCOMPARE(w.runController()->liveUpdatesSent(), 0L);
    QVERIFY(w.runController()->framesSent() > 0);  // the worker did post frames
    QVERIFY(w.document()->result()->frames.size() > 2);
    w.action("live_unlimited")->trigger();
    QVERIFY(run_to_end(w));
    QVERIFY(w.runController()->liveUpdatesSent() > 0);
    const CpuSplit cpu = w.runController()->cpuUsed();
    qInfo("display %.2f s, solver %.2f s CPU", cpu.display, cpu.solver);
    QVERIFY(cpu.solver > 0);
    QVERIFY(w.logPane()->toPlainText().contains("CPU: solver"));
  }
};

int main(int argc, char** argv) {
  set_default_surface_format();
  QApplication app(argc, argv);
  QApplication::setStyle("Fusion");
  TestGuiPost t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_gui_post.moc"
