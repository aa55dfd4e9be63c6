#pragma once
// SHELLSPH_CLONES: a function built twice, for x86-64 with AVX2 (picked at load time when the
// processor has it) and for the baseline. Neither build has FMA and neither reassociates, so
// the two do the same operations in the same order and give bitwise the same results.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SHELLSPH_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SHELLSPH_CLONES
#endif

namespace shellsph {
// Whether the processor has AVX2 and FMA (the builds of the envelope module and of the Gram
// product that fuse multiply-adds).
inline bool cpu_has_avx2_fma() {
#if defined(__x86_64__) && defined(__GNUC__)
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}
}  // namespace shellsph
