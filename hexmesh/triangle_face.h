// SPDX-License-Identifier: AGPL-3.0-or-later
/// Triangle mesh of a planar face that keeps EXACTLY the given boundary nodes: the faces of a
/// residual cell that no hex cell shares (paper §3.5), which bound its tetrahedra. A face two
/// residual cells share is meshed once, so their tetrahedra meet on it.
///
/// Method: the loops in the plane's frame (hexmesh/plane_frame.h), a constrained Delaunay
/// triangulation refined to about target_size with no point added on the boundary
/// (kernel::triangulate_region), and back onto the plane.
///
/// Limitation: planar faces only; a curved face of a residual cell is refused ("not_planar").
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/expected.h"
#include "kernel/surface.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh {

struct TriangleMesh {
  std::vector<kernel::Vec3> points;                   // points[0, n_boundary): the loops' nodes, in order
  std::vector<std::array<std::uint32_t, 3>> triangles;  // right-hand normal = plane.normal
  std::size_t n_boundary = 0;
  friend bool operator==(const TriangleMesh&, const TriangleMesh&) = default;
};

/// `loops`: closed node chains (the first point not repeated), loops[0] the outer boundary,
/// the others holes, any orientation.
/// Pre: target_size > 0; plane.normal != 0.
/// Post: the triangles tile the region; boundary points bit for bit the input; deterministic.
/// Errors (Diagnostic codes): "not_planar" (a node farther than plane_tolerance times the
///      loops' bounding-box diagonal from the plane), and kernel::triangulate_region's.
Expected<TriangleMesh> triangle_face(const std::vector<std::vector<kernel::Vec3>>& loops, const kernel::Plane& plane,
                                     double target_size, double plane_tolerance = 1e-6);

}  // namespace vtm::hexmesh
