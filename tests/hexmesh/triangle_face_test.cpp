// SPDX-License-Identifier: AGPL-3.0-or-later
// The triangle mesher of residual cells' own faces (hexmesh/triangle_face.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "hexmesh/triangle_face.h"

using namespace vtm;
using kernel::Vec3;

namespace {

/// A square of side `a` in the plane z = z0, `n` nodes a side, counter-clockwise from +z.
std::vector<Vec3> square(double a, int n, double z0, Vec3 centre = {}) {
  std::vector<Vec3> out;
  const Vec3 c[4] = {{-a / 2, -a / 2, z0}, {a / 2, -a / 2, z0}, {a / 2, a / 2, z0}, {-a / 2, a / 2, z0}};
  for (int s = 0; s < 4; ++s)
    for (int k = 0; k < n; ++k) out.push_back(centre + c[s] + (static_cast<double>(k) / n) * (c[(s + 1) % 4] - c[s]));
  return out;
}

double signed_area(const hexmesh::TriangleMesh& m, Vec3 normal) {
  double a = 0;
  for (const auto& t : m.triangles)
    a += 0.5 * kernel::dot(kernel::cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]), normal);
  return a;
}

}  // namespace

TEST_CASE("hexmesh/triangle_face: a square with a hole is tiled, its boundary kept, facing the normal", "[hexmesh][unit]") {
  const std::vector<std::vector<Vec3>> loops = {square(10, 5, 2), square(4, 2, 2)};
  for (const Vec3 normal : {Vec3{0, 0, 1}, Vec3{0, 0, -1}}) {
    const auto m = hexmesh::triangle_face(loops, {{0, 0, 2}, normal}, 1.0);
    REQUIRE(m.has_value());
    REQUIRE(m.value().n_boundary == 28);
    for (std::size_t i = 0; i < 20; ++i) CHECK(m.value().points[i] == loops[0][i]);  // bit for bit
    for (std::size_t i = 0; i < 8; ++i) CHECK(m.value().points[20 + i] == loops[1][i]);
    CHECK(m.value().points.size() > 40);  // refined inside to about the size
    // Every triangle faces the normal: the signed areas add up to the region's area.
    CHECK(signed_area(m.value(), normal) == Approx(100 - 16));
    for (const auto& t : m.value().triangles)
      CHECK(kernel::dot(kernel::cross(m.value().points[t[1]] - m.value().points[t[0]], m.value().points[t[2]] - m.value().points[t[0]]),
                        normal) > 0);
    for (const Vec3& p : m.value().points) CHECK(p.z == Approx(2));
  }
  CHECK(hexmesh::triangle_face(loops, {{0, 0, 2}, {0, 0, 1}}, 1.0).value() ==
        hexmesh::triangle_face(loops, {{0, 0, 2}, {0, 0, 1}}, 1.0).value());  // deterministic
}

TEST_CASE("hexmesh/triangle_face: a node off the plane is refused", "[hexmesh][unit]") {
  std::vector<std::vector<Vec3>> loops = {square(10, 3, 0)};
  loops[0][4].z = 0.5;
  const auto m = hexmesh::triangle_face(loops, {{0, 0, 0}, {0, 0, 1}}, 1.0);
  REQUIRE_FALSE(m.has_value());
  CHECK(m.error().code == "not_planar");
}
