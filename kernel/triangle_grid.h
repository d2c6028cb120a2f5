// SPDX-License-Identifier: AGPL-3.0-or-later
/// Fixed-radius queries on a triangle soup through a hierarchical hash grid: the answer of
/// TriangleSearch::within (kernel/surface_distance.h) for one radius, without an AABB tree.
/// Built for many queries near triangles of similar sizes (the mesh checker asks, for every
/// boundary face, which other boundary faces lie within tol of its centroid).
///
/// Each triangle goes to the level L whose cells (cubes of side 2^L) are 2 to 4 times as
/// large as its bounding box grown by the radius, and into the (at most 2 x 2 x 2) cells of that
/// level its grown box overlaps. A query point looks up its own cell on every level in use
/// (a triangle within the radius has the point inside its grown box, hence in one of its
/// cells): no neighbour cells, and a cell holds O(1) triangles of its level whatever the
/// spread of sizes. Cells are 64-bit hashes of (level, cell) in a table built by one counting
/// sort; a collision only adds a candidate. Candidates pass the exact test of TriangleSearch::within
/// (kernel::triangle_within), so the answer is the same by construction.
///
/// Source: the hierarchical spatial hashing of Teschner et al. 2003 ("Optimized spatial
/// hashing for collision detection of deformable objects"), here with one cell per query.
/// Deviations: the table is built once (counting sort), no rehashing; answers sorted.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "kernel/vec3.h"

namespace vtm::kernel {

class TriangleGrid {
 public:
  /// Pre (ContractError): every index < points.size(); points finite; radius >= 0 and finite.
  /// Degenerate triangles are left out, as TriangleSearch does.
  TriangleGrid(const std::vector<Vec3>& points, const std::vector<std::array<std::uint32_t, 3>>& triangles,
               double radius);

  /// The triangles (indices into the constructor's list, ascending) within the radius of p:
  /// TriangleSearch(points, triangles).within(p, radius).
  std::vector<std::uint32_t> within(Vec3 p) const;

  /// The smallest index outside [skip.first, skip.second) that within(p) would list.
  std::optional<std::uint32_t> first_within(Vec3 p, std::pair<std::uint32_t, std::uint32_t> skip = {0, 0}) const;

 private:
  struct Entry {
    std::uint64_t cell;
    std::uint32_t triangle;
  };
  std::uint64_t cell_key(int level, Vec3 p) const;
  std::vector<std::uint32_t> candidates(Vec3 p, std::pair<std::uint32_t, std::uint32_t> skip) const;

  double radius_ = 0;
  Vec3 origin_;
  std::vector<int> levels_;                   // ascending, the levels in use
  std::vector<Entry> entries_;                // by slot (cell & mask_); no degenerate triangle
  std::vector<std::uint32_t> start_;          // slot s holds entries_[start_[s], start_[s + 1])
  std::uint64_t mask_ = 0;
  std::vector<std::array<Vec3, 3>> corners_;  // per triangle
};

}  // namespace vtm::kernel
