// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/reference_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernel/surface_distance.h"

namespace vtm::hexmesh::detail {
namespace {

using kernel::Vec3;

void measure(const ReferenceSurface& ref, ReferenceFigures& f) {
  f.triangles = ref.triangles.size();
  Vec3 centre{};
  for (const auto& t : ref.triangles)
    for (std::uint32_t i : t) centre = centre + ref.points[i];
  if (!ref.triangles.empty()) centre = centre / (3.0 * static_cast<double>(ref.triangles.size()));
  double six_v = 0;
  std::vector<std::uint64_t> edges;
  for (const auto& t : ref.triangles) {
    const Vec3 a = ref.points[t[0]] - centre, b = ref.points[t[1]] - centre, c = ref.points[t[2]] - centre;
    f.area += 0.5 * norm(cross(b - a, c - a));
    six_v += dot(a, cross(b, c));
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = t[k], v = t[(k + 1) % 3];
      edges.push_back((std::uint64_t{std::min(u, v)} << 32) | std::max(u, v));
    }
  }
  f.volume = std::abs(six_v) / 6;
  std::sort(edges.begin(), edges.end());
  f.closed = !edges.empty();
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    f.closed = f.closed && j - i == 2;
    i = j;
  }
}

double relative_error(double value, double reference) {
  return reference != 0 ? std::abs(value - reference) / std::abs(reference) : std::numeric_limits<double>::infinity();
}

}  // namespace

ReferenceCheck check_reference(const ReferenceSurface& reference, const std::vector<BoundaryFace>& boundary,
                               const Solids& solids, const NodeTable& nodes, const ReferenceTolerances& tol,
                               double mesh_volume, double mesh_area) {
  ReferenceCheck out;
  ReferenceFigures& f = out.figures;
  measure(reference, f);
  const kernel::TriangleSearch search(reference.points, reference.triangles);
  CheckResult distance{"ref_distance", 0, "", {}};
  for (const BoundaryFace& face : boundary) {
    const double d = search.distance(centroid(face, nodes));
    if (std::isfinite(d)) f.max_distance = std::max(f.max_distance, d);
    if (!(d <= tol.distance))
      fail(
          distance,
          [&] { return fmt::format("{} face {} centroid at {:.3g}", solids.label(face.solid), face_grids(face, nodes), d); },
          [&] { return face_site(face, solids, nodes); });
  }
  distance.summary = fmt::format("{} of {} boundary face centroids farther than {:.3g} from the reference (max {:.3g})",
                                 distance.failures, boundary.size(), tol.distance, f.max_distance);
  f.volume_error = relative_error(mesh_volume, f.volume);
  f.area_error = relative_error(mesh_area, f.area);
  CheckResult volume{"ref_volume", f.volume_error > tol.volume ? 1u : 0u,
                     fmt::format("mesh volume {:.6g} vs reference {:.6g}: relative error {:.3g} (tol {:g})",
                                 mesh_volume, f.volume, f.volume_error, tol.volume),
                     {}};
  CheckResult area{"ref_area", f.area_error > tol.area ? 1u : 0u,
                   fmt::format("boundary area {:.6g} vs reference {:.6g}: relative error {:.3g} (tol {:g})", mesh_area,
                               f.area, f.area_error, tol.area),
                   {}};
  if (!volume.ok()) volume.examples.push_back(volume.summary);
  if (!area.ok()) area.examples.push_back(area.summary);
  out.checks = {std::move(distance), std::move(volume), std::move(area)};
  return out;
}

}  // namespace vtm::hexmesh::detail
