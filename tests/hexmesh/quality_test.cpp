// SPDX-License-Identifier: AGPL-3.0-or-later
// Scaled Jacobians, volumes and the summary of hexmesh/quality.h on hand-made elements.
#include <catch2/catch.hpp>

#include <cmath>

#include "hexmesh/quality.h"
#include "kernel/error.h"

using namespace vtm::hexmesh;
using vtm::kernel::Vec3;

namespace {

/// Parallelepiped at the origin spanned by a (0->1), b (0->3), c (0->4).
std::array<Vec3, 8> parallelepiped(Vec3 a, Vec3 b, Vec3 c) {
  return {Vec3{}, a, a + b, b, c, a + c, a + b + c, b + c};
}

}  // namespace

TEST_CASE("hexmesh/quality: hex scaled Jacobian and volume", "[hexmesh][unit]") {
  const auto cube = parallelepiped({1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  CHECK(hex_scaled_jacobian(cube) == 1);
  CHECK(signed_volume(ElementType::Hex8, cube) == Approx(1));
  // Sheared by 45 degrees: every corner is det / |a||b||c| = 1 / sqrt(2).
  const auto sheared = parallelepiped({2, 0, 0}, {1, 1, 0}, {0, 0, 3});
  CHECK(hex_scaled_jacobian(sheared) == Approx(1 / std::sqrt(2.0)));
  CHECK(signed_volume(ElementType::Hex8, sheared) == Approx(6));
  // Mirrored (top and bottom swapped): every corner -1, volume -1.
  const std::array<Vec3, 8> mirrored{cube[4], cube[5], cube[6], cube[7], cube[0], cube[1], cube[2], cube[3]};
  CHECK(hex_scaled_jacobian(mirrored) == -1);
  CHECK(signed_volume(ElementType::Hex8, mirrored) == Approx(-1));
  // A warped hex (one top node lifted): the trilinear volume is 1 + 0.5 / 4 (the bilinear top
  // face z = 1 + 0.5 x y integrates to 1.125 over the unit square).
  auto warped = cube;
  warped[6] = {1, 1, 1.5};
  CHECK(signed_volume(ElementType::Hex8, warped) == Approx(1.125).epsilon(1e-14));
  CHECK(hex_scaled_jacobian(warped) > 0);
  CHECK(hex_scaled_jacobian(warped) < 1);
  // Far from the origin the figures do not change.
  auto far = cube;
  for (Vec3& p : far) p = p + Vec3{1e6, -2e6, 3e6};
  CHECK(signed_volume(ElementType::Hex8, far) == Approx(1).epsilon(1e-12));
  CHECK_THROWS_AS(scaled_jacobian(ElementType::Hex8, std::span<const Vec3>(cube.data(), 7)), vtm::ContractError);
}

TEST_CASE("hexmesh/quality: wedge, pyramid and tet validity", "[hexmesh][unit]") {
  const std::array<Vec3, 6> wedge{Vec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  CHECK(is_valid_wedge(wedge));
  CHECK(signed_volume(ElementType::Wedge6, wedge) == Approx(0.5));
  const std::array<Vec3, 6> wedge_flipped{wedge[0], wedge[2], wedge[1], wedge[3], wedge[5], wedge[4]};
  CHECK_FALSE(is_valid_wedge(wedge_flipped));
  const std::array<Vec3, 5> pyramid{Vec3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0.5}};
  CHECK(is_valid_pyramid(pyramid));
  CHECK(signed_volume(ElementType::Pyramid5, pyramid) == Approx(1.0 / 6));
  auto pyramid_low = pyramid;
  pyramid_low[4].z = -0.5;
  CHECK_FALSE(is_valid_pyramid(pyramid_low));
  const std::array<Vec3, 4> tet{Vec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  CHECK(is_valid_tet(tet));
  CHECK(scaled_jacobian(ElementType::Tet4, tet) == Approx(0.5));  // corners 1-3: det 1 / (sqrt2 * 1 * sqrt2)
  CHECK(signed_volume(ElementType::Tet4, tet) == Approx(1.0 / 6));
  CHECK_FALSE(is_valid_tet({tet[0], tet[2], tet[1], tet[3]}));
}

TEST_CASE("hexmesh/quality: quad scaled Jacobian", "[hexmesh][unit]") {
  const std::array<Vec3, 4> square{Vec3{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  CHECK(quad_scaled_jacobian(square) == 1);
  CHECK(quad_scaled_jacobian(square, {0, 0, 5}) == 1);
  const std::array<Vec3, 4> clockwise{square[0], square[3], square[2], square[1]};
  CHECK(quad_scaled_jacobian(clockwise) == 1);  // orientation-blind
  CHECK(quad_scaled_jacobian(clockwise, {0, 0, 1}) == -1);
  const double s = std::sqrt(3.0) / 2;
  const std::array<Vec3, 4> rhombus{Vec3{0, 0, 0}, {1, 0, 0}, {1.5, s, 0}, {0.5, s, 0}};
  CHECK(quad_scaled_jacobian(rhombus) == Approx(s));
  const std::array<Vec3, 4> dart{Vec3{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}};
  CHECK(quad_scaled_jacobian(dart) < 0);
  CHECK(quad_scaled_jacobian(dart, {0, 0, 1}) < 0);
  CHECK_THROWS_AS(quad_scaled_jacobian(square, Vec3{}), vtm::ContractError);
}

TEST_CASE("hexmesh/quality: summary figures and histogram", "[hexmesh][unit]") {
  const QualitySummary s = summarize({1, 0.5, -1, 0}, 4);
  CHECK(s.count == 4);
  CHECK(s.min == -1);
  CHECK(s.max == 1);
  CHECK(s.mean == 0.125);
  CHECK(s.p05 == Approx(-0.85));  // numpy.percentile([-1, 0, 0.5, 1], 5)
  CHECK(s.histogram == std::vector<std::size_t>{1, 0, 1, 2});
  CHECK(describe(s).find("min=-1.0000") != std::string::npos);
  CHECK(summarize({}).count == 0);
  CHECK(summarize({0.7}).p05 == 0.7);
  CHECK_THROWS_AS(summarize({1}, 0), vtm::ContractError);
}

TEST_CASE("hexmesh/quality: tet radius ratio and minimum dihedral angle", "[hexmesh][unit]") {
  const std::array<Vec3, 4> regular{Vec3{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  CHECK(tet_radius_ratio(regular) == Approx(1).epsilon(1e-12));
  CHECK(tet_min_dihedral(regular) == Approx(std::acos(1.0 / 3) * 180 / 3.14159265358979323846).epsilon(1e-12));
  const std::array<Vec3, 4> mirrored{regular[0], regular[2], regular[1], regular[3]};
  CHECK(tet_radius_ratio(mirrored) == Approx(1).epsilon(1e-12));
  // The corner tet of the unit cube: r_in = 1 / (3 + sqrt 3), r_circ = sqrt 3 / 2; right angles at node 0.
  const std::array<Vec3, 4> corner{Vec3{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  CHECK(tet_radius_ratio(corner) == Approx(3 / (3 + std::sqrt(3.0)) / (std::sqrt(3.0) / 2)).epsilon(1e-12));
  CHECK(tet_min_dihedral(corner) == Approx(std::acos(1 / std::sqrt(3.0)) * 180 / 3.14159265358979323846).epsilon(1e-12));
  // A sliver (four nearly coplanar points) and a flat tet.
  const std::array<Vec3, 4> sliver{Vec3{0, 0, 0}, {1, 0, 0}, {1, 1, 1e-3}, {0, 1, 0}};
  CHECK(tet_radius_ratio(sliver) < 0.01);
  CHECK(tet_min_dihedral(sliver) < 0.2);
  const std::array<Vec3, 4> flat{Vec3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  CHECK(tet_radius_ratio(flat) == 0);
  CHECK(tet_min_dihedral(flat) == 0);
}
