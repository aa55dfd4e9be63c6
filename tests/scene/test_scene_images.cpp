// Image regression tests: snapshots and plots of synthetic runs rendered off-screen (OSMesa,
// DISPLAY unset) at 480 x 320 and compared with tests/baselines/<name>.png by the metric of
// tests/scene/image_compare.hpp. Failures write the rendered and difference images into
// <build>/tests/scene/Testing/Temporary/.
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <vtkCoordinate.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "tests/scene/image_compare.hpp"
#include "tests/scene/synthetic.hpp"

using namespace shellsph;
using namespace shellsph::scene;

namespace {

const ImageSize kSize{480, 320};
const std::string kBaselines = std::string(SHELLSPH_SOURCE_DIR) + "/tests/baselines";
const std::string kOutput = "Testing/Temporary";

Image plate_snapshot(const testing::SyntheticRun& s, Field field, CameraView camera,
                     ColourMapChoice map = ColourMapChoice::Automatic) {
  SnapshotSettings set;
  set.options.mirror = false;  // the synthetic plate is whole (its y_max "symmetry" is a label)
  set.options.field.field = field;
  set.options.field.surface = ShellSurface::Top;
  set.options.colour_map = map;
  set.camera = camera;
  set.size = kSize;
  return render_snapshot(s.model, s.run, -1, set);
}

void check(const Image& img, const std::string& name) {
  const auto r = testing::check_against_baseline(img, name, kBaselines, kOutput);
  QVERIFY2(r.passed, r.message.c_str());
}

}  // namespace

class SceneImages : public QObject {
  Q_OBJECT
 private slots:
  void plate_displacement_iso() {
    const auto s = testing::plate_run(21, 5);
    check(plate_snapshot(s, Field::DisplacementZ, CameraView::Iso), "plate_uz_iso");
  }
  void plate_von_mises_top_no_annotations() {
    const auto s = testing::plate_run(21, 5, false, false);  // no probes, no supports
    check(plate_snapshot(s, Field::VonMises, CameraView::Top), "plate_von_mises_top");
  }
  void roof_displacement_iso() {
    const auto s = testing::roof_run();
    check(plate_snapshot(s, Field::DisplacementMagnitude, CameraView::Iso), "roof_umag_iso");
  }
  void plot_history() {
    const auto s = testing::plate_run(21, 5);
    check(render_plot(history_plot(s.run, "centre"), kSize), "plot_history_centre");
  }
  void plot_convergence() {
    const auto s = testing::plate_run(21, 5);
    check(render_plot(convergence_plot(s.run), kSize), "plot_convergence");
  }
  void plot_error_time() {
    std::vector<Series> series = {{"MLS order 1", {0.5, 2, 8, 32}, {0.2, 0.06, 0.02, 0.006}},
                                  {"MLS order 2", {0.8, 3, 12, 50}, {0.05, 0.008, 0.0015, 3e-4}}};
    check(render_plot(error_time_plot(series), kSize), "plot_error_time");
  }

  // Item 3 + 2 + 4: the quarter plate mirrored to the whole plate, with the triad and the
  // min/max markers (defaults).
  void quarter_plate_mirrored_iso() {
    const auto s = testing::quarter_plate_run(11);
    SnapshotSettings set;
    set.options.field.field = Field::DisplacementX;
    set.size = kSize;
    check(render_snapshot(s.model, s.run, -1, set), "quarter_plate_ux_mirrored_iso");
  }
  // Item 2 + 12: local direction arrows, banded contours with iso-lines, sign note, parallel top.
  void quarter_plate_m12_bands_local_axes() {
    const auto s = testing::quarter_plate_run(11);
    SnapshotSettings set;
    set.options.field.field = Field::MomentM12;
    set.options.bands = 8;
    set.options.iso_lines = true;
    set.options.show_local_axes = true;
    set.camera = CameraView::Top;
    set.size = kSize;
    check(render_snapshot(s.model, s.run, -1, set), "quarter_plate_m12_bands_top");
  }
  // Principal moment m_I with its direction lines.
  void plate_principal_moment_directions() {
    const auto s = testing::plate_run(21, 5);
    SnapshotSettings set;
    set.options.mirror = false;
    set.options.field.field = Field::MomentM1;
    set.camera = CameraView::Top;
    set.size = kSize;
    check(render_snapshot(s.model, s.run, -1, set), "plate_m1_principal_top");
  }
  // Item 14: on a narrow view the bar's title and the long sign note of m_I ("> 0: tension on
  // the top (+n) face; lines: direction of m_I", about 330 px at the smallest font scale) fit
  // inside the image: their dark text pixels in the top band keep a margin from both edges
  // (before, the right-aligned note ran past the left edge).
  void long_titles_fit_a_narrow_view() {
    const auto s = testing::plate_run(21, 5);
    SnapshotSettings set;
    set.options.mirror = false;
    set.options.field.field = Field::MomentM1;
    set.options.show_caption = false;
    set.options.show_probes = false;
    set.options.show_extrema = false;
    set.camera = CameraView::Top;
    set.size = {260, 320};
    const Image img = render_snapshot(s.model, s.run, -1, set);
    std::filesystem::create_directories(kOutput);
    write_png(img, kOutput + "/long_titles_narrow.png");  // to look at
    int left = img.width, right = -1, rows_with_text = 0;
    for (int y = 0; y < img.height / 8; ++y) {  // the title and the note: the top 12 %
      bool any = false;
      for (int x = 0; x < img.width; ++x) {
        const unsigned char* p = img.pixel(x, y);
        if (p[0] < 110 && p[1] < 110 && p[2] < 110) {  // text (0.12, 0.12, 0.14), antialiased
          left = std::min(left, x), right = std::max(right, x), any = true;
        }
      }
      rows_with_text += any;
    }
    QVERIFY2(rows_with_text >= 6, qPrintable(QString::number(rows_with_text)));  // both lines
    QVERIFY2(
        left >= 2 && right <= img.width - 3,
        qPrintable(QString("text from x = %1 to %2 in %3 px").arg(left).arg(right).arg(img.width)));
    // The scalar bar's labels ("-2.89", "0.723"...) end before the right edge: no text pixel in
    // the last 2 columns over the bar's height (before, their last digits were cut there).
    int at_edge = 0, label_pixels = 0;
    for (int y = img.height / 8; y < img.height * 9 / 10; ++y)
      for (int x = img.width * 3 / 4; x < img.width; ++x) {
        const unsigned char* p = img.pixel(x, y);
        if (p[0] < 110 && p[1] < 110 && p[2] < 110) {
          ++label_pixels;
          at_edge += x >= img.width - 2;
        }
      }
    QVERIFY(label_pixels > 50);  // the labels are there
    QVERIFY2(at_edge == 0, qPrintable(QString("%1 label pixels at the right edge").arg(at_edge)));
  }
  // Item 12: an identically zero field says so instead of a fake -1..1 bar.
  void zero_field_says_zero_everywhere() {
    const auto s = testing::plate_run(21, 5);
    SnapshotSettings set;
    set.options.mirror = false;
    set.options.field.field = Field::MembraneN11;
    set.size = kSize;
    check(render_snapshot(s.model, s.run, -1, set), "plate_n11_zero");
  }
  // Clip by a section plane with the cut line drawn.
  void quarter_plate_section_clip() {
    const auto s = testing::quarter_plate_run(11);
    SnapshotSettings set;
    set.options.field.field = Field::DisplacementZ;
    set.options.section = section_from_string("y=0.1");
    set.size = kSize;
    check(render_snapshot(s.model, s.run, -1, set), "quarter_plate_uz_section");
  }
  void plot_static_history_with_cursor() {
    const auto s = testing::quarter_plate_run(5, 6);
    check(render_plot(history_plot(s.run, "centre", 3), kSize), "plot_static_history_cursor");
  }
  void plot_reaction() {
    const auto s = testing::quarter_plate_run(5, 6);
    check(render_plot(reaction_plot(s.run, "x_max"), kSize), "plot_reaction_x_max");
  }
  // At the GUI's view width beside its docks (~500 px of a 1300 px window) the bar and its
  // labels take 14 % of the width: the model (every 3D prop: surface, outline, markers) keeps
  // clear of the bar's rectangle (from its left edge to the right edge, over its height) in
  // the iso, top and front views of the mirrored quarter plate, and still spans at least half
  // of the width left of the bar. Model pixels: those that change when the 3D props are hidden
  // (the 2D ones, bar and texts, hidden in both renders).
  void model_clear_of_the_bar_at_narrow_widths() {
    const auto s = testing::quarter_plate_run(11);
    const ImageSize size{497, 450};
    for (CameraView view : {CameraView::Iso, CameraView::Top, CameraView::Front}) {
      OffscreenWindow win(size);
      apply_default_background(win.renderer());
      Scene scene(win.renderer());
      scene.set_model(s.model, s.run);
      SceneOptions o;
      o.field.field = Field::DisplacementZ;
      scene.show(s.run.frames.back(), o, &s.run);
      scene.reset_camera(view);
      const Image full = win.render();
      if (view == CameraView::Iso) {
        std::filesystem::create_directories(kOutput);
        write_png(full, kOutput + "/narrow_bar_clear_iso.png");  // to look at
      }
      vtkPropCollection* props = win.renderer()->GetViewProps();
      std::vector<vtkProp*> shown3d;
      props->InitTraversal();
      for (vtkProp* p = props->GetNextProp(); p; p = props->GetNextProp()) {
        if (p->IsA("vtkActor2D"))
          p->VisibilityOff();
        else if (p->GetVisibility())
          shown3d.push_back(p);
      }
      const Image model = win.render();
      for (vtkProp* p : shown3d) p->VisibilityOff();
      const Image background = win.render();
      const int bar_x = static_cast<int>(Scene::bar_left(size.width, size.height) * size.width);
      const int top = static_cast<int>((1 - 0.84) * size.height),
                bottom = size.height - static_cast<int>(0.12 * size.height);
      int under_bar = 0, left_px = size.width, right_px = -1;
      for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
          const unsigned char *a = model.pixel(x, y), *b = background.pixel(x, y);
          if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) <= 6) continue;
          left_px = std::min(left_px, x), right_px = std::max(right_px, x);
          under_bar += x >= bar_x && y >= top && y < bottom;
        }
      const QString what =
          QString("%1 view: model x %2..%3, bar from x %4, %5 model pixels under it")
              .arg(to_string(view))
              .arg(left_px)
              .arg(right_px)
              .arg(bar_x)
              .arg(under_bar);
      qInfo("%s", qPrintable(what));
      QVERIFY2(under_bar == 0, qPrintable(what));
      QVERIFY2(right_px - left_px >= bar_x / 2, qPrintable(what));
    }
  }
  // Item 4: picking a pixel returns the particle under it and its value.
  void pick_returns_the_value_under_the_cursor() {
    const auto s = testing::quarter_plate_run(11);
    OffscreenWindow win(kSize);
    Scene scene(win.renderer());
    scene.set_model(s.model, s.run);
    SceneOptions o;
    o.field.field = Field::DisplacementZ;
    o.warp.mode = WarpMode::True;
    scene.show(s.run.frames.back(), o, &s.run);
    scene.reset_camera(CameraView::Top);
    win.render();
    // The particle at (0.2, 0.3, 0) of the mirrored copy at (-0.2, 0.3): project it to pixels.
    const auto f = testing::full_plate_fields(-0.2, 0.3);
    auto c = vtkSmartPointer<vtkCoordinate>::New();
    c->SetCoordinateSystemToWorld();
    c->SetValue(-0.2, 0.3, f.displacement[2]);
    const int* px = c->GetComputedDisplayValue(win.renderer());
    const PickedValue p = scene.pick(px[0], px[1]);
    QVERIFY(p.hit);
    QVERIFY(p.copy > 0);
    QVERIFY2(std::abs(p.reference[0] + 0.2) < 1e-9 && std::abs(p.reference[1] - 0.3) < 1e-9,
             p.text.c_str());
    QVERIFY(std::abs(p.value - f.displacement[2]) < 1e-12);
    QVERIFY(!scene.pick(2, kSize.height - 3).hit);  // the background in the top-left corner
  }

  // The metric must catch the changes it exists for: a probe marker moved elsewhere, and a
  // different colour map. Both variants are compared with the reference rendering itself.
  void metric_fails_when_marker_moves() {
    auto s = testing::plate_run(21, 5);
    const Image ref = plate_snapshot(s, Field::DisplacementZ, CameraView::Iso);
    s.run.probes[1].particle = 21 * 3 + 3;  // "quarter" moved near the corner
    const Image moved = plate_snapshot(s, Field::DisplacementZ, CameraView::Iso);
    const auto d = testing::compare_images(moved, ref);
    qInfo("marker moved: %.3f %% of pixels differ", 100 * d.fraction);
    QVERIFY(d.same_size);
    QVERIFY(!d.matches());
    QVERIFY(d.fraction > 3 * testing::kMaxDifferingFraction);  // fails by a clear margin
  }
  void metric_fails_when_colour_map_changes() {
    const auto s = testing::plate_run(21, 5);
    const Image ref = plate_snapshot(s, Field::DisplacementZ, CameraView::Iso);
    const Image other =
        plate_snapshot(s, Field::DisplacementZ, CameraView::Iso, ColourMapChoice::Viridis);
    const auto d = testing::compare_images(other, ref);
    qInfo("colour map changed: %.3f %% of pixels differ", 100 * d.fraction);
    QVERIFY(!d.matches());
    QVERIFY(d.fraction > 0.05);
  }
  void rendering_is_repeatable() {
    const auto s = testing::plate_run(21, 5);
    const Image a = plate_snapshot(s, Field::DisplacementZ, CameraView::Iso);
    const Image b = plate_snapshot(s, Field::DisplacementZ, CameraView::Iso);
    QCOMPARE(testing::compare_images(a, b).differing, 0L);
  }
  void missing_baseline_fails_and_writes_image() {
    QTemporaryDir dir;
    const std::string d = dir.path().toStdString();
    const auto s = testing::plate_run(11, 2);
    const Image img = plate_snapshot(s, Field::DisplacementZ, CameraView::Top);
    const auto r =
        testing::check_against_baseline(img, "absent", d + "/baselines", d + "/out", false);
    QVERIFY(!r.passed);
    QVERIFY(std::filesystem::exists(d + "/out/absent.png"));
    const Image back = read_png(d + "/out/absent.png");
    QCOMPARE(testing::compare_images(back, img).differing, 0L);  // PNG round trip is lossless
  }
  void mismatch_writes_difference_image() {
    QTemporaryDir dir;
    const std::string d = dir.path().toStdString();
    const auto s = testing::plate_run(11, 2);
    const Image a = plate_snapshot(s, Field::DisplacementZ, CameraView::Top);
    const Image b =
        plate_snapshot(s, Field::DisplacementZ, CameraView::Top, ColourMapChoice::Viridis);
    std::filesystem::create_directories(d + "/baselines");
    write_png(a, d + "/baselines/x.png");
    const auto r = testing::check_against_baseline(b, "x", d + "/baselines", d + "/out", false);
    QVERIFY(!r.passed);
    QVERIFY(std::filesystem::exists(d + "/out/x.diff.png"));
    QVERIFY(std::filesystem::exists(d + "/out/x.png"));
  }
};

QTEST_GUILESS_MAIN(SceneImages)
#include "test_scene_images.moc"
