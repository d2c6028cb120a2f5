// SPDX-License-Identifier: AGPL-3.0-or-later
/// solve_interval_component: one independent part of a reduced interval problem
/// (interval_reduction.h), solved on its own.
///
///   one class, no equality   closed form: the best value within the full bounds, with the
///                            parity its loops require (best_value)
///   parity rows linking      parity split (parity_split.h): each equality-linked part solved
///   several parts            per parity pattern, then a small master problem picks patterns
///   otherwise                the component MILP (interval_model.h) with the IpSolver:
///     1. in the goal windows (if tightening); infeasible there -> the full bounds;
///     2. optimal -> certify the windows; not certified -> widen them to where the
///        certificate holds and solve again;
///     3. no solution within the limits -> fallback: the LP relaxation y*, then the MILP in
///        boxes [floor y* - r, ceil y* + r], r = 0, 1, 2, 4, 8, stopping at the first integer
///        solution found (status suboptimal).
/// Post: values satisfy the component's rows; `optimal` iff proven (closed form, or the MILP
/// optimal and its window certified or full).
/// Source: paper §3.4 (one LPSolve program per recipe); README "Toolchain notes": lp_solve (split into
/// components, hull cut, timeouts, LP relaxation + rounding + repair). Deviations: the repair
/// after rounding is a small MILP around y* instead of a hand-written parity search, so that
/// equalities are repaired too.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "kernel/expected.h"
#include "reasoners/interval_model.h"
#include "reasoners/interval_problem.h"
#include "reasoners/interval_reduction.h"
#include "reasoners/ip_solver.h"

namespace vtm::reasoners {

struct ComponentLimits {
  std::chrono::steady_clock::time_point deadline;           // for steps 1 and 2
  std::chrono::steady_clock::time_point fallback_deadline;  // for step 3 (>= deadline)
  std::int64_t max_nodes = 0;
  bool hull_cut = true;
  bool tighten_bounds = true;
};

struct ComponentResult {
  std::vector<int> values;   // one per component class
  bool optimal = true;
  bool closed_form = false;
  bool widened = false;
  bool fallback = false;
  int parts = 0;             // parts of a parity split; 0: solved as one
  int columns = 0, rows = 0;
  std::int64_t nodes = 0;
};

struct RowsOutcome {
  IpStatus status = IpStatus::Failed;  // Optimal, Feasible, Infeasible or NoSolution
  ComponentResult result;              // valid when Optimal or Feasible
};

/// Closed form or MILP steps 1-3 (no split). classes and costs are indexed by class id.
/// Post: Optimal: proven; Feasible: not proven; Infeasible: proven (by the solver or the
/// closed form); NoSolution: nothing found, the fallback included.
RowsOutcome solve_component_rows(const ComponentRows& rows, const std::vector<ReducedClass>& classes,
                                 const std::vector<ClassCost>& costs, const ComponentLimits& limits,
                                 const IpSolver& solver);

/// Pre: costs indexed by class id of r; component from r.components.
/// On no solution: Diagnostic "infeasible" (the solver proved it) or "no_solution" (limits),
/// naming the component's constraints.
Expected<ComponentResult> solve_interval_component(const IntervalProblem& p, const ReducedProblem& r,
                                                   const IntervalComponent& component,
                                                   const std::vector<ClassCost>& costs,
                                                   const ComponentLimits& limits,
                                                   const IpSolver& solver);

}  // namespace vtm::reasoners
