// SPDX-License-Identifier: AGPL-3.0-or-later
// kernel::canonical_order: the boolean result in an order that depends only on its geometry.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

#include "kernel/mesh_cleanup.h"

using namespace vtm::kernel;

namespace {

/// A tetrahedron, outward oriented, each face from its own source.
TriangleSoup tetrahedron() {
  TriangleSoup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  s.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  s.source = {{0, 0}, {0, 1}, {0, 2}, {1, 0}};
  return s;
}

/// The same triangles with points renumbered by `perm`, triangles listed from the back and
/// each rotated by one: what another run of the booleans may give.
TriangleSoup shuffled(const TriangleSoup& s, const std::vector<std::uint32_t>& perm) {
  TriangleSoup out;
  out.points.resize(s.points.size());
  for (std::size_t i = 0; i < perm.size(); ++i) out.points[perm[i]] = s.points[i];
  for (std::size_t t = s.triangles.size(); t-- > 0;) {
    const auto& v = s.triangles[t];
    out.triangles.push_back({perm[v[1]], perm[v[2]], perm[v[0]]});
    out.source.push_back(s.source[t]);
  }
  return out;
}

/// Oriented triangles as sets of point coordinates (rotation-free), with their sources.
std::vector<std::pair<std::array<std::array<double, 3>, 3>, std::uint32_t>> geometry(const TriangleSoup& s) {
  std::vector<std::pair<std::array<std::array<double, 3>, 3>, std::uint32_t>> g;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    std::array<std::array<double, 3>, 3> c;
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = s.points[s.triangles[t][k]];
      c[k] = {p.x, p.y, p.z};
    }
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    g.push_back({c, s.source[t].leaf * 100 + s.source[t].face});
  }
  std::sort(g.begin(), g.end());
  return g;
}

}  // namespace

TEST_CASE("kernel/mesh_cleanup: canonical_order forgets the order the booleans produced", "[kernel][unit]") {
  const TriangleSoup a = tetrahedron();
  const TriangleSoup b = shuffled(a, {3, 1, 0, 2});
  REQUIRE_FALSE(a.triangles == b.triangles);
  const TriangleSoup ca = canonical_order(a), cb = canonical_order(b);
  CHECK(ca.points == cb.points);
  CHECK(ca.triangles == cb.triangles);
  CHECK(ca.source == cb.source);
  // The same triangles, orientation kept, each with its source; points sorted.
  CHECK(geometry(ca) == geometry(a));
  CHECK(std::is_sorted(ca.points.begin(), ca.points.end(), [](Vec3 p, Vec3 q) {
    return std::array{p.x, p.y, p.z} < std::array{q.x, q.y, q.z};
  }));
  for (const auto& t : ca.triangles) CHECK(t[0] == *std::min_element(t.begin(), t.end()));
  CHECK(std::is_sorted(ca.triangles.begin(), ca.triangles.end()));
  CHECK(canonical_order(ca).triangles == ca.triangles);  // idempotent
}

// A cap: point 2 lies halfway along side 0-1 of triangle (0, 1, 2), which has no area; the
// triangle across that side, (1, 0, 3), is split at point 2 and the cap dropped.
//
//        3
//       / \        before: (0, 1, 2) cap, (1, 0, 3)
//      /   \       after:  (1, 2, 3), (2, 0, 3): the same surface, no zero-area triangle
//     0--2--1
TEST_CASE("clean_soup splits the triangle across a cap and drops the cap", "[kernel][cleanup]") {
  TriangleSoup soup;
  soup.points = {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  soup.triangles = {{0, 1, 2}, {1, 0, 3}};
  soup.source = {{0, 0}, {0, 1}};
  const TriangleSoup out = clean_soup(soup);
  REQUIRE(out.points == soup.points);
  const std::vector<std::array<std::uint32_t, 3>> want{{1, 2, 3}, {2, 0, 3}};
  CHECK(out.triangles == want);
  CHECK(out.source == std::vector<FaceSource>{{0, 1}, {0, 1}});
  SECTION("a triangle that only looks thin is kept") {
    soup.points[2] = {1, 1e-3, 0};
    CHECK(clean_soup(soup).triangles.size() == 2);
    CHECK(clean_soup(soup).triangles == soup.triangles);
  }
}
