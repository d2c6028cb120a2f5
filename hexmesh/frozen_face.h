// SPDX-License-Identifier: AGPL-3.0-or-later
/// The nodes a frozen face mesh puts on the edges of its face (the paper §5.3: the interface
/// nodes of the cells that are not re-meshed are imported as frozen points). A re-meshed cell
/// that shares an edge with a frozen face must put its nodes exactly there, whatever its own
/// planning would give, or the kept and the new elements would not meet.
///
/// The nodes on an edge are the boundary nodes of the face mesh (the ends of the quad edges
/// that only one quad uses) within `on_edge` of the edge's polyline, ordered by arc length
/// from the edge's start.
///
/// Source: the paper §5.3. Deviations: none.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "kernel/vec3.h"
#include "vt/analysis_topology.h"

namespace vtm::hexmesh {

/// One edge of a frozen face with the frozen nodes on it, from the edge's start to its end (a
/// closed edge, whose start is its end, lists its vertex's node first and last).
struct FrozenEdge {
  vt::AEdgeId edge;
  std::vector<std::uint32_t> nodes;  // ids of `points` (1-based)
};

/// The frozen nodes on every edge of face `f` (each edge once, in loop order).
/// `quads` are node ids into `points` (id i is points[i - 1]); `divisions` indexed by edge id.
/// Pre: every id in 1..points.size(); on_edge > 0.
/// Throws ContractError naming the face and the edge when an edge carries another number of
/// frozen nodes than its divisions + 1, or its first and last nodes are not at its ends (the
/// caller's recipe must keep the divisions of a frozen face's edges).
/// Complexity: O(b * e * s) for b boundary nodes, e edges of the face, s polyline segments.
std::vector<FrozenEdge> frozen_edges(const vt::AnalysisTopology& t, vt::AFaceId f,
                                     const std::vector<std::array<std::uint32_t, 4>>& quads,
                                     const std::vector<kernel::Vec3>& points, const std::vector<int>& divisions,
                                     double on_edge);

}  // namespace vtm::hexmesh
