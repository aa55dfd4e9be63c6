#pragma once
// What the two arc-length snap-through tests (test_arc_length: the arch, test_cap_snap: the
// cap) check alike on the solver's path, written once. Each function returns what is wrong, or
// an empty string when the check holds (QVERIFY2(msg.isEmpty(), qPrintable(msg)) in the test).
#include <QString>
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/simulation/simulation.hpp"
#include "core/simulation/solver.hpp"

namespace testing {

// The increment at the first maximum of the load along a path (the limit point).
inline std::size_t first_top(const std::vector<double>& load) {
  std::size_t top = 0;
  while (top + 1 < load.size() && load[top + 1] >= load[top]) ++top;
  return top;
}

// The path rises to a maximum and then falls below `fall` times it.
inline QString passes_the_limit(const std::vector<double>& load, double fall) {
  const std::size_t top = first_top(load);
  if (top == 0 || top + 1 >= load.size()) return "no fall of the load along the path";
  const double lowest = *std::min_element(load.begin() + top, load.end());
  if (!(lowest < fall * load[top]))
    return QString("lowest load %1 after the maximum %2").arg(lowest).arg(load[top]);
  return {};
}

// The largest count of negative pivots of a tangent along the path (the run's notes: "...,
// tangent with N negative pivots"); 0 when every tangent was positive definite.
inline int most_negative_pivots(const shellsph::Solver::ImplicitReport& rep) {
  int most = 0;
  for (const std::string& n : rep.notes) {
    const std::size_t k = n.find("tangent with ");
    if (k != std::string::npos) most = std::max(most, std::atoi(n.c_str() + k + 13));
  }
  return most;
}

// Load control on the same model (10 increments of at most 6 Newton iterations, so that it
// cuts back soon) cannot pass the limit point: it stops below `limit` (times `margin`, the
// test's tolerance on the limit) and says why.
inline QString load_control_stops_at_the_limit(const shellsph::Case& c, double tol,
                                               double full_load, double limit, double margin) {
  shellsph::Setup s = shellsph::prepare(c);
  shellsph::Solver solver(s);
  const shellsph::Solver::ImplicitReport rep = solver.solve_implicit(10, tol, 6, nullptr);
  if (rep.converged) return "load control converged past the limit point";
  if (rep.message.find("limit point") == std::string::npos)
    return QString("the message does not name the limit point: %1")
        .arg(QString::fromStdString(rep.message));
  const double reached = solver.load_scale() * full_load;
  if (!(reached < limit * margin))
    return QString("load control reached %1, the limit is %2").arg(reached).arg(limit);
  return {};
}

}  // namespace testing
