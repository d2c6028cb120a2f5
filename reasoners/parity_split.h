// SPDX-License-Identifier: AGPL-3.0-or-later
/// solve_by_parity_split: a component whose parts (classes linked by equalities: the chords
/// of mapped faces) are linked only by even sums (paved faces) is solved part by part, exactly.
///
///   1. Parts: union-find over the equalities. Restricted to part P, a parity row rho is the
///      GF(2) function f_{rho,P}(y) = sum of y over rho's classes in P.
///   2. Per part, GF(2) elimination of the f_{rho,P} modulo the part's equalities (mod 2):
///      d_P of them are independent, and on any y satisfying the equalities they fix the rest.
///   3. Per part and pattern pi in {0,1}^d_P: solve_component_rows with the rows
///      f_i(y) + pi_i even. Infeasible patterns are dropped. Each feasible pattern records its
///      (perturbed) cost and the parity of every f_{rho,P} at its solution.
///   4. Master MILP: binary z_{P,pi} with cost (pattern cost - the part's best),
///      sum_pi z_{P,pi} = 1 per part, and per parity row: sum of the chosen f parities +
///      the row's constant = 2k.
/// Exact: every solution of the component is a choice of one pattern per part, and within a
/// pattern the parts are independent, so the best combination of per-pattern optima is the
/// component optimum (optimal iff the master and every pattern solve are).
/// Applies when there are >= 2 parts and every d_P <= 3 (at most 8 solves per part); returns
/// nullopt otherwise, or when a limit stops a solve, so that the caller solves jointly.
/// Source: none in the paper; the structure is Mitchell's (sum-even constraints couple the
/// otherwise independent chords) [Mitchell1997]. Deviations: not in the sources; an exact
/// decomposition added because lp_solve cannot solve the joint 5,000-curve model in
/// reasonable time (README "Toolchain notes": lp_solve).
#pragma once

#include <optional>
#include <vector>

#include "reasoners/interval_model.h"
#include "reasoners/solve_interval_component.h"

namespace vtm::reasoners {

std::optional<RowsOutcome> solve_by_parity_split(const ComponentRows& rows,
                                                 const std::vector<ReducedClass>& classes,
                                                 const std::vector<ClassCost>& costs,
                                                 const ComponentLimits& limits,
                                                 const IpSolver& solver);

}  // namespace vtm::reasoners
