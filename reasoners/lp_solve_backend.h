// SPDX-License-Identifier: AGPL-3.0-or-later
/// make_lp_solve_backend: the IpSolver on lp_solve 5.5 (the solver of paper §3.4, [24]).
///
/// Pre: none.  Post: a stateless backend; each solve() builds, solves and frees one lprec.
/// Branch and bound: depth first, ceiling branch first (more divisions first, the direction
/// the interval reasoner prefers at equal cost), lp_solve's default gaps.
/// Limits: IpLimits::time_limit_s and max_nodes are checked by an abort callback, so they
/// work below lp_solve's whole-second set_timeout.
///
/// Source: README "Toolchain notes": lp_solve. Deviations: the gotchas are handled here, not by callers:
/// duplicate columns of a row are summed (lp_solve drops one), and every row is copied before
/// add_constraintex sorts it in place.
#pragma once

#include <memory>

#include "reasoners/ip_solver.h"

namespace vtm::reasoners {

std::unique_ptr<IpSolver> make_lp_solve_backend();

}  // namespace vtm::reasoners
