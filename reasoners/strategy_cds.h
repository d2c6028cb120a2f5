// SPDX-License-Identifier: AGPL-3.0-or-later
/// Meshing strategies in the CDS mesh-recipe relation (paper §3.6: "Region attributes such as
/// whether a region is thin-sheet or long-slender are stored in the mesh recipe relation").
///
/// Rows, on the cell's body entity: "strategy" = "sweep" | "residual", "reasoner" = the
/// reasoner that claimed it, "source" / "target" = the face entity ids, "walls" = the wall
/// face entity ids separated by spaces, "direction_x/y/z", "length". The reasoner sequence
/// goes into Cds::reasoners.
#pragma once

#include <string>
#include <vector>

#include "reasoners/strategy.h"
#include "vt/cds.h"

namespace vtm::reasoners {

/// Pre: store_analysis(cds, ...) ran for the topology the decomposition refers to.
void store_strategies(vt::Cds& cds, const Decomposition& d, const std::vector<std::string>& sequence);

/// The inverse of store_strategies: the sweeps the CDS records, in analysis ids (entities'
/// analysis_index), sorted by cell; walls ascending.
/// Throws InputError naming the cell when its rows are incomplete or name no analysis face.
std::vector<SweepPlan> load_sweeps(const vt::Cds& cds);

/// How many cells the CDS records as residual (store_strategies' "residual" rows).
std::size_t residual_count(const vt::Cds& cds);

}  // namespace vtm::reasoners
