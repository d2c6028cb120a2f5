// SPDX-License-Identifier: AGPL-3.0-or-later
// Recombination of triangulations into all-quad meshes (hexmesh/quad_recombination.h).
//
//   star: a triangle cut at its side midpoints       pentagon fan (3 triangles, odd)
//
//               4                                          3
//              / \      ears 0-1-5, 1-2-3, 5-3-4;         /   \   fan from 0
//             5---3     the centre 1-3-5                 4     2
//            / \ / \    (boundary 0 1 2 3 4 5)           |  \  |
//           0---1---2                                    0-----1
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "hexmesh/quad_recombination.h"
#include "hexmesh/quad_smoothing.h"
#include "kernel/planar_geometry.h"
#include "tests/hexmesh/mesh_checks.h"

using namespace vtm::hexmesh;
using vtm::kernel::Loop2;
using vtm::kernel::Point2;
using vtm::kernel::Triangulation2;

namespace {

vtm::hexmesh::QuadMesh lifted(const PlanarQuadMesh& m) {
  vtm::hexmesh::QuadMesh q;
  for (const Point2& p : m.points) q.points.push_back({p[0], p[1], 0});
  q.quads = m.quads;
  q.n_boundary = m.n_boundary;
  return q;
}

double triangle_area(const Triangulation2& t) {
  double a = 0;
  for (const auto& f : t.triangles) {
    const Point2 &p = t.points[f[0]], &q = t.points[f[1]], &r = t.points[f[2]];
    a += 0.5 * ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
  }
  return a;
}

/// Conformity with the loops as the boundary, the same area, fixed points unchanged.
void check_recombined(const PlanarQuadMesh& m, const Triangulation2& t, const std::vector<std::size_t>& loop_sizes) {
  const auto q = lifted(m);
  const auto bad = vtm::test::quad_conformity(q, loop_sizes);
  std::string text;
  for (const auto& v : bad) text += v + "; ";
  INFO(text);
  CHECK(bad.empty());
  for (std::size_t v = 0; v < m.n_boundary; ++v) CHECK(m.points[v] == t.points[v]);
  double area = 0;
  for (const auto& f : q.quads) area += vtm::test::quad_area(q, f, {0, 0, 1});
  CHECK(area == Approx(triangle_area(t)).epsilon(1e-12));
}

Triangulation2 star() {
  return {{{0, 0}, {2, 0}, {4, 0}, {3, 1.7}, {2, 3.4}, {1, 1.7}}, {{0, 1, 5}, {1, 2, 3}, {1, 3, 5}, {3, 4, 5}}};
}

}  // namespace

TEST_CASE("hexmesh/recombine_triangles: two triangles make one quad", "[hexmesh][unit]") {
  const Triangulation2 t{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1, 2}, {0, 2, 3}}};
  const auto m = recombine_triangles(t, 4, {.split_fixed_triangles = false});
  REQUIRE(m.has_value());
  CHECK(m.value().quads.size() == 1);
  CHECK(m.value().points.size() == 4);
  check_recombined(m.value(), t, {4});
}

TEST_CASE("hexmesh/recombine_triangles: a star's two unmatched ears are joined through the quad", "[hexmesh][unit]") {
  // The dual graph is a star: one pair matches, two ears are left. The path ear - quad - ear
  // puts a node on each crossed edge; the ears become quads, the quad splits. All quads are
  // positive before any smoothing.
  const Triangulation2 t = star();
  const auto m = recombine_triangles(t, 6, {.split_fixed_triangles = false});
  INFO(m.error().message);
  REQUIRE(m.has_value());
  check_recombined(m.value(), t, {6});
  CHECK(m.value().quads.size() >= 4);
  CHECK(m.value().points.size() > 6);
  for (const auto& q : m.value().quads) {
    const auto& p = m.value().points;
    CHECK(planar_quad_quality({p[q[0]], p[q[1]], p[q[2]], p[q[3]]}) > 0);
  }
  CHECK(recombine_triangles(t, 6, {.split_fixed_triangles = false}).value().quads == m.value().quads);
}

TEST_CASE("hexmesh/recombine_triangles: fixed-node triangles split first", "[hexmesh][unit]") {
  // Every triangle of the star has three fixed nodes: each of its interior edges gets a node.
  const Triangulation2 t = star();
  const auto m = recombine_triangles(t, 6, {.split_fixed_triangles = true});
  INFO(m.error().message);
  REQUIRE(m.has_value());
  check_recombined(m.value(), t, {6});
  CHECK(m.value().points.size() >= 9);  // the three interior edges' midpoints at least
}

TEST_CASE("hexmesh/recombine_triangles: an odd number of boundary edges has no all-quad mesh", "[hexmesh][unit]") {
  const Triangulation2 fan{{{0, 0}, {2, 0}, {2.6, 1.8}, {1, 3}, {-0.6, 1.8}}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}};
  for (const bool split : {false, true}) {
    const auto m = recombine_triangles(fan, 5, {.split_fixed_triangles = split});
    REQUIRE_FALSE(m.has_value());
    CHECK(m.error().code == "odd_region");
  }
}

TEST_CASE("hexmesh/recombine_triangles: random polygons with a hole", "[hexmesh][property]") {
  // Star-shaped polygons with an even node count around a small square hole, triangulated with
  // interior points: a conforming tiling whose boundary edges are quad edges, every time.
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    auto uniform = [&](double a, double b) { return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    const int n = 2 * static_cast<int>(uniform(4, 16));
    Loop2 outer;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.141592653589793 * i / n, r = uniform(3, 6);
      outer.push_back({r * std::cos(a), r * std::sin(a)});
    }
    const Loop2 hole{{-1, -1}, {-1, 1}, {1, 1}, {1, -1}};
    const auto t = vtm::kernel::triangulate_region({outer, hole}, uniform(0.4, 2));
    REQUIRE(t.has_value());
    for (const bool split : {false, true}) {
      const auto m = recombine_triangles(t.value(), outer.size() + 4, {.split_fixed_triangles = split});
      INFO(m.error().message);
      REQUIRE(m.has_value());
      check_recombined(m.value(), t.value(), {outer.size(), 4});
    }
  }
}
