#include "core/io/module_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

namespace shellsph::io {

std::vector<std::string> module_candidates(const std::string& file, const char* build_dir) {
  std::vector<std::string> out;
  std::string exe(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", exe.data(), exe.size() - 1);
  if (n > 0) {
    exe.resize(static_cast<std::size_t>(n));
    const std::string dir = exe.substr(0, exe.rfind('/') + 1);
    out.push_back(dir + file);
    out.push_back(dir + "../lib/shellsph/" + file);
  }
  if (build_dir) out.push_back(std::string(build_dir) + "/" + file);
  return out;
}

void* open_module(const std::string& file, const char* build_dir, int dlopen_flags,
                  const std::function<std::string(void*)>& check, std::string& why) {
  why.clear();
  for (const std::string& path : module_candidates(file, build_dir)) {
    void* h = ::dlopen(path.c_str(), dlopen_flags);
    if (!h) {
      const char* e = ::dlerror();
      if (::access(path.c_str(), F_OK) == 0) why = e ? e : path + " does not load";
      continue;
    }
    const std::string refused = check(h);
    if (refused.empty()) return h;
    why = path + " " + refused;
  }
  if (why.empty()) {
    why = file + " was not found beside the executable or in ../lib/shellsph";
    if (build_dir) why += " or in " + std::string(build_dir);
  }
  return nullptr;
}

void* module_symbol(void* handle, const char* name) {
  return ::dlsym(handle, name);
}

}  // namespace shellsph::io
