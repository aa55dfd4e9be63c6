#pragma once
// SHELLSPH_CLONES: a function built twice, for x86-64 with AVX2 (picked at load time when the
// processor has it) and for the baseline. Neither build has FMA and neither reassociates, so
// the two do the same operations in the same order and give bitwise the same results.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SHELLSPH_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SHELLSPH_CLONES
#endif
