// The entry of the GUI and rendering module libshellsph_ui.so (see app/ui_module.hpp): the
// table of the functions the executable calls through app/ui_loader.cpp.
#include "app/ui_module.hpp"

#include "app/commands.hpp"
#include "app/snapshot_hook.hpp"
#include "app/study_plot.hpp"
#include "core/version.hpp"
#include "ui/desktop/desktop_version.hpp"
#include "ui/scene/scene_version.hpp"

namespace {

const char* qt_version() {
  static const std::string v = shellsph::desktop::qt_version();
  return v.c_str();
}

const char* vtk_version() {
  static const std::string v = shellsph::scene::vtk_version();
  return v.c_str();
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const shellsph::app::UiModuleApi*
shellsph_ui_module_api() {
  using namespace shellsph::app;
  static const UiModuleApi api{kUiModuleVersion,    SHELLSPH_VERSION,  &cmd_gui,    &cmd_render,
                               &snapshot_after_run, &write_study_plot, &qt_version, &vtk_version};
  return &api;
}
