// SPDX-License-Identifier: AGPL-3.0-or-later
/// An orthonormal frame of a plane, for the face meshers that work in the plane's coordinates
/// (hexmesh/unstructured_quad.h, hexmesh/triangle_face.h). Internal to hexmesh/.
#pragma once

#include <cmath>

#include "kernel/surface.h"
#include "kernel/planar_geometry.h"

namespace vtm::hexmesh::detail {

/// Orthonormal frame of the plane with u x v = n, the plane's unit normal.
struct Frame {
  kernel::Vec3 origin, u, v, n;
  kernel::Point2 to_2d(kernel::Vec3 p) const { return {dot(p - origin, u), dot(p - origin, v)}; }
  kernel::Vec3 to_3d(kernel::Point2 q) const { return origin + q[0] * u + q[1] * v; }
};

/// The frame whose u is the normal crossed with the coordinate axis least aligned with it
/// (deterministic: the same plane gives the same frame).
inline Frame make_frame(const kernel::Plane& plane) {
  using kernel::Vec3;
  const Vec3 n = normalized(plane.normal);
  const Vec3 axis = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z) ? Vec3{1, 0, 0}
                    : std::abs(n.y) <= std::abs(n.z)                                 ? Vec3{0, 1, 0}
                                                                                     : Vec3{0, 0, 1};
  const Vec3 u = normalized(cross(n, axis));
  return {plane.origin, u, cross(n, u), n};
}

}  // namespace vtm::hexmesh::detail
