#pragma once
// The linear solver of implicit statics: one enumeration for the case field
// analysis.linear_solver, the solvers (spd_solver.hpp) and the run log.
#include "core/model/names.hpp"

namespace shellsph {
namespace solve {
enum class LinearSolver { Automatic, Direct, Iterative };
}  // namespace solve

template <>
struct NameTable<solve::LinearSolver> {
  static constexpr NameRow<solve::LinearSolver> rows[] = {
      {solve::LinearSolver::Automatic, "automatic", "Automatic (direct unless it does not fit)"},
      {solve::LinearSolver::Direct, "direct", "Direct (sparse Cholesky)"},
      {solve::LinearSolver::Iterative, "iterative", "Iterative (conjugate gradients)"}};
};
static_assert(rows_in_order<solve::LinearSolver>());

}  // namespace shellsph
