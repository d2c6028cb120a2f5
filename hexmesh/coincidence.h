// SPDX-License-Identifier: AGPL-3.0-or-later
/// Geometric coincidence checks of the mesh checker (hexmesh/mesh_check.h): distinct GRIDs
/// within tol, and boundary faces lying on other boundary faces. Internal to hexmesh/.
///
/// Close pairs without a tree: points are binned on a grid of cell size 2 tol, shifted by 0
/// or tol along each axis (8 grids). Along one axis two points closer than tol straddle a
/// cell border of at most one of the two shifts, so they share a cell of at least one grid.
/// Each grid is one sort of 64-bit cell keys (hashed, so a collision only adds a candidate
/// that the exact distance test drops); the usual case, no two points in a cell, is proved
/// by a plain value sort.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "hexmesh/mesh_check.h"
#include "hexmesh/mesh_check_tables.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh::detail {

/// Index pairs (i < j, ascending) of points at most tol apart; `truncated` when a cell held
/// more than 64 points and not all of its pairs were enumerated. Pre: tol >= 0.
struct ClosePairs {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  bool truncated = false;
};
ClosePairs close_pairs(const std::vector<kernel::Vec3>& points, double tol);

/// coincident_nodes over the rows with used[row] != 0.
CheckResult coincident_nodes(const NodeTable& nodes, const std::vector<char>& used, double tol);

/// coincident_boundary_faces: centroids within tol of a triangle of another boundary face.
CheckResult coincident_boundary_faces(const std::vector<BoundaryFace>& boundary, const Solids& solids,
                                      const NodeTable& nodes, double tol);

}  // namespace vtm::hexmesh::detail
