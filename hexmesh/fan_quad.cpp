// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/fan_quad.h"

#include <algorithm>

#include "hexmesh/quality.h"
#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

using kernel::Vec3;

constexpr double kMinQuality = 1e-6;

/// The loop's area centroid (fan triangles from its first node, signed about n).
Vec3 area_centroid(const std::vector<Vec3>& loop, Vec3 n) {
  Vec3 sum{0, 0, 0};
  double area = 0;
  for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
    const double a = kernel::dot(kernel::cross(loop[i] - loop[0], loop[i + 1] - loop[0]), n);
    sum = sum + (a / 3) * (loop[0] + loop[i] + loop[i + 1]);
    area += a;
  }
  return area != 0 ? (1.0 / area) * sum : loop[0];
}

/// The quads of the layout with centre index c and offset o, counter-clockwise about n when
/// the loop is (ccw), else reversed.
std::vector<std::array<std::uint32_t, 4>> layout(std::size_t n, std::uint32_t c, std::size_t o, bool ccw) {
  std::vector<std::array<std::uint32_t, 4>> quads;
  for (std::size_t k = 0; k < n / 2; ++k) {
    const auto a = static_cast<std::uint32_t>((o + 2 * k) % n), b = static_cast<std::uint32_t>((o + 2 * k + 1) % n),
               d = static_cast<std::uint32_t>((o + 2 * k + 2) % n);
    quads.push_back(ccw ? std::array{c, a, b, d} : std::array{c, d, b, a});
  }
  return quads;
}

}  // namespace

std::optional<QuadMesh> fan_quad(const std::vector<Vec3>& loop, Vec3 normal) {
  VTM_REQUIRE(kernel::norm(normal) > 0, "fan_quad: the normal must not be zero");
  const std::size_t n = loop.size();
  if (n % 2 != 0 || n < 4 || n > 16) return std::nullopt;
  double twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) twice_area += kernel::dot(kernel::cross(loop[i], loop[(i + 1) % n]), normal);
  const bool ccw = twice_area > 0;
  const Vec3 g = area_centroid(loop, normal);
  Vec3 mean{0, 0, 0};
  for (const Vec3& p : loop) mean = mean + (1.0 / static_cast<double>(n)) * p;
  std::vector<Vec3> centres{g, mean};
  for (double t : {0.25, 0.5})
    for (const Vec3& p : loop) centres.push_back(g + t * (p - g));
  QuadMesh best;
  double best_quality = kMinQuality;
  const auto c = static_cast<std::uint32_t>(n);
  for (const Vec3& centre : centres)
    for (std::size_t o : {0u, 1u}) {
      QuadMesh m;
      m.points = loop;
      m.points.push_back(centre);
      m.n_boundary = n;
      m.quads = layout(n, c, o, ccw);
      double worst = 1e300;
      for (const auto& q : m.quads)
        worst = std::min(worst, quad_scaled_jacobian({m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]}, normal));
      if (worst > best_quality) best_quality = worst, best = std::move(m);
    }
  if (best.quads.empty()) return std::nullopt;
  return best;
}

}  // namespace vtm::hexmesh
