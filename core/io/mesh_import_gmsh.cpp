#include "core/io/mesh_import_gmsh.hpp"

#include "core/model/errors.hpp"

#ifdef SHELLSPH_HAVE_GMSH
#include <dlfcn.h>
#include <mutex>

#include "core/io/gmsh_module.hpp"
#include "core/io/module_loader.hpp"
#endif

namespace shellsph::io {

#ifndef SHELLSPH_HAVE_GMSH

bool gmsh_built_in() {
  return false;
}
geometry::TriangleMesh gmsh_read(const std::string& path, const MeshImportOptions&) {
  throw InputError(
      path,
      "reading this file needs Gmsh, and this build has none (install libgmsh-dev and rebuild)");
}
double gmsh_model_size(const std::string& path, double) {
  throw InputError(
      path,
      "reading this file needs Gmsh, and this build has none (install libgmsh-dev and rebuild)");
}

#else

namespace {

// Loaded once per process (never unloaded: Gmsh keeps process-wide state).
const GmshModuleApi& module(const std::string& path) {
  static std::once_flag once;
  static const GmshModuleApi* api = nullptr;
  static std::string why;
  std::call_once(once, [] {
#ifdef SHELLSPH_GMSH_MODULE_DIR
    const char* build_dir = SHELLSPH_GMSH_MODULE_DIR;
#else
    const char* build_dir = nullptr;
#endif
    api = open_module_api<GmshModuleApi>(
        SHELLSPH_GMSH_MODULE_FILE, build_dir, RTLD_NOW | RTLD_LOCAL, SHELLSPH_GMSH_MODULE_ENTRY,
        "Gmsh module", [](const GmshModuleApi& a) { return a.version == kGmshModuleVersion; }, why);
  });
  if (!api)
    throw InputError(
        path, "reading this file needs Gmsh, whose module could not be loaded (" + why + ")");
  return *api;
}

}  // namespace

bool gmsh_built_in() {
  return true;
}

geometry::TriangleMesh gmsh_read(const std::string& path, const MeshImportOptions& o) {
  return module(path).read(path, mesh_format(path), o);
}

double gmsh_model_size(const std::string& path, double scale) {
  return module(path).model_size(path, scale);
}

#endif

}  // namespace shellsph::io
