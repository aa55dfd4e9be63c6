// The envelope Cholesky's arithmetic built for AVX2 and FMA (envelope_kernel.hpp): a module of
// its own, compiled with -mavx2 -mfma and hidden symbols, so that its Eigen kernels stay inside
// it and the rest of the program keeps running on any x86-64.
#include "core/solve/envelope_kernel.hpp"

extern "C" __attribute__((visibility("default"))) const shellsph::solve::EnvelopeModuleApi*
shellsph_envelope_module_api() {
  static const shellsph::solve::EnvelopeModuleApi api{shellsph::solve::kEnvelopeModuleVersion,
                                                      &shellsph::solve::envelope_factor_blocks};
  return &api;
}
