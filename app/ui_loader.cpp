// The executable's side of the GUI and rendering module (see app/ui_module.hpp): the commands
// and hooks that draw, forwarded to libshellsph_ui.so, which is loaded on the first of them.
// Only in builds with the GUI (SHELLSPH_GUI=ON); a headless build has the fallbacks of main.cpp,
// app/snapshot_hook_default.cpp and app/study_plot_default.cpp instead.
#include <cstdio>
#include <cstring>
#include <dlfcn.h>
#include <mutex>
#include <unistd.h>
#include <vector>

#include "app/commands.hpp"
#include "app/snapshot_hook.hpp"
#include "app/study_plot.hpp"
#include "app/ui_module.hpp"
#include "core/version.hpp"

namespace shellsph::app {
namespace {

// Like the Gmsh module (core/io/mesh_import_gmsh.cpp): beside the executable (the build folder),
// in ../lib/shellsph (after `cmake --install`), then where this build made it (test programs
// in sub-folders).
std::vector<std::string> module_candidates() {
  std::vector<std::string> out;
  std::string exe(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", exe.data(), exe.size() - 1);
  if (n > 0) {
    exe.resize(static_cast<std::size_t>(n));
    const std::string dir = exe.substr(0, exe.rfind('/') + 1);
    out.push_back(dir + SHELLSPH_UI_MODULE_FILE);
    out.push_back(dir + "../lib/shellsph/" SHELLSPH_UI_MODULE_FILE);
  }
#ifdef SHELLSPH_UI_MODULE_DIR
  out.push_back(SHELLSPH_UI_MODULE_DIR "/" SHELLSPH_UI_MODULE_FILE);
#endif
  return out;
}

// RTLD_GLOBAL: the module's GLX stand-ins must come ahead of libGL's for VTK's GLEW (see
// docs/rendering.md), and Qt's plugins, loaded later, resolve against what the module brought.
const UiModuleApi* load(std::string& why) {
  for (const std::string& file : module_candidates()) {
    void* h = ::dlopen(file.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!h) {
      if (::access(file.c_str(), F_OK) == 0) {
        const char* e = ::dlerror();
        why = e ? e : file + " does not load";
      }
      continue;
    }
    using Entry = const UiModuleApi* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(h, SHELLSPH_UI_MODULE_ENTRY));
    const UiModuleApi* api = entry ? entry() : nullptr;
    if (api && api->version == kUiModuleVersion &&
        std::strcmp(api->shellsph_version, shellsph::version()) == 0)
      return api;
    why = file + " is not this build's GUI and rendering module";
  }
  if (why.empty()) {
    why = std::string(SHELLSPH_UI_MODULE_FILE) +
          " was not found beside the executable, in "
          "../lib/shellsph";
#ifdef SHELLSPH_UI_MODULE_DIR
    why += " or in " SHELLSPH_UI_MODULE_DIR;
#endif
  }
  return nullptr;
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
