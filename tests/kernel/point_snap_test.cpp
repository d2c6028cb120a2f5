// SPDX-License-Identifier: AGPL-3.0-or-later
// kernel/point_snap.h: the grid, and a contact a rounding apart that becomes one.
#include <catch2/catch.hpp>

#include <cmath>

#include "kernel/build_model.h"
#include "kernel/point_snap.h"

using namespace vtm;
using namespace vtm::kernel;

namespace {

double surface_area(const Model& m) {
  double a = 0;
  for (const auto& t : m.triangles())
    a += 0.5 * norm(cross(m.points()[t.v[1]] - m.points()[t.v[0]], m.points()[t.v[2]] - m.points()[t.v[0]]));
  return a;
}

}  // namespace

TEST_CASE("kernel/point_snap: the spacing is the power of two just below 1e-10 of the diagonal", "[kernel][unit]") {
  for (double d : {1e-3, 1.0, 173.2, 1e5}) {
    const double g = snap_spacing(d);
    int e = 0;
    CHECK(std::frexp(g, &e) == 0.5);  // a power of two
    CHECK(g <= 1e-10 * d);
    CHECK(g > 0.5e-10 * d);
  }
}

TEST_CASE("kernel/point_snap: two coordinates an ulp apart land on one grid point, grid points stay", "[kernel][unit]") {
  SolidProgram p;
  p.leaves.resize(1);
  p.leaves[0].mesh.points = {{0, 0, 0}, {100, 0, 0}, {0, 34.55 + 6.9, 0}, {0, 41.45, 0.5}, {3, 7.25, 12}};
  REQUIRE(34.55 + 6.9 != 41.45);
  snap_points(p);
  const auto& q = p.leaves[0].mesh.points;
  CHECK(q[2].y == q[3].y);
  CHECK(std::abs(q[3].y - 41.45) <= snap_spacing(diagonal(q)));
  CHECK((q[0] == Vec3{0, 0, 0} && q[1] == Vec3{100, 0, 0} && q[4] == Vec3{3, 7.25, 12} && q[3].z == 0.5));
}

TEST_CASE("kernel/point_snap: a block placed against a wall a rounding away is glued, not cracked", "[kernel][unit]") {
  // The wall ends at y = 34.55 + 6.9 (41.449999999999996 in doubles), the block starts at
  // y = 41.45: without the snap the union kept both faces of the 7e-15 gap, and the model's
  // surface counted the 5 x 5 contact twice.
  const char* csg =
      "union() { multmatrix([[1, 0, 0, 0], [0, 1, 0, 34.55], [0, 0, 1, 0], [0, 0, 0, 1]]) { cube(size = [10, 6.9, 10]); }\n"
      "  multmatrix([[1, 0, 0, 2], [0, 1, 0, 41.45], [0, 0, 1, 2], [0, 0, 0, 1]]) { cube(size = [5, 5, 5]); } }";
  const Model m = build_model(csg, "contact.csg").model;
  const double wall = 2 * (10 * 6.9 + 10 * 10 + 6.9 * 10), block = 6 * 25;
  CHECK(surface_area(m) == Approx(wall + block - 2 * 25).epsilon(1e-9));
}
