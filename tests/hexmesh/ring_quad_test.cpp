// SPDX-License-Identifier: AGPL-3.0-or-later
// hexmesh/ring_quad.h: rows of quads between a ring's outer loop and its hole.
#include <catch2/catch.hpp>

#include <cmath>

#include "hexmesh/quality.h"
#include "hexmesh/ring_quad.h"

using namespace vtm;
using namespace vtm::hexmesh;
using kernel::Vec3;

namespace {

/// A regular n-gon of radius r about c in the plane z = 0, counter-clockwise (or not).
std::vector<Vec3> polygon(std::size_t n, double r, Vec3 c, bool ccw, double phase = 0) {
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = phase + (ccw ? 1 : -1) * 2 * 3.14159265358979323846 * static_cast<double>(k) / static_cast<double>(n);
    out.push_back(c + Vec3{r * std::cos(a), r * std::sin(a), 0});
  }
  return out;
}

double signed_area(const QuadMesh& m, const std::array<std::uint32_t, 4>& q) {
  const Vec3 d = kernel::cross(m.points[q[2]] - m.points[q[0]], m.points[q[3]] - m.points[q[1]]);
  return 0.5 * d.z;
}

}  // namespace

TEST_CASE("hexmesh/ring_quad: a narrow annulus of 16 facets gets rows of positive quads", "[hexmesh][unit]") {
  const auto outer = polygon(16, 7.62, {1, 2, 0}, true), hole = polygon(16, 5.96, {1, 2, 0}, false);
  const auto m = ring_quad({outer, hole}, {0, 0, 1}, 0.5);
  REQUIRE(m.has_value());
  CHECK(m->n_boundary == 32);
  for (std::size_t k = 0; k < 16; ++k) CHECK((m->points[k] == outer[k] && m->points[16 + k] == hole[k]));
  // width about 1.66 at spacing 0.5: 3 rows.
  CHECK(m->quads.size() == 16 * 3);
  CHECK(m->points.size() == 16 * 4);
  double area = 0;
  for (const auto& q : m->quads) {
    CHECK(signed_area(*m, q) > 0);  // counter-clockwise about +z
    area += signed_area(*m, q);
  }
  const double ring = 0.5 * 16 * std::sin(2 * 3.14159265358979323846 / 16) * (7.62 * 7.62 - 5.96 * 5.96);
  CHECK(area == Approx(ring).epsilon(1e-9));
  // About -z the quads come out the other way round.
  const auto down = ring_quad({outer, hole}, {0, 0, -1}, 0.5);
  REQUIRE(down.has_value());
  for (const auto& q : down->quads) CHECK(signed_area(*down, q) < 0);
}

TEST_CASE("hexmesh/ring_quad: other node counts, one loop or a hole too far aside give nothing", "[hexmesh][unit]") {
  const auto outer = polygon(16, 7.62, {0, 0, 0}, true);
  CHECK(!ring_quad({outer, polygon(12, 5, {0, 0, 0}, false)}, {0, 0, 1}, 1).has_value());
  CHECK(!ring_quad({outer}, {0, 0, 1}, 1).has_value());
  // A hole whose nodes crowd one quarter of its circle: rows from the evenly spaced outer
  // nodes cross each other (folded quads).
  std::vector<Vec3> crowded;
  for (int k = 0; k < 15; ++k) crowded.push_back({3 * std::cos(-k * 0.1), 3 * std::sin(-k * 0.1), 0});
  crowded.push_back({3 * std::cos(-3.9), 3 * std::sin(-3.9), 0});
  CHECK(!ring_quad({outer, crowded}, {0, 0, 1}, 1).has_value());
}

namespace {

/// Sum of the quads' signed areas about +z; with all of them positive and the sum equal to
/// the polygon's area, the quads tile it once (no fold, no overlap).
double total_area(const QuadMesh& m) {
  double a = 0;
  for (const auto& q : m.quads) a += signed_area(m, q);
  return a;
}

double polygon_area(const std::vector<Vec3>& p) {
  double a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) a += 0.5 * kernel::cross(p[k], p[(k + 1) % p.size()]).z;
  return a;
}

}  // namespace

TEST_CASE("hexmesh/disk_quad: a 32-gon gets an O-grid of well-shaped quads that tile it once", "[hexmesh][unit]") {
  for (bool ccw : {true, false}) {
    INFO("ccw " << ccw);
    const auto loop = polygon(32, 15, {2, -1, 0}, ccw, 0.3);
    const Vec3 normal{0, 0, ccw ? 1.0 : -1.0};
    const auto m = disk_quad(loop, normal, 2.5, 0.7);
    REQUIRE(m.has_value());
    CHECK(m->n_boundary == 32);
    for (std::size_t k = 0; k < 32; ++k) CHECK(m->points[k] == loop[k]);
    // Core 8 x 8 (half the radius to its corners); from the loop to the core's nodes 7.5 to
    // 9.7, about 9 on average, at 2.5: 4 rows of 32.
    CHECK(m->quads.size() == 64 + 4 * 32);
    for (const auto& q : m->quads) {
      CHECK(signed_area(*m, q) * normal.z > 0);
      CHECK(quad_scaled_jacobian({m->points[q[0]], m->points[q[1]], m->points[q[2]], m->points[q[3]]}, normal) >= 0.7);
    }
    CHECK(std::abs(total_area(*m)) == Approx(std::abs(polygon_area(loop))).epsilon(1e-9));
  }
}

TEST_CASE("hexmesh/disk_quad: odd or short loops, reflex or long thin ones are left to the paver", "[hexmesh][unit]") {
  CHECK(!disk_quad(polygon(31, 5, {0, 0, 0}, true), {0, 0, 1}, 1, 0.7).has_value());
  CHECK(!disk_quad(polygon(6, 5, {0, 0, 0}, true), {0, 0, 1}, 1, 0.7).has_value());
  // An L of 12 nodes: the core's corner meets the reflex corner.
  const std::vector<Vec3> l = {{0, 0, 0}, {2, 0, 0}, {4, 0, 0}, {6, 0, 0}, {6, 2, 0}, {4, 2, 0},
                               {2, 2, 0}, {2, 4, 0}, {2, 6, 0}, {0, 6, 0}, {0, 4, 0}, {0, 2, 0}};
  CHECK(!disk_quad(l, {0, 0, 1}, 1, 0.7).has_value());
  // A strip 40 long, 1 wide, 40 nodes.
  std::vector<Vec3> strip;
  for (int k = 0; k < 20; ++k) strip.push_back({2.0 * k, 0, 0});
  for (int k = 20; k-- > 0;) strip.push_back({2.0 * k + 1, 1, 0});
  CHECK(!disk_quad(strip, {0, 0, 1}, 1, 0.7).has_value());
}
