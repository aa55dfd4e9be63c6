#pragma once
// The arithmetic of the envelope Cholesky (envelope.hpp) on raw memory, so that it can be built
// twice: into the core for any x86-64, and into the module libshellsph_envelope_avx2.so with
// AVX2 and FMA (Eigen's kernels for 4-wide vectors with fused multiply-add: the roof's 700
// equations factorised in about a third of the instructions), which the core loads when the
// processor has both. The module's results agree with the core's to round-off, not bitwise.

namespace shellsph::solve {

constexpr int kEnvelopeModuleVersion = 2;

// L L^T of the lower triangle of an n x n matrix A in column blocks of `block`, the rows past
// last[j] having no entry in columns <= j. A is held by columns with the leading dimension ld,
// A(i, j) at a[i + j * ld]: with ld = n the whole array, with ld < n a band (column j's rows j ..
// j + ld, every one at its own place), which holds the factorisation when every block's rows
// stay within it: for each block of columns c .. c + block - 1 (e the larger of last[c + block
// - 1] and c + block - 1), e - c < ld (EnvelopeCholesky::analyse). Returns -1, or the first
// column (0-based) whose pivot is not positive.
int envelope_factor_blocks(double* a, int n, int ld, const int* last, int block);

// The last row with an entry in the block of columns c .. c + b - 1: the larger of last[c + b
// - 1] and the block's own last row (the factorisation, its band and its solves all read it).
inline int envelope_block_end(const int* last, int c, int b) {
  return last[c + b - 1] > c + b - 1 ? last[c + b - 1] : c + b - 1;
}

struct EnvelopeModuleApi {
  int version;
  int (*factor)(double* a, int n, int ld, const int* last, int block);
};

}  // namespace shellsph::solve

#define SHELLSPH_ENVELOPE_MODULE_ENTRY "shellsph_envelope_module_api"
#define SHELLSPH_ENVELOPE_MODULE_FILE "libshellsph_envelope_avx2.so"
