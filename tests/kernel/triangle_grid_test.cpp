// SPDX-License-Identifier: AGPL-3.0-or-later
// kernel/triangle_grid.h: the same answers as TriangleSearch::within (the AABB tree) on soups
// of triangles of very different sizes, with query points on, near and far from them.
#include <catch2/catch.hpp>

#include <random>

#include "kernel/error.h"
#include "kernel/surface_distance.h"
#include "kernel/triangle_grid.h"

using namespace vtm::kernel;

namespace {

struct Soup {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// Triangles of sizes 1e-4 .. 10 in a box of side 10, a few slivers and degenerate ones, and a
// run of coplanar quads split in two (the mesh checker's case).
Soup random_soup(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0, 1);
  Soup s;
  const auto add = [&](Vec3 a, Vec3 b, Vec3 c) {
    const auto k = static_cast<std::uint32_t>(s.points.size());
    s.points.insert(s.points.end(), {a, b, c});
    s.triangles.push_back({k, k + 1, k + 2});
  };
  for (int i = 0; i < n; ++i) {
    const Vec3 o{10 * u(rng), 10 * u(rng), 10 * u(rng)};
    const double size = std::pow(10.0, -4 + 5 * u(rng));
    const auto dir = [&] { return Vec3{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}; };
    switch (i % 7) {
      case 0: add(o, o + size * Vec3{1, 0, 0}, o + size * Vec3{2, 0, 0}); break;  // collinear
      case 1: add(o, o + size * dir(), o + 1e-3 * size * dir()); break;         // sliver
      default: add(o, o + size * dir(), o + size * dir());
    }
  }
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const Vec3 a{0.5 * i, 0.5 * j, 5}, b = a + Vec3{0.5, 0, 0}, c = a + Vec3{0.5, 0.5, 0}, d = a + Vec3{0, 0.5, 0};
      add(a, b, c);
      add(a, c, d);
    }
  return s;
}

// Points on the triangles (corners, centroids, edge midpoints), pushed by about the radius.
std::vector<Vec3> queries(std::mt19937& rng, const Soup& s, double radius) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3> out;
  for (const auto& t : s.triangles) {
    const Vec3 a = s.points[t[0]], b = s.points[t[1]], c = s.points[t[2]];
    for (Vec3 p : {a, (a + b + c) / 3.0, 0.5 * (b + c)}) {
      out.push_back(p);
      out.push_back(p + 1.5 * radius * Vec3{u(rng), u(rng), u(rng)});
    }
  }
  for (int i = 0; i < 200; ++i) out.push_back(Vec3{6 * u(rng) + 5, 6 * u(rng) + 5, 6 * u(rng) + 5});
  out.push_back({1e6, -1e6, 3});  // far outside
  return out;
}

}  // namespace

TEST_CASE("TriangleGrid answers as the AABB tree's within on mixed sizes", "[kernel][triangle_grid]") {
  std::mt19937 rng(8);
  for (const double radius : {1e-3, 0.02, 0.0}) {
    const Soup s = random_soup(rng, 700);
    const TriangleSearch tree(s.points, s.triangles);
    const TriangleGrid grid(s.points, s.triangles, radius);
    std::size_t hits = 0;
    for (const Vec3& p : queries(rng, s, radius)) {
      const std::vector<std::uint32_t> want = tree.within(p, radius);
      REQUIRE(grid.within(p) == want);
      hits += want.size();
      // first_within skipping a range: the first of `want` outside it.
      const std::pair<std::uint32_t, std::uint32_t> skip{want.empty() ? 0 : want[0], want.empty() ? 0 : want[0] + 2};
      std::optional<std::uint32_t> first;
      for (std::uint32_t t : want)
        if (t < skip.first || t >= skip.second) {
          first = t;
          break;
        }
      REQUIRE(grid.first_within(p, skip) == first);
    }
    CHECK(hits > s.triangles.size());  // the queries do find triangles
  }
}

TEST_CASE("TriangleGrid: the radius bound, degenerate triangles, contracts", "[kernel][triangle_grid]") {
  const std::vector<Vec3> pts{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  const std::vector<std::array<std::uint32_t, 3>> tris{{0, 1, 2}, {0, 1, 3}};  // the second is collinear
  const TriangleGrid grid(pts, tris, 0.25);
  CHECK(grid.within({0.2, 0.2, 0.25}) == std::vector<std::uint32_t>{0});
  CHECK(grid.within({0.2, 0.2, 0.2501}).empty());
  CHECK(grid.within({1.5, 0, 0}).empty());  // on the degenerate one only
  CHECK(grid.first_within({0.2, 0.2, 0}, {0, 1}) == std::nullopt);
  CHECK(TriangleGrid(pts, {}, 1).within({0, 0, 0}).empty());
  CHECK_THROWS_AS(TriangleGrid(pts, {{0, 1, 4}}, 1), vtm::ContractError);
  CHECK_THROWS_AS(TriangleGrid(pts, tris, -1), vtm::ContractError);
}
