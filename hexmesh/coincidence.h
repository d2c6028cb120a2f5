// SPDX-License-Identifier: AGPL-3.0-or-later
/// Geometric coincidence checks of the mesh checker (hexmesh/mesh_check.h): distinct GRIDs
/// within tol, and boundary faces lying on other boundary faces. Internal to hexmesh/.
///
/// Close pairs without a tree: points are binned on a grid of cell size c >= 4 tol (about an
/// 32nd of the mean point spacing), its origin off the bounding box (see close_pairs). Two points within tol either share a cell, or straddle
/// the cell faces of a set A of axes, and then both lie within tol of those faces ("border
/// points") and share a cell of the grid shifted by c/2 along the axes of A (c/2 > tol). So
/// one grid over all points and 7 shifted grids over the few border points find every pair.
/// Each grid is one sort of 64-bit cell keys (hashed: a collision only adds a candidate that
/// the exact distance test drops); the usual case, no two points in a cell, is proved by a
/// plain value sort.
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
