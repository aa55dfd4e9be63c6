#pragma once
// The interface between the shellsph executable and its GUI and rendering module
// (libshellsph_ui.so, issue 15). Qt, VTK and OSMesa are about 150 shared libraries: loading
// them cost every process 0.5 s of CPU and 90 MB, also `run`, `export`, `study` and `schema`,
// which need none of them. So in a build with the GUI the executable links the core only, and
// the module (app/ui_module.cpp with app/cmd_gui.cpp, cmd_render.cpp, render_args.cpp,
// snapshot_hook_render.cpp, study_plot_render.cpp, ui/desktop and ui/scene) is loaded by
// app/ui_loader.cpp on the first command that draws: `gui`, `render`, `run --snapshot`, the
// study diagram and `--version` (which prints the Qt and VTK versions).
//
// The module takes the core from the executable (which links all of it and exports it) and
// exports only its entry and the OSMesa GLX stand-ins (app/ui_module.map). Both sides are built
// together from this header; the version and the ShellSPH version guard against a module left
// over from another build.
#include <string>

#include "core/model/shell_model.hpp"
#include "core/simulation/result.hpp"
#include "core/study/table.hpp"

namespace shellsph::app {

constexpr int kUiModuleVersion = 1;

struct UiModuleApi {
  int version;
  const char* shellsph_version;          // shellsph::version() of the build that made the module
  int (*gui)(int argc, char** argv);     // cmd_gui (app/cmd_gui.cpp)
  int (*render)(int argc, char** argv);  // cmd_render (app/cmd_render.cpp)
  int (*snapshot_after_run)(const std::string& png, const ShellModel& model,
                            const RunResult& run);  // app/snapshot_hook.hpp
  int (*write_study_plot)(const study::Study& study, const std::string& png,
                          const std::string& quantity, bool verbose);  // app/study_plot.hpp
  const char* (*qt_version)();   // the Qt runtime, e.g. "6.4.2"
  const char* (*vtk_version)();  // e.g. "9.1.0"
};

// Executable side (app/ui_loader.cpp): the module, loaded on the first call (never unloaded);
// nullptr if it cannot be loaded, with the reason (naming the file) in `why`.
const UiModuleApi* ui_module(std::string* why);

}  // namespace shellsph::app

// The module's entry (a C function returning the table) and its file name.
#define SHELLSPH_UI_MODULE_ENTRY "shellsph_ui_module_api"
#define SHELLSPH_UI_MODULE_FILE "libshellsph_ui.so"
