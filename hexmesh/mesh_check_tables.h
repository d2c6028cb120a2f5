// SPDX-License-Identifier: AGPL-3.0-or-later
/// Flat tables that the units of the mesh checker (hexmesh/mesh_check.h) share: the distinct
/// GRIDs by row, the usable solids with their corner rows, and the boundary faces. Internal
/// to hexmesh/ (namespace detail).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hexmesh/mesh.h"
#include "hexmesh/mesh_check.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh::detail {

/// Distinct GRIDs, ascending id (the first definition of a duplicated id).
struct NodeTable {
  std::vector<std::uint32_t> id;
  std::vector<kernel::Vec3> xyz;
  /// "GRID 12 (0, 1.5, 2)".
  std::string label(std::uint32_t row) const;
};

/// The solids whose GRIDs all exist, in element order: type, EID, PID and 8 node rows each
/// (the first node_count(type) used).
struct Solids {
  std::vector<ElementType> type;
  std::vector<std::uint32_t> eid, pid;
  std::vector<std::uint32_t> rows;  // 8 per solid
  std::size_t size() const { return type.size(); }
  const std::uint32_t* nodes(std::size_t s) const { return rows.data() + 8 * s; }
  /// "CHEXA 17 (PID 3)".
  std::string label(std::size_t s) const;
};

/// A face used by one solid only, its node rows in the solid's outward order.
struct BoundaryFace {
  std::uint32_t solid = 0;
  std::uint32_t size = 4;  // 3 or 4
  std::array<std::uint32_t, 4> rows{};
};

/// Adds `example()` to r.examples while there are fewer than kMaxExamples; counts a failure.
template <class F>
void fail(CheckResult& r, F&& example) {
  ++r.failures;
  if (r.examples.size() < kMaxExamples) r.examples.push_back(example());
}

/// The same, with `site()` (a CheckSite) beside the example.
template <class F, class G>
void fail(CheckResult& r, F&& example, G&& site) {
  if (r.examples.size() < kMaxExamples) r.sites.push_back(site());
  fail(r, example);
}

/// The site of a boundary face: its solid's EID and GRIDs (then `other`'s, if given) and its
/// centroid.
CheckSite face_site(const BoundaryFace& f, const Solids& solids, const NodeTable& nodes,
                    const BoundaryFace* other = nullptr);

/// Centroid (mean of the corners) and area (triangle; quad by 2x2 Gauss quadrature of the
/// bilinear patch: exact for planar quads) of a boundary face.
kernel::Vec3 centroid(const BoundaryFace& f, const NodeTable& nodes);
double area(const BoundaryFace& f, const NodeTable& nodes);

/// "GRIDs [3, 4, 8, 7]" of a face.
std::string face_grids(const BoundaryFace& f, const NodeTable& nodes);

}  // namespace vtm::hexmesh::detail
