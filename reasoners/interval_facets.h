// SPDX-License-Identifier: AGPL-3.0-or-later
/// Hard goals of faceted curves: a curved edge is the polygon OpenSCAD made of it, divided at
/// its corners so that the mesh's boundary is the model's boundary (reasoners/recipe.h). Each
/// such edge gets k x facets divisions, k in {1, 2}.
///
/// One k per class. Edges tied together by the problem's equalities (a wall's bottom = top, a
/// sweep's source edge = its target edge, ...) take one k: the divisions of a chain of arcs are
/// then k times its facet count whatever way the chain is cut into edges, so that a ring of
/// 18 facets whole on one side of a wall and cut into arcs of 5 + 13 on the other gets
/// 18 = 5 + 13 (or 36 = 10 + 26) on both. Doubling edge by edge (each odd edge in two) is
/// not additive: 18 = 10 + 26 cannot hold.
/// Which k. 1, unless a paved loop (an EvenSum) made only of faceted edges would be odd with
/// the current k, or would have fewer than 6 nodes where the caller asks for 6 (a hole of 23
/// facets alone in its loop, a small polygonal hole): then every class of that loop takes
/// k = 2; repeated until no such loop changes (k only grows, so this ends). A loop that holds
/// a free edge is left to the solver, which makes it even with that edge, unless the loops
/// and equalities together cannot all hold mod 2 with the current k (two paved loops sharing
/// one free edge, 10 + 7 facets on one side of it and 9 + 3 on the other): then the odd
/// faceted curves of the contradiction (GF(2) elimination, interval_elimination.h) take k = 2.
/// Fixed before. A variable fixed before the call (a frozen curve of an update, paper §5.1)
/// keeps its value: in a loop's parity it counts with that value, a loop of faceted and fixed
/// curves only is decided as one of faceted curves only, and a class with a fixed faceted
/// member is locked at that member's multiplier (value / facets; 1 unless that is 2), so
/// the curves tied to it follow it and are never doubled. A contradiction left is the
/// reduction's to report. Without such variables the multipliers are as they were.
/// Classes: union-find over every variable of every equality (both sides), free variables
/// included, so that two curves tied through a band or a free edge share k too.
/// Determinism: k depends only on the problem, not on the order of unions.
/// Source: paper §3.4 (hard goals; even-sum constraints of paved faces), [Mitchell1997].
/// Deviations: the doubling is a heuristic of this implementation, not the paper's.
#pragma once

#include <vector>

#include "reasoners/interval_problem.h"

namespace vtm::reasoners {

/// The multiplier k (1 or 2) of every variable; 0 for a variable with facets[v] <= 1 (not
/// faceted). `six[s]`: even sum s also needs >= 6 nodes.
/// Pre: facets.size() == p.vars.size(), six.size() == p.even_sums.size(), indices in range.
/// Complexity: O((V + E) * C) plus one GF(2) elimination per round, C the number of classes
/// that become 2 (usually 0 or a few).
std::vector<int> facet_multipliers(const IntervalProblem& p, const std::vector<int>& facets, const std::vector<bool>& six);

/// Sets p.vars[v].fixed = k_v * facets[v] for every faceted variable (facet_multipliers) not
/// fixed before. Pre: as facet_multipliers. Post: the faceted variables are fixed (those fixed
/// before unchanged), the others unchanged.
void fix_faceted(IntervalProblem& p, const std::vector<int>& facets, const std::vector<bool>& six);

}  // namespace vtm::reasoners
