// SPDX-License-Identifier: AGPL-3.0-or-later
/// A check of every sweep plan before it is meshed: the cell must be what a one-to-one sweep
/// by translation makes of its source (paper §3.4, §3.5). hexmesh::mesh_cells moves each
/// source node along the direction to the cell's layer heights and expects to meet there the
/// nodes its walls got; that holds only when
///  - the source lies in the plane at height 0 and the target in the plane at the plan's
///    length (every point of their edges),
///  - the source moved along the sweep is the target: every sample of the source's edges
///    (their polyline points and segment midpoints), moved, lies on the target's edges, and
///    the other way round, with as many loops on each,
///  - every edge of every wall is level (all its points at one height) or climbs straight
///    along the direction (all its points on the line through its start along it): a wall
///    four-sided along the sweep with slanted or curved sides would take nodes that the
///    moved source nodes miss (a folded sweep, or faces that do not share nodes).
/// A tapered plan (reasoners/sweepable.h is_tapered: its target is the source's image
/// through the walls, not the source moved) skips the second test, and its climbing edges
/// need only be straight (a cone's or a slanted plane's line from source to target).
/// The reasoners check the walls' surfaces and the order of their sides
/// (reasoners/sweepable.h walls_contain); this adds the geometry of the edges.
/// reasoners/decompose.h leaves a cell whose plan fails residual, with the defect as a note.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"

namespace vtm::reasoners {

/// Why plan s cannot be swept: the face at fault and what is wrong with it.
struct PlanDefect {
  vt::ABodyId cell;
  vt::AFaceId face;
  std::string reason;  // e.g. "wall face 24: edge 95 climbs off the sweep direction (by 0.52)"
};

/// Pre: the plan's cell, source, target and walls alive; direction unit; length > 0; tol > 0
/// (the reasoners' tolerance, reasoners/sheet_geometry.h model_tolerance).
/// Post: nullopt when the plan passes every test in the header; else its first defect
/// (source and target first, then the walls in ascending id). Deterministic.
/// Complexity: O(source samples x target samples) plus O(wall edge points).
std::optional<PlanDefect> plan_defect(const vt::AnalysisTopology& t, const SweepPlan& s, double tol);

/// plan_defect of every plan, in the plans' order (one entry per failing plan).
std::vector<PlanDefect> plan_defects(const vt::AnalysisTopology& t, const std::vector<SweepPlan>& plans, double tol);

}  // namespace vtm::reasoners
