// The executable's side of the GUI and rendering module (see app/ui_module.hpp): the commands
// and hooks that draw, forwarded to libshellsph_ui.so, which is loaded on the first of them.
// Only in builds with the GUI (SHELLSPH_GUI=ON); a headless build has the fallbacks of main.cpp,
// app/snapshot_hook_default.cpp and app/study_plot_default.cpp instead.
#include <cstdio>
#include <cstring>
#include <dlfcn.h>
#include <mutex>

#include "app/commands.hpp"
#include "app/snapshot_hook.hpp"
#include "app/study_plot.hpp"
#include "app/ui_module.hpp"
#include "core/io/module_loader.hpp"
#include "core/version.hpp"

namespace shellsph::app {
namespace {

// RTLD_GLOBAL: the module's GLX stand-ins must come ahead of libGL's for VTK's GLEW (see
// docs/rendering.md), and Qt's plugins, loaded later, resolve against what the module brought.
// Looked for as the Gmsh module is (core/io/module_loader.hpp).
const UiModuleApi* load(std::string& why) {
#ifdef SHELLSPH_UI_MODULE_DIR
  const char* build_dir = SHELLSPH_UI_MODULE_DIR;
#else
  const char* build_dir = nullptr;
#endif
  return io::open_module_api<UiModuleApi>(
      SHELLSPH_UI_MODULE_FILE, build_dir, RTLD_NOW | RTLD_GLOBAL, SHELLSPH_UI_MODULE_ENTRY,
      "GUI and rendering module",
      [](const UiModuleApi& a) {
        return a.version == kUiModuleVersion &&
               std::strcmp(a.shellsph_version, shellsph::version()) == 0;
      },
      why);
}

int unavailable(const char* command) {
  std::string why;
  ui_module(&why);
  std::fprintf(stderr,
               "shellsph %s: needs the GUI and rendering module, which cannot be loaded: %s\n",
               command, why.c_str());
  return kExitUnavailable;
}

}  // namespace

const UiModuleApi* ui_module(std::string* why) {
  static std::once_flag once;
  static const UiModuleApi* api = nullptr;
  static std::string reason;
  std::call_once(once, [] { api = load(reason); });
  if (!api && why) *why = reason;
  return api;
}

int cmd_gui(int argc, char** argv) {
  const UiModuleApi* m = ui_module(nullptr);
  return m ? m->gui(argc, argv) : unavailable(argv[0]);
}

int cmd_render(int argc, char** argv) {
  const UiModuleApi* m = ui_module(nullptr);
  return m ? m->render(argc, argv) : unavailable(argv[0]);
}

int snapshot_after_run(const std::string& png, const ShellModel& model, const RunResult& run) {
  if (const UiModuleApi* m = ui_module(nullptr)) return m->snapshot_after_run(png, model, run);
  std::string why;
  ui_module(&why);
  std::fprintf(stderr, "shellsph run: --snapshot %s: the rendering module cannot be loaded: %s\n",
               png.c_str(), why.c_str());
  return kExitUnavailable;
}

int write_study_plot(const study::Study& s, const std::string& png, const std::string& quantity,
                     bool verbose) {
  if (const UiModuleApi* m = ui_module(nullptr))
    return m->write_study_plot(s, png, quantity, verbose);
  if (verbose) {
    std::string why;
    ui_module(&why);
    std::printf(
        "note: %s not written: the rendering module cannot be loaded (%s); study.csv and "
        "study.md hold the same data\n",
        png.c_str(), why.c_str());
  }
  return kExitUnavailable;
}

}  // namespace shellsph::app
