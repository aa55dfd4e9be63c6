#pragma once
// The 3D content of the main view. Results (a frame coloured by a field, scalar bar, outline,
// probe markers, support glyphs) are drawn by the rendering layer's scene::Scene; this class
// adds what the model editor needs on top: the preview of the discretised model before any run
// (grey surface, supported edges, probes) and the particle and stress-point overlays, which
// follow the deformation shown. VTK only; GUI thread only.
#include <array>
#include <memory>
#include <string>

#include "core/model/case.hpp"
#include "core/model/shell_model.hpp"
#include "core/simulation/result.hpp"
#include "ui/scene/scene.hpp"

class vtkRenderer;

namespace shellsph::desktop {

struct Overlays {
  bool surface = true, particles = true, stress_points = false, supports = true, probes = true,
       undeformed_outline = true;
  bool names = false;  // preview: the name of every edge and region beside it
};

// A named edge or surface region of the model under the mouse (ModelScene::featureAt).
// Point: a particle (MainWindow's menu offers point supports and loads there; featureAt itself
// returns edges and regions only).
struct PickedFeature {
  enum class Kind { None, Edge, Region, Point };
  Kind kind = Kind::None;
  std::string name;
  double distance_px = 0;  // Edge: distance of the pixel from the edge as drawn [device px]
  int particle = -1;       // Point: the model particle
  bool operator==(const PickedFeature& o) const { return kind == o.kind && name == o.name; }
};

class ModelScene {
 public:
  explicit ModelScene(vtkRenderer* renderer);
  ~ModelScene();
  ModelScene(const ModelScene&) = delete;
  ModelScene& operator=(const ModelScene&) = delete;

  // Replaces the model (reference configuration) and the case it came from (supports, probes).
  void setModel(const ShellModel& model, const Case& c);
  void clearModel();
  bool hasModel() const;
  // The undeformed model (no run yet, or the result does not belong to the case).
  void showPreview(const Overlays& overlays);
  // A result frame through scene::Scene; `run` gives probes, supports and the whole-run range.
  // Returns what the scene shows (field label, range, warp factor).
  scene::SceneState showFrame(const Frame& frame, const RunResult& run, scene::SceneOptions options,
                              const Overlays& overlays);
  // Points picked with the mouse (particle indices, and the mirrored copy each was picked on:
  // 0 = the modelled part), drawn as cyan markers that follow the displayed shape.
  void setPicks(const std::vector<int>& particles, const std::vector<int>& copies = {});
  // What lies under display pixel (x, y) (VTK coordinates: origin bottom left). On a result:
  // the result scene's pick (scene::Scene::pick: mirrored copies included, value with the
  // copy's sign); on the preview: the particle nearest to the surface point hit (copy 0, no
  // value). hit = false when the ray misses the model. Uses what was last shown.
  scene::PickedValue pick(int x, int y) const;
  // The named edge drawn nearest to display pixel (x, y) (VTK coordinates) when it passes within
  // `tolerance_px` device pixels of it on the screen (each edge a polyline through its
  // particles as drawn, the modelled part only); else the named surface region under the pixel
  // (imported meshes with physical surface groups); else Kind::None. An edge hidden behind the
  // surface is found too (edges are thin: the nearest on the screen wins).
  PickedFeature featureAt(int x, int y, double tolerance_px = 8.0) const;
  // Draws `f` selected: the edge as a thick lime line, the region's triangles tinted lime, with
  // the name beside it; Kind::None (or a name the model lacks) removes the selection. Cleared
  // when the model is replaced.
  void setSelection(const PickedFeature& f);
  PickedFeature selection() const;
  // The names drawn by Overlays::names (edges, then regions; empty without a model), and
  // whether they show now.
  std::vector<std::string> nameLabels() const;
  bool namesShown() const;
  // The name label of the selection (empty when none), and where it is anchored [m].
  std::string selectionLabel() const;
  Vec3 selectionAnchor() const;
  // The model particle under (x, y), -1 when nothing is hit (pick(x, y).particle).
  int pickParticle(int x, int y) const;
  // Where the particle is drawn now (reference + warp * displacement, or reference) [m].
  Vec3 displayedPosition(int particle) const;
  double modelSize() const;  // diagonal of the reference bounding box [m]
  // Reference bounding box (xmin, xmax, ymin, ymax, zmin, zmax) [m], padded by 5 % of the size
  // so that a moderately deformed shape still fits; `mirrored`: of the full shape (the model
  // and its mirrored copies about the case's symmetry planes).
  std::array<double, 6> bounds(bool mirrored = false) const;
  // After a camera fit: a result shown is kept clear of its scalar bar
  // (scene::Scene::fit_beside_bar); the preview has no bar.
  void fitBesideBar();
  // True when the last result frame was drawn with mirrored copies.
  bool showsMirrored() const;
  // The section curve of the last result frame (scene::Scene::section); empty otherwise.
  scene::SectionCurve sectionCurve() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shellsph::desktop
