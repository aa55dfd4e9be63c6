#pragma once
// The interface between the core and the CHOLMOD module (core/solve/cholmod_module.cpp, a
// shared object spd_solver.cpp loads on the first factorisation that needs it). CHOLMOD and
// what it links (METIS, LAPACK, OpenBLAS, gfortran) made every process start slower (dynamic
// linking of 16,000 relocations: `shellsph help run` 0.012 s of CPU with them linked, 0.005 s
// without); a run that factorises nothing, or only small systems (SpdSolver::envelope_size),
// never loads them. Both sides are built together
// from this header; the version guards against a module left over from another build.
#include <suitesparse/cholmod.h>

namespace shellsph::solve {

constexpr int kCholmodModuleVersion = 2;

// The CHOLMOD functions the solver calls (the 32-bit integer interface).
struct CholmodApi {
  int version;
  decltype(&cholmod_start) start;
  decltype(&cholmod_finish) finish;
  decltype(&cholmod_analyze) analyze;
  decltype(&cholmod_factorize) factorize;
  decltype(&cholmod_solve) solve;
  decltype(&cholmod_free_factor) free_factor;
  decltype(&cholmod_free_dense) free_dense;
  // CHOLMOD's memory (cholmod_module.cpp): blocks of at least mapped_block bytes in mappings of
  // their own, 2 MB aligned and marked for huge pages; smaller ones from malloc. Here for tests.
  std::size_t mapped_block;
  void* (*block_malloc)(std::size_t);
  void* (*block_calloc)(std::size_t, std::size_t);
  void* (*block_realloc)(void*, std::size_t);
  void (*block_free)(void*);
};

// The module, loaded on first use (spd_solver.cpp); throws with the reason when it cannot be.
const CholmodApi& cholmod_module();

}  // namespace shellsph::solve

// The module's one exported symbol.
#define SHELLSPH_CHOLMOD_MODULE_ENTRY "shellsph_cholmod_module_api"
#define SHELLSPH_CHOLMOD_MODULE_FILE "libshellsph_cholmod.so"
