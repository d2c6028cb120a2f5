// SPDX-License-Identifier: AGPL-3.0-or-later
// Untangling and smoothing of planar quad meshes with fixed boundary nodes
// (hexmesh/quad_smoothing.h), on an n x n grid of unit quads:
//
//   12--13--14--15     boundary nodes fixed; the interior nodes (5, 6, 9, 10 for n = 3)
//   |   |   |   |      are displaced, then smoothed back
//   8---9--10--11
//   |   |   |   |
//   4---5---6---7
//   |   |   |   |
//   0---1---2---3
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "hexmesh/quad_smoothing.h"
#include "kernel/error.h"

using namespace vtm::hexmesh;
using vtm::kernel::Point2;
using Quad = std::array<std::uint32_t, 4>;

namespace {

struct Grid {
  std::vector<Point2> points;
  std::vector<Quad> quads;
  std::vector<std::uint32_t> interior;
};

Grid grid(int n) {
  Grid g;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      g.points.push_back({static_cast<double>(i), static_cast<double>(j)});
      if (i > 0 && i < n && j > 0 && j < n) g.interior.push_back(static_cast<std::uint32_t>(j * (n + 1) + i));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto v = static_cast<std::uint32_t>(j * (n + 1) + i), w = static_cast<std::uint32_t>(n + 1);
      g.quads.push_back({v, v + 1, v + 1 + w, v + w});
    }
  return g;
}

/// The smoother keeps points[0, n_fixed) fixed: renumber so the interior nodes come last.
Grid interior_last(Grid g) {
  std::vector<std::uint32_t> order, renumber(g.points.size());
  for (std::uint32_t v = 0; v < g.points.size(); ++v)
    if (std::find(g.interior.begin(), g.interior.end(), v) == g.interior.end()) order.push_back(v);
  order.insert(order.end(), g.interior.begin(), g.interior.end());
  Grid r;
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    renumber[order[k]] = k;
    r.points.push_back(g.points[order[k]]);
  }
  for (const Quad& q : g.quads) r.quads.push_back({renumber[q[0]], renumber[q[1]], renumber[q[2]], renumber[q[3]]});
  for (std::uint32_t v : g.interior) r.interior.push_back(renumber[v]);
  return r;
}

double worst(const std::vector<Point2>& p, const std::vector<Quad>& quads) {
  double q = 1;
  for (const Quad& c : quads) q = std::min(q, planar_quad_quality({p[c[0]], p[c[1]], p[c[2]], p[c[3]]}));
  return q;
}

double worst_ratio(const std::vector<Point2>& p, const std::vector<Quad>& quads) {
  double r = 1;
  for (const Quad& c : quads) r = std::min(r, planar_quad_edge_ratio({p[c[0]], p[c[1]], p[c[2]], p[c[3]]}));
  return r;
}

}  // namespace

TEST_CASE("hexmesh/quad_smoothing: quad quality", "[hexmesh][unit]") {
  CHECK(planar_quad_quality({Point2{0, 0}, {2, 0}, {2, 1}, {0, 1}}) == 1);
  CHECK(planar_quad_quality({Point2{0, 0}, {0, 1}, {2, 1}, {2, 0}}) == -1);
  CHECK(planar_quad_quality({Point2{0, 0}, {2, 0}, {0.5, 0.5}, {0, 2}}) < 0);  // a dart
  CHECK(planar_quad_quality({Point2{0, 0}, {1, 0}, {1, 0}, {0, 1}}) == 0);    // a repeated node
  // A thin rectangle has right angles (scaled Jacobian 1) but a collapsing edge ratio.
  CHECK(planar_quad_quality({Point2{0, 0}, {1e-4, 0}, {1e-4, 1}, {0, 1}}) == Approx(1));
  CHECK(planar_quad_edge_ratio({Point2{0, 0}, {1e-4, 0}, {1e-4, 1}, {0, 1}}) == Approx(1e-4));
  CHECK(planar_quad_edge_ratio({Point2{0, 0}, {2, 0}, {2, 1}, {0, 1}}) == Approx(0.5));
  CHECK(planar_quad_edge_ratio({Point2{1, 1}, {1, 1}, {1, 1}, {1, 1}}) == 0);
}

TEST_CASE("hexmesh/quad_smoothing: untangles a folded grid", "[hexmesh][unit]") {
  const Grid g = interior_last(grid(3));
  const std::size_t n_fixed = g.points.size() - g.interior.size();
  std::vector<Point2> p = g.points;
  p[g.interior[0]] = {2.6, 2.4};  // node (1, 1) pushed past node (2, 2): four quads fold
  REQUIRE(worst(p, g.quads) < 0);
  const auto smoothed = smooth_planar_quads(p, g.quads, n_fixed);
  CHECK(std::equal(smoothed.begin(), smoothed.begin() + n_fixed, g.points.begin()));  // bit for bit
  CHECK(worst(smoothed, g.quads) > 0.99);
  for (std::size_t v = n_fixed; v < p.size(); ++v) {
    CHECK(smoothed[v][0] == Approx(g.points[v][0]).margin(1e-2));
    CHECK(smoothed[v][1] == Approx(g.points[v][1]).margin(1e-2));
  }
  CHECK(smooth_planar_quads(p, g.quads, n_fixed) == smoothed);
}

TEST_CASE("hexmesh/quad_smoothing: never below min(start, floor)", "[hexmesh][property]") {
  const Grid g = interior_last(grid(8));
  const std::size_t n_fixed = g.points.size() - g.interior.size();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    auto uniform = [&](double a, double b) { return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::vector<Point2> p = g.points;
    for (std::uint32_t v : g.interior) p[v] = {p[v][0] + uniform(-0.3, 0.3), p[v][1] + uniform(-0.3, 0.3)};
    const double before = worst(p, g.quads);
    for (double floor : {0.3, 0.6, 0.9}) {
      const auto s = smooth_planar_quads(p, g.quads, n_fixed, {.iterations = 30, .quality_floor = floor});
      CHECK(worst(s, g.quads) >= std::min(before, floor) - 1e-12);
      CHECK(worst(s, g.quads) > before);
      CHECK(worst_ratio(s, g.quads) >= std::min(worst_ratio(p, g.quads), 0.1) - 1e-12);
    }
    // No passes: nothing moves.
    CHECK(smooth_planar_quads(p, g.quads, n_fixed, {.iterations = 0}) == p);
  }
  CHECK_THROWS_AS(smooth_planar_quads(g.points, g.quads, g.points.size() + 1), vtm::ContractError);
}
