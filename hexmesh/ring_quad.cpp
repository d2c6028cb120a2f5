// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/ring_quad.h"

#include <algorithm>
#include <cmath>

namespace vtm::hexmesh {
namespace {

using kernel::Vec3;

constexpr double kMinCornerSine = 1e-6;

/// The smallest sine of the quad's corners about n (negative at a reflex or inverted corner).
double corner_sine(const std::array<Vec3, 4>& q, Vec3 n) {
  double worst = 1;
  for (int i = 0; i < 4; ++i) {
    const Vec3 a = q[(i + 3) % 4] - q[i], b = q[(i + 1) % 4] - q[i];
    const double scale = kernel::norm(a) * kernel::norm(b);
    worst = std::min(worst, scale > 0 ? kernel::dot(kernel::cross(b, a), n) / scale : 0.0);
  }
  return worst;
}

}  // namespace

std::optional<QuadMesh> ring_quad(const std::vector<std::vector<Vec3>>& loops, Vec3 normal, double target_size) {
  if (loops.size() != 2 || loops[0].size() != loops[1].size() || loops[0].size() < 3) return std::nullopt;
  const std::size_t n = loops[0].size();
  const std::vector<Vec3>& outer = loops[0];
  // The hole runs the other way round: node order reversed, then rotated so that hole node
  // k is across from outer node k (the rotation with the smallest sum of distances).
  std::vector<std::uint32_t> across(n);
  double best = 1e300;
  std::size_t shift = 0;
  for (std::size_t s = 0; s < n; ++s) {
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k) sum += kernel::distance(outer[k], loops[1][(s + n - k) % n]);
    if (sum < best) best = sum, shift = s;
  }
  for (std::size_t k = 0; k < n; ++k) across[k] = static_cast<std::uint32_t>(n + (shift + n - k) % n);
  QuadMesh m;
  m.points = outer;
  m.points.insert(m.points.end(), loops[1].begin(), loops[1].end());
  m.n_boundary = 2 * n;
  const std::size_t rows = static_cast<std::size_t>(std::max(1L, std::lround(best / static_cast<double>(n) / target_size)));
  // row[j][k]: the node of row j across from outer node k (row 0 the outer ring, row `rows` the hole).
  std::vector<std::vector<std::uint32_t>> row(rows + 1, std::vector<std::uint32_t>(n));
  for (std::size_t k = 0; k < n; ++k) row[0][k] = static_cast<std::uint32_t>(k), row[rows][k] = across[k];
  for (std::size_t j = 1; j < rows; ++j)
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(j) / static_cast<double>(rows);
      row[j][k] = static_cast<std::uint32_t>(m.points.size());
      m.points.push_back(outer[k] + t * (m.points[across[k]] - outer[k]));
    }
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t k = 0; k < n; ++k)
      m.quads.push_back({row[j][k], row[j][(k + 1) % n], row[j + 1][(k + 1) % n], row[j + 1][k]});
  auto corners = [&](const std::array<std::uint32_t, 4>& q) {
    return std::array<Vec3, 4>{m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]};
  };
  if (corner_sine(corners(m.quads[0]), normal) < 0)
    for (auto& q : m.quads) std::swap(q[1], q[3]);
  for (const auto& q : m.quads)
    if (!(corner_sine(corners(q), normal) > kMinCornerSine)) return std::nullopt;
  return m;
}

}  // namespace vtm::hexmesh
