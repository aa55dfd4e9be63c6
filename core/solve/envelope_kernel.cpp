#include "core/solve/envelope_kernel.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace shellsph::solve {

int envelope_factor_blocks(double* a, int n, int ld, const int* last, int block) {
  // Blocks of A within the band read and write only their own entries: the lower triangles of
  // the diagonal blocks (the unblocked L L^T, the triangular solve and the rank update read and
  // write no upper part, whose places in a band are other columns'), the rectangles below them.
  Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>> l(a, n, n, Eigen::OuterStride<>(ld));
  for (int c = 0; c < n; c += block) {
    const int b = std::min(block, n - c);
    const int m = envelope_block_end(last, c, b) - (c + b - 1);
    auto a11 = l.block(c, c, b, b);
    const Eigen::Index bad = Eigen::internal::llt_inplace<double, Eigen::Lower>::unblocked(a11);
    if (bad >= 0) return c + static_cast<int>(bad);
    if (m == 0) continue;
    auto a21 = l.block(c + b, c, m, b);
    a11.adjoint().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(a21);
    l.block(c + b, c + b, m, m).selfadjointView<Eigen::Lower>().rankUpdate(a21, -1.0);
  }
  return -1;
}

}  // namespace shellsph::solve
