// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/ring_quad.h"

#include <algorithm>
#include <cmath>

#include "hexmesh/mapped_quad.h"
#include "hexmesh/quality.h"

namespace vtm::hexmesh {
namespace {

using kernel::Vec3;

/// The worst corner sine of m's quads about n (their scaled Jacobians, hexmesh/quality.h).
double worst_corner(const QuadMesh& m, Vec3 n) {
  double worst = 1;
  for (const auto& q : m.quads)
    worst = std::min(worst, quad_scaled_jacobian({m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]}, n));
  return worst;
}

/// disk_quad for one rotation s of the quadrilateral's corners (no quality check but the
/// ring's convexity).
std::optional<QuadMesh> disk_quad_at(const std::vector<Vec3>& loop, Vec3 normal, double target_size, std::size_t s) {
  const std::size_t n = loop.size(), m1 = n / 4, m2 = n / 2 - m1;
  Vec3 c{0, 0, 0};
  for (const Vec3& p : loop) c = c + p;
  c = (1.0 / static_cast<double>(n)) * c;
  const std::array<std::size_t, 4> seg = {m1, m2, m1, m2};
  std::array<Vec3, 4> q;
  for (std::size_t k = 0, i = s; k < 4; i += seg[k], ++k) q[k] = c + 0.5 * (loop[i % n] - c);
  // The quadrilateral's nodes in the loop's sense, from q0; its sides for the TFI.
  std::vector<Vec3> inner;
  std::array<std::vector<Vec3>, 4> sides;
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t j = 0; j <= seg[k]; ++j) {
      const double t = static_cast<double>(j) / static_cast<double>(seg[k]);
      const Vec3 p = j == seg[k] ? q[(k + 1) % 4] : q[k] + t * (q[(k + 1) % 4] - q[k]);
      sides[k].push_back(p);
      if (j < seg[k]) inner.push_back(p);
    }
  // The ring between the loop and the quadrilateral, its hole running the other way from q0.
  std::vector<Vec3> hole(n);
  for (std::size_t j = 0; j < n; ++j) hole[j] = inner[(n - j) % n];
  auto ring = ring_quad({loop, hole}, normal, target_size);
  if (!ring) return std::nullopt;
  QuadMesh core = mapped_quad(sides);
  // Merged: the loop, the quadrilateral's nodes (as `inner`), the ring's rows, the core's inside.
  QuadMesh m;
  m.points = loop;
  m.points.insert(m.points.end(), inner.begin(), inner.end());
  m.n_boundary = n;
  const std::size_t rows_first = m.points.size();
  m.points.insert(m.points.end(), ring->points.begin() + static_cast<std::ptrdiff_t>(2 * n), ring->points.end());
  const std::size_t core_first = m.points.size();
  m.points.insert(m.points.end(), core.points.begin() + static_cast<std::ptrdiff_t>(n), core.points.end());
  auto from_ring = [&](std::uint32_t i) -> std::uint32_t {
    if (i < n) return i;
    if (i < 2 * n) return static_cast<std::uint32_t>(n + (n - (i - n)) % n);
    return static_cast<std::uint32_t>(rows_first + i - 2 * n);
  };
  auto from_core = [&](std::uint32_t i) -> std::uint32_t {
    return static_cast<std::uint32_t>(i < n ? n + i : core_first + i - n);
  };
  for (const auto& r : ring->quads) m.quads.push_back({from_ring(r[0]), from_ring(r[1]), from_ring(r[2]), from_ring(r[3])});
  const std::size_t ring_quads = m.quads.size();
  for (const auto& r : core.quads) m.quads.push_back({from_core(r[0]), from_core(r[1]), from_core(r[2]), from_core(r[3])});
  // The ring's rows face the normal; the core faces it when the loop runs counter-clockwise.
  const auto& first = m.quads[ring_quads];
  if (quad_scaled_jacobian({m.points[first[0]], m.points[first[1]], m.points[first[2]], m.points[first[3]]}, normal) < 0)
    for (std::size_t i = ring_quads; i < m.quads.size(); ++i) std::swap(m.quads[i][1], m.quads[i][3]);
  return m;
}

}  // namespace

std::optional<QuadMesh> disk_quad(const std::vector<Vec3>& loop, Vec3 normal, double target_size, double min_corner_sine) {
  const std::size_t n = loop.size();
  if (n < 8 || n % 2 != 0) return std::nullopt;
  std::optional<QuadMesh> best;
  double best_worst = min_corner_sine;
  for (std::size_t s = 0; s < n / 4; ++s) {
    auto m = disk_quad_at(loop, normal, target_size, s);
    if (!m) continue;
    const double worst = worst_corner(*m, normal);
    if (worst > best_worst) best_worst = worst, best = std::move(m);
  }
  return best;
}

std::optional<QuadMesh> ring_quad(const std::vector<std::vector<Vec3>>& loops, Vec3 normal, double target_size,
                                  double min_corner_sine) {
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
  if (quad_scaled_jacobian(corners(m.quads[0]), normal) < 0)
    for (auto& q : m.quads) std::swap(q[1], q[3]);
  for (const auto& q : m.quads)
    if (!(quad_scaled_jacobian(corners(q), normal) > min_corner_sine)) return std::nullopt;
  return m;
}

}  // namespace vtm::hexmesh
