#pragma once
// The one table of annotation colours and names: support conditions and probe markers look and
// read the same in the model preview (before a run) and in the result scene, so that a colour
// means one thing everywhere. Plain C++ (no VTK).
#include "core/model/case.hpp"

namespace shellsph::scene {

struct SupportStyle {
  const char* name;  // legend text, e.g. "Simply supported"
  double rgb[3];
};
SupportStyle support_style(SupportType type);

// Probe markers: magenta, a colour absent from both colour maps.
inline constexpr double kProbeRgb[3] = {0.95, 0.10, 0.55};
// Points picked with the mouse: cyan, distinct from probes, supports and both colour maps.
inline constexpr double kPickRgb[3] = {0.0, 0.80, 0.90};
// An edge or surface region selected in the view (to attach a support or a load): lime, apart
// from the support colours (symmetry is a darker green) and the preview's grey surface.
inline constexpr double kSelectionRgb[3] = {0.55, 0.95, 0.05};

}  // namespace shellsph::scene
