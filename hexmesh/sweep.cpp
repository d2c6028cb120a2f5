// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/sweep.h"

#include <cmath>
#include <string>

#include "hexmesh/quality.h"
#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

using kernel::Vec3;
using Hex = std::array<std::uint32_t, 8>;

void check_input(const QuadMesh& source, Vec3 direction, const std::vector<double>& heights) {
  VTM_REQUIRE(heights.size() >= 2 && heights.front() == 0, "sweep: layer heights must start at 0 and have 2 or more");
  for (std::size_t k = 1; k < heights.size(); ++k)
    VTM_REQUIRE(std::isfinite(heights[k]) && heights[k] > heights[k - 1],
                "sweep: layer heights must increase (heights[" + std::to_string(k) + "])");
  VTM_REQUIRE(std::isfinite(norm(direction)) && norm(direction) > 0, "sweep: the direction must be finite, not zero");
  for (const auto& q : source.quads)
    for (std::uint32_t i : q) VTM_REQUIRE(i < source.points.size(), "sweep: a quad refers past the source's points");
}

/// The hexes in one node order, with their scaled Jacobians; returns the number of
/// non-positive ones and the index of the first.
std::pair<std::size_t, std::size_t> build_hexes(SweptMesh& m, const QuadMesh& source, bool flip) {
  m.hexes.clear();
  m.scaled_jacobian.clear();
  m.hexes.reserve(source.quads.size() * m.layers);
  m.scaled_jacobian.reserve(source.quads.size() * m.layers);
  std::pair<std::size_t, std::size_t> bad{0, 0};
  const auto n = static_cast<std::uint32_t>(m.n_layer);
  for (const auto& q : source.quads) {
    const std::array<std::uint32_t, 4> b = flip ? std::array{q[0], q[3], q[2], q[1]} : q;
    for (std::uint32_t k = 0; k < m.layers; ++k) {
      Hex h;
      std::array<Vec3, 8> p;
      for (int c = 0; c < 4; ++c) {
        h[c] = k * n + b[c];
        h[c + 4] = (k + 1) * n + b[c];
      }
      for (int c = 0; c < 8; ++c) p[c] = m.points[h[c]];
      const double sj = hex_scaled_jacobian(p);
      if (!(sj > 0) && bad.first++ == 0) bad.second = m.hexes.size();
      m.hexes.push_back(h);
      m.scaled_jacobian.push_back(sj);
    }
  }
  return bad;
}

/// The hexes between the layers in m.points (filled by the caller), in the node order that
/// makes every hex positive.
Expected<SweptMesh> connect_layers(SweptMesh m, const QuadMesh& source);

}  // namespace

Expected<SweptMesh> sweep(const QuadMesh& source, Vec3 direction, const std::vector<double>& heights) {
  check_input(source, direction, heights);
  SweptMesh m;
  m.n_layer = source.points.size();
  m.layers = heights.size() - 1;
  m.points.reserve(m.n_layer * heights.size());
  for (double h : heights)
    for (const Vec3& p : source.points) m.points.push_back(p + h * direction);
  return connect_layers(std::move(m), source);
}

Expected<SweptMesh> sweep(const QuadMesh& source, const std::vector<Vec3>& target, const std::vector<double>& heights) {
  VTM_REQUIRE(target.size() == source.points.size(), "sweep: the target has another number of points than the source");
  check_input(source, Vec3{0, 0, 1}, heights);
  SweptMesh m;
  m.n_layer = source.points.size();
  m.layers = heights.size() - 1;
  m.points.reserve(m.n_layer * heights.size());
  const double top = heights.back();
  for (std::size_t k = 0; k < heights.size(); ++k)
    for (std::size_t i = 0; i < m.n_layer; ++i) {
      const Vec3& p = source.points[i];
      m.points.push_back(k == 0 ? p : k == m.layers ? target[i] : p + (heights[k] / top) * (target[i] - p));
    }
  return connect_layers(std::move(m), source);
}

namespace {

Expected<SweptMesh> connect_layers(SweptMesh m, const QuadMesh& source) {
  // Orientation: one node order for the whole sweep, the one that makes every hex positive;
  // the first quad's hex tells which to try first (the other is built only if that fails).
  bool flip = false;
  if (!source.quads.empty()) {
    const auto& q = source.quads.front();
    std::array<Vec3, 8> p;
    for (int c = 0; c < 4; ++c) p[c] = m.points[q[c]], p[c + 4] = m.points[m.n_layer + q[c]];
    flip = !(hex_scaled_jacobian(p) > 0);
  }
  const auto bad = build_hexes(m, source, flip);
  if (bad.first == 0) {
    m.flipped = flip;
    return m;
  }
  const auto bad_other = build_hexes(m, source, !flip);
  if (bad_other.first == 0) {
    m.flipped = !flip;
    return m;
  }
  const auto& worst = bad_other.first < bad.first ? bad_other : bad;
  return Diagnostic{"not_positive",
                    "sweep: " + std::to_string(worst.first) + " of " + std::to_string(m.hexes.size()) +
                        " hexes have a non-positive corner in either node order; first: hex " +
                        std::to_string(worst.second),
                    {}};
}

}  // namespace

}  // namespace vtm::hexmesh
