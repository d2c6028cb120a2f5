// SPDX-License-Identifier: AGPL-3.0-or-later
// One-to-one sweeps (hexmesh/sweep.h, the sweep hexmesh::mesh_cells runs) of a paved plate
// with holes and of a mapped rectangle.
//
//   top     z = 2   +---------------+    4 layers; every hex positive, the volume is
//   layers          |  ( )   ( )    |    area * thickness, interior faces shared by two hexes
//   source  z = 0   +---------------+    in opposite directions.
#include <catch2/catch.hpp>

#include <chrono>
#include <iostream>

#include "hexmesh/mapped_quad.h"
#include "hexmesh/sweep.h"
#include "hexmesh/unstructured_quad.h"
#include "kernel/error.h"
#include "tests/hexmesh/mesh_checks.h"

using namespace vtm::hexmesh;
using vtm::kernel::Plane;
using vtm::kernel::Vec3;

namespace {

QuadMesh plate_source(Vec3 normal) {
  const std::vector<vtm::test::Loop> loops{vtm::test::rectangle_loop(0, 0, 14, 6, 13, 7),
                                           vtm::test::circle_loop(3.5, 3, 1.6, 24),
                                           vtm::test::circle_loop(10.5, 3, 1.6, 24)};
  return unstructured_quad(loops, Plane{{0, 0, 0}, normal}, 0.7).value();
}

double source_area(const QuadMesh& m) {
  double a = 0;
  for (const auto& q : m.quads) a += vtm::test::quad_area(m, q, {0, 0, 1});
  return a;
}

/// Counts, positivity, volume and conformity of a sweep of `source` (in z = 0) to z = height.
void check_sweep(const SweptMesh& s, const QuadMesh& source, std::size_t layers, double height) {
  CHECK(s.layers == layers);
  CHECK(s.n_layer == source.points.size());
  CHECK(s.points.size() == (layers + 1) * source.points.size());
  CHECK(s.hexes.size() == layers * source.quads.size());
  REQUIRE(s.scaled_jacobian.size() == s.hexes.size());
  double volume = 0, worst = 1;
  for (std::size_t i = 0; i < s.hexes.size(); ++i) {
    const auto p = vtm::test::hex_points(s, s.hexes[i]);
    CHECK(s.scaled_jacobian[i] == hex_scaled_jacobian(p));
    worst = std::min(worst, hex_scaled_jacobian(p));
    volume += signed_volume(ElementType::Hex8, p);
  }
  CHECK(worst > 0);
  CHECK(volume == Approx(std::abs(source_area(source)) * height).epsilon(1e-9));
  const auto [bad, n_boundary_faces] = vtm::test::hex_conformity(s);
  for (const auto& b : bad) INFO(b);
  CHECK(bad.empty());
  // Boundary faces: source + top quads, and K faces per boundary edge of the source.
  CHECK(n_boundary_faces == 2 * source.quads.size() + layers * source.n_boundary);
  std::cout << "  sweep " << s.hexes.size() << " hexes: " << describe(summarize(s.scaled_jacobian)) << "\n";
}

}  // namespace

TEST_CASE("hexmesh/sweep: paved plate with holes through 4 layers", "[hexmesh][unit]") {
  const QuadMesh source = plate_source({0, 0, 1});
  const auto start = std::chrono::steady_clock::now();
  const auto s = sweep(source, {0, 0, 1}, {0, 0.5, 1, 1.5, 2});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(s.has_value());
  std::cout << "sweep plate, 4 layers (" << ms << " ms)\n";
  CHECK_FALSE(s.value().flipped);  // quads counter-clockwise about +z, swept up
  check_sweep(s.value(), source, 4, 2);
  // Layer k is the source moved by h_k, exactly; layer 0 is the source.
  const std::size_t n = source.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(s.value().points[i] == source.points[i]);
    CHECK(s.value().points[2 * n + i] == source.points[i] + 1.0 * Vec3{0, 0, 1});
  }
  // Column by column: the first four hexes stand on quad 0, one above the other.
  for (std::uint32_t k = 0; k < 4; ++k) CHECK(s.value().hexes[k][0] == k * n + source.quads[0][0]);
  CHECK(sweep(source, {0, 0, 1}, {0, 0.5, 1, 1.5, 2}).value() == s.value());
}

TEST_CASE("hexmesh/sweep: flips the node order when the source faces away", "[hexmesh][unit]") {
  const QuadMesh source = plate_source({0, 0, -1});  // quads clockwise about +z
  const auto s = sweep(source, {0, 0, 1}, {0, 0.2, 0.6, 1.2, 2});
  REQUIRE(s.has_value());
  CHECK(s.value().flipped);
  check_sweep(s.value(), source, 4, 2);
  CHECK(s.value().points[source.points.size()].z == Approx(0.2));
}

TEST_CASE("hexmesh/sweep: a mapped rectangle swept along a slanted direction", "[hexmesh][unit]") {
  const Vec3 c0{0, 0, 0}, c1{4, 0, 0}, c2{4, 3, 0}, c3{0, 3, 0};
  auto side = [](Vec3 a, Vec3 b, int n) {
    std::vector<Vec3> s;
    for (int i = 0; i <= n; ++i) s.push_back(a + (static_cast<double>(i) / n) * (b - a));
    return s;
  };
  const QuadMesh source = mapped_quad({side(c0, c1, 4), side(c1, c2, 3), side(c2, c3, 4), side(c3, c0, 3)});
  const Vec3 d = normalized(Vec3{0.3, 0, 1});
  const auto s = sweep(source, d, {0, 1, 2, 3});
  REQUIRE(s.has_value());
  CHECK(s.value().hexes.size() == 36);
  const auto [bad, n_boundary_faces] = vtm::test::hex_conformity(s.value());
  CHECK(bad.empty());
  CHECK(n_boundary_faces == 2 * 12 + 3 * 14);
  double volume = 0;
  for (const auto& h : s.value().hexes) volume += signed_volume(ElementType::Hex8, vtm::test::hex_points(s.value(), h));
  CHECK(volume == Approx(12 * 3 * d.z).epsilon(1e-12));  // a sheared prism: base area * height
  for (double sj : s.value().scaled_jacobian) CHECK(sj > 0.9);
}

TEST_CASE("hexmesh/sweep: contract violations and folded sources", "[hexmesh][unit]") {
  const QuadMesh source = plate_source({0, 0, 1});
  CHECK_THROWS_AS(sweep(source, {0, 0, 1}, {0}), vtm::ContractError);
  CHECK_THROWS_AS(sweep(source, {0, 0, 1}, {0.1, 1}), vtm::ContractError);
  CHECK_THROWS_AS(sweep(source, {0, 0, 1}, {0, 0.6, 0.4, 1}), vtm::ContractError);
  CHECK_THROWS_AS(sweep(source, {0, 0, 0}, {0, 1}), vtm::ContractError);
  QuadMesh broken = source;
  broken.quads[0][2] = static_cast<std::uint32_t>(source.points.size());
  CHECK_THROWS_AS(sweep(broken, {0, 0, 1}, {0, 1}), vtm::ContractError);
  // One quad turned the other way: in either node order some hex is inside out.
  QuadMesh folded = source;
  std::swap(folded.quads[3][1], folded.quads[3][3]);
  auto s = sweep(folded, {0, 0, 1}, {0, 1});
  REQUIRE_FALSE(s.has_value());
  CHECK(s.error().code == "not_positive");
  CHECK_THAT(s.error().message, Catch::Contains("1 of"));
  // A direction in the source's plane gives flat hexes.
  s = sweep(source, {1, 0, 0}, {0, 1});
  REQUIRE_FALSE(s.has_value());
  CHECK(s.error().code == "not_positive");
}

// The blended sweep: source and target with the same structure, the target's nodes laid out
// for another cell's layers (its rows at other heights). Layer k is the blend at h_k / h_K.
//
//   target (x = 4)   rows at z = 0, 1, 3      source (x = 0)   rows at z = 0, 2, 3
TEST_CASE("sweep onto a given target blends the layers between source and target", "[sweep]") {
  QuadMesh src;
  src.points = {{0, 0, 0}, {0, 1, 0}, {0, 0, 2}, {0, 1, 2}, {0, 0, 3}, {0, 1, 3}};
  src.quads = {{0, 1, 3, 2}, {2, 3, 5, 4}};
  std::vector<Vec3> target;
  for (const Vec3& p : src.points) target.push_back({4, p.y, p.z == 2 ? 1.0 : p.z});
  const auto s = sweep(src, target, {0, 1, 4});
  REQUIRE(s.has_value());
  const SweptMesh& m = s.value();
  CHECK(m.hexes.size() == 4);
  CHECK(m.points[2 * 6 + 2] == target[2]);                 // layer K is the target itself
  CHECK(m.points[1 * 6 + 2].x == Approx(1));               // h_1 / h_K = 1/4 of the way
  CHECK(m.points[1 * 6 + 2].z == Approx(2 - 0.25));        // 2 + (1 - 2) / 4
  for (double sj : m.scaled_jacobian) CHECK(sj > 0);
  SECTION("a target folded against the source is refused") {
    std::vector<Vec3> folded = target;
    std::swap(folded[2], folded[4]);
    CHECK_FALSE(sweep(src, folded, {0, 1, 4}).has_value());
  }
  SECTION("a translated target gives the translation sweep's points") {
    std::vector<Vec3> moved;
    for (const Vec3& p : src.points) moved.push_back(p + Vec3{4, 0, 0});
    const SweptMesh a = sweep(src, moved, {0, 1, 4}).value(), b = sweep(src, Vec3{1, 0, 0}, {0, 1, 4}).value();
    REQUIRE(a.points.size() == b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) CHECK(vtm::kernel::distance(a.points[i], b.points[i]) < 1e-12);
    CHECK(a.hexes == b.hexes);
  }
}
