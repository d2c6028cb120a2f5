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

/// Two swept cells whose prisms overlap, found from the inside: points just inside each
/// planar face of a cell (off its centroid and near each convex corner of its outer loop,
/// 100 x tol in from the corner, 10 x tol in from the face, where they lie in the face and in
/// the cell's own prism) must lie in no other cell's prism. Catches overlaps the faces'
/// centroids miss (a strip along one side).
///
/// Not an error here: a face that reaches beyond its cell's prism (a cut that did not split a
/// face across its path). The mesh is then valid when the neighbour's layers happen to meet
/// the face's nodes (seed 13000464: two pocket columns side by side) and not otherwise (seed
/// 13000172: a rib's foot face over a neighbour's top); telling the two apart needs the
/// meshes, so such faces are left to the self-check.
struct OverlappingCells {
  vt::ABodyId a, b;  // a < b
  vt::AFaceId face;  // the face of a whose sample lies in b
};

/// Pre: as one_sided_faces. Post: one entry per overlapping pair, ascending; deterministic.
/// Complexity: O(samples x cells x source size).
std::vector<OverlappingCells> overlapping_cells(const vt::AnalysisTopology& t, const vt::Translator& tr,
                                                const std::vector<SweepPlan>& sweeps, double tol);

/// A boundary face of a swept cell with another swept cell's prism just beyond it: points
/// just outside the face (its samples as in overlapping_cells, 10 x tol out) lie in the other
/// cell. The face should have been split where the other cell stands on it (seed 13000172: a
/// prism cut left the plate cell's top face reaching under a rib's foot); meshed, the strip
/// would be a boundary face and an interface at once, whose nodes need not meet.
struct CoveredBoundaryFace {
  vt::AFaceId face;
  vt::ABodyId cell, other;  // the face's cell; the first cell (in the plans' order) beyond it
};

/// Pre: as one_sided_faces. Post: ascending by face; deterministic.
/// Complexity: O(boundary samples x cells x source size).
std::vector<CoveredBoundaryFace> covered_boundary_faces(const vt::AnalysisTopology& t, const vt::Translator& tr,
                                                       const std::vector<SweepPlan>& sweeps, double tol);

}  // namespace vtm::reasoners
