// SPDX-License-Identifier: AGPL-3.0-or-later
// hexmesh/fan_quad.h: quads of a small loop around one centre node.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "hexmesh/fan_quad.h"
#include "hexmesh/quality.h"

using namespace vtm;
using namespace vtm::hexmesh;
using kernel::Vec3;

namespace {

double worst_quality(const QuadMesh& m, Vec3 n) {
  double worst = 1e300;
  for (const auto& q : m.quads)
    worst = std::min(worst, quad_scaled_jacobian({m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]}, n));
  return worst;
}

}  // namespace

TEST_CASE("hexmesh/fan_quad: a hexagon becomes three positive quads around a centre", "[hexmesh][unit]") {
  std::vector<Vec3> hex;
  for (int k = 0; k < 6; ++k) hex.push_back({2 * std::cos(k * 3.14159265358979323846 / 3), 2 * std::sin(k * 3.14159265358979323846 / 3), 1});
  for (bool ccw : {true, false}) {
    std::vector<Vec3> loop = hex;
    if (!ccw) std::reverse(loop.begin(), loop.end());
    const auto m = fan_quad(loop, {0, 0, 1});
    REQUIRE(m.has_value());
    CHECK(m->n_boundary == 6);
    CHECK(m->points.size() == 7);
    CHECK(m->quads.size() == 3);
    for (std::size_t i = 0; i < 6; ++i) CHECK(m->points[i] == loop[i]);
    CHECK(worst_quality(*m, {0, 0, 1}) > 0.5);
  }
}

TEST_CASE("hexmesh/fan_quad: the five-edged scrap of seed 21000672 with six nodes", "[hexmesh][unit]") {
  // In the plane x = 4.88 (normal +x): a straight side, an arc of the boss (two nodes on it),
  // a side along the pocket split in two, and a slanted side back.
  const std::vector<Vec3> loop = {{4.88, 12.05, -20.175}, {4.88, 12.05, -18.925}, {4.88, 11.2, -19.9},
                                  {4.88, 10.509, -20.76}, {4.88, 10.75, -20.76}, {4.88, 11.559, -20.76}};
  const auto m = fan_quad(loop, {1, 0, 0});
  REQUIRE(m.has_value());
  CHECK(m->quads.size() == 3);
  CHECK(worst_quality(*m, {1, 0, 0}) > 0);
}

TEST_CASE("hexmesh/fan_quad: odd, too many or unseeable loops have no layout", "[hexmesh][unit]") {
  CHECK(!fan_quad({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 1.5, 0}}, {0, 0, 1}).has_value());  // 5 nodes
  std::vector<Vec3> many;
  for (int k = 0; k < 18; ++k) many.push_back({std::cos(k * 0.349), std::sin(k * 0.349), 0});
  CHECK(!fan_quad(many, {0, 0, 1}).has_value());
  // A U with tall arms: no point sees both arms' tips (not star-shaped).
  const std::vector<Vec3> u = {{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {2, 3, 0}, {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}};
  CHECK(!fan_quad(u, {0, 0, 1}).has_value());
}
