#pragma once
// Optional parts of the program that live in modules of their own, loaded on first use (the
// Gmsh reader, libshellsph_gmsh.so; the GUI and rendering, libshellsph_ui.so): where a module is
// looked for and how it is opened, in one place for both.
#include <functional>
#include <string>
#include <vector>

namespace shellsph::io {

// Where the module file `file` is looked for, in order: beside the executable (the build
// folder), in ../lib/shellsph (after `cmake --install`), then `build_dir` (where this build made
// it, for test programs in sub-folders; nullptr: none).
std::vector<std::string> module_candidates(const std::string& file, const char* build_dir);

// Opens the first candidate that loads and that `check` accepts (check returns "" to accept the
// dlopen handle, or why it is not this build's module). Returns the handle, or nullptr with `why`
// saying what failed: the loader's message for a file that exists but does not load, check's
// reason, or where the module was looked for when no candidate exists.
void* open_module(const std::string& file, const char* build_dir, int dlopen_flags,
                  const std::function<std::string(void*)>& check, std::string& why);

// dlsym: the address of `name` in the module `handle`, or nullptr.
void* module_symbol(void* handle, const char* name);

// The table of functions a module hands over: its one exported function `entry` returns a
// pointer to an Api, which `accept` checks (this build's version); the first candidate that
// loads and passes gives it, nullptr otherwise with `why` (open_module), a refused module being
// "<path> is not this build's <what>".
template <class Api, class Accept>
const Api* open_module_api(const std::string& file, const char* build_dir, int dlopen_flags,
                           const char* entry, const std::string& what, Accept accept,
                           std::string& why) {
  const Api* api = nullptr;
  open_module(
      file, build_dir, dlopen_flags,
      [&](void* h) -> std::string {
        const auto f = reinterpret_cast<const Api* (*)()>(module_symbol(h, entry));
        const Api* a = f ? f() : nullptr;
        if (!a || !accept(*a)) return "is not this build's " + what;
        api = a;
        return "";
      },
      why);
  return api;
}

}  // namespace shellsph::io
