// SPDX-License-Identifier: AGPL-3.0-or-later
/// The integer programs of interval assignment (interval_problem.h), as IpModels, and the
/// closed-form pieces around them: the cost of a class of equal curves, its minimiser, and the
/// goal window with its optimality certificate.
///
/// Columns of a component model (variable order, house style §10):
///   y_c   one integer per class, in class order (bounds: the window)
///   d_cm  one continuous per (class, distinct member goal g), cost w = sum of 1/g_m
///   k_s   one integer >= 0 per parity row
/// Rows:  d - y >= -g,  d + y >= g,  and the hull cut  d >= (g - f) + (2f + 1 - 2g)(y - f),
///        f = floor g (the chord of |y - g| between f and f + 1: with it the LP relaxation of
///        one curve is integral), for each d;  sum c y = rhs per equality;
///        sum y + parity - 2 k = 0 per parity row.
/// The unreduced model is the same with one y per variable (x_i, fixed ones as equal bounds),
/// every equality and even sum as given.
/// Source: [Mitchell1997] (sum-even as 2k), README "Toolchain notes": lp_solve (the hull cut). Deviations: a
/// class keeps one d per distinct goal, so that the reduced objective equals the unreduced one
/// exactly (the "combined goal" of a class would be a different objective).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "reasoners/interval_problem.h"
#include "reasoners/interval_reduction.h"
#include "reasoners/ip_solver.h"

namespace vtm::reasoners {

/// sum over members of w_m |y - g_m| - t_m y, members with equal goals merged.
struct ClassCost {
  std::vector<std::pair<double, double>> pieces;  // (goal, summed weight), ascending goal
  double tie = 0;                                 // summed tie weights t_m
  double value(int y) const;                      // the true cost, without the tie term
  double perturbed(int y) const { return value(y) - tie * y; }
};

/// t_i = 1e-7 w_i (2 - i / n) (see interval_problem.h "Ties").
double tie_weight(const IntervalProblem& p, int var);
ClassCost class_cost(const IntervalProblem& p, const ReducedClass& c);

/// The integer y in [lo, hi] with y % 2 == parity (parity < 0: any) of least perturbed cost,
/// ties to the larger y; nullopt if there is none. Complexity: O(pieces^2).
std::optional<int> best_value(const ClassCost& cost, int lo, int hi, int parity);

struct Window {
  int lower = 0, upper = 0;
  friend bool operator==(const Window&, const Window&) = default;
};

/// [max(lower, floor(g_min / 4)), min(upper, ceil(4 g_max) + 2)], never empty.
Window goal_window(const ClassCost& cost, const ReducedClass& c);

/// Certificate for a window: a solution of true cost F whose classes have lower bounds LB_c
/// (least cost in their full bounds) is optimal for the full bounds if each window edge e
/// with a value beyond it satisfies cost(e -/+ 1) - LB_c > F - sum LB. Returns the windows
/// widened to where that holds (equal to `windows` iff certified). costs[i], classes[i] and
/// windows[i] describe the component's i-th class. Pre: each window within its bounds.
std::vector<Window> certified_windows(const std::vector<ClassCost>& costs,
                                      const std::vector<ReducedClass>& classes,
                                      const std::vector<Window>& windows, double total_cost);

/// A self-contained set of rows over some classes: a component of the reduced problem, or a
/// part of one with pattern parity rows (parity_split.h).
struct ComponentRows {
  std::vector<int> classes;                 // class ids, ascending
  std::vector<ReducedEquality> equalities;  // over those classes only
  std::vector<ReducedParity> parities;      // over those classes only
};

ComponentRows component_rows(const ReducedProblem& r, const IntervalComponent& component);

struct ComponentModel {
  IpModel model;
  int classes = 0;  // the first `classes` columns are the y of rows.classes, in order
};

/// Pre: windows[i] belongs to rows.classes[i]; costs indexed by class id.
ComponentModel build_component_model(const ComponentRows& rows, const std::vector<ClassCost>& costs,
                                     const std::vector<Window>& windows, bool hull_cut);

/// One model of the whole problem: the first p.vars.size() columns are x.
IpModel build_unreduced_model(const IntervalProblem& p, bool hull_cut);

}  // namespace vtm::reasoners
