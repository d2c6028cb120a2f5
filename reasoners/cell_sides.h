// SPDX-License-Identifier: AGPL-3.0-or-later
/// A consistency check of a decomposition before it is meshed: every planar face that two
/// swept cells share must have one cell on each side. A cell is the prism its plan describes
/// (its source face moved along its direction over its length); just off the face's centroid,
/// on the side of cells[0] the point must lie in cells[0]'s prism, on the other side in
/// cells[1]'s. A face both cells hold on one side means the cells overlap (a cut that left
/// a cell's faces claiming a strip that another cell holds too): meshed, the overlap would
/// be a face in four hexes.
///
/// Limitations: only planar faces whose centroid lies inside the face are tested (a ring's
/// centroid lies in its hole); curved faces are not tested.
#pragma once

#include <vector>

#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"
#include "vt/translator.h"

namespace vtm::reasoners {

/// A face shared by two swept cells that do not lie on its two sides.
struct OneSidedFace {
  vt::AFaceId face;
  vt::ABodyId a, b;  // its cells
};

/// Pre: every plan's cell, source and target are alive; tol > 0 (the reasoners' tolerance).
/// Post: the faces failing the test, ascending by face id; deterministic.
std::vector<OneSidedFace> one_sided_faces(const vt::AnalysisTopology& t, const vt::Translator& tr,
                                          const std::vector<SweepPlan>& sweeps, double tol);

}  // namespace vtm::reasoners
