// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/triangle_face.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "hexmesh/plane_frame.h"
#include "kernel/planar_geometry.h"

namespace vtm::hexmesh {

Expected<TriangleMesh> triangle_face(const std::vector<std::vector<kernel::Vec3>>& loops, const kernel::Plane& plane,
                                     double target_size, double plane_tolerance) {
  VTM_REQUIRE(target_size > 0, "triangle_face: target size " + std::to_string(target_size));
  const detail::Frame frame = detail::make_frame(plane);
  kernel::Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& l : loops)
    for (const kernel::Vec3& p : l)
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  const double tol = plane_tolerance * distance(lo, hi);
  std::vector<kernel::Loop2> rings;
  TriangleMesh out;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    rings.emplace_back();
    for (std::size_t k = 0; k < loops[l].size(); ++k) {
      const double off = dot(loops[l][k] - frame.origin, frame.n);
      if (std::abs(off) > tol)
        return Diagnostic{"not_planar", "triangle_face: node " + std::to_string(k) + " of loop " + std::to_string(l) + " is " +
                                            std::to_string(off) + " off the plane", {}};
      rings.back().push_back(frame.to_2d(loops[l][k]));
      out.points.push_back(loops[l][k]);
    }
  }
  auto t = kernel::triangulate_region(rings, target_size);
  if (!t) return t.error();
  out.n_boundary = out.points.size();
  for (std::size_t i = out.n_boundary; i < t.value().points.size(); ++i) out.points.push_back(frame.to_3d(t.value().points[i]));
  out.triangles = t.value().triangles;  // counter-clockwise in (u, v), u x v = n: right-hand normal n
  return out;
}

}  // namespace vtm::hexmesh
