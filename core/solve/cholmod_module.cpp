// The CHOLMOD module: the one shared object of the program that links CHOLMOD (and through it
// METIS, LAPACK and the BLAS). It only hands the core the functions it calls
// (cholmod_module.hpp); spd_solver.cpp loads it on first use.
#include "core/solve/cholmod_module.hpp"

extern "C" __attribute__((visibility("default"))) const shellsph::solve::CholmodApi*
shellsph_cholmod_module_api() {
  static const shellsph::solve::CholmodApi api{shellsph::solve::kCholmodModuleVersion,
                                               &cholmod_start,
                                               &cholmod_finish,
                                               &cholmod_analyze,
                                               &cholmod_factorize,
                                               &cholmod_solve,
                                               &cholmod_free_factor,
                                               &cholmod_free_dense};
  return &api;
}
