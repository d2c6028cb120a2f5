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

TEST_CASE("kernel/point_snap: values an ulp apart become the more frequent one, lone values stay", "[kernel][unit]") {
  SolidProgram p;
  p.leaves.resize(2);
  // y: 41.449999999999996 twice, 41.45 three times; x: 1e-6 apart, far above the gap (about
  // 1.1e-8 here): both stay.
  p.leaves[0].mesh.points = {{0, 0, 0}, {100, 34.55 + 6.9, 0}, {0, 34.55 + 6.9, 10}};
  p.leaves[1].mesh.points = {{3.000001, 41.45, 0}, {3, 41.45, 5}, {7.25, 41.45, 12}};
  REQUIRE(34.55 + 6.9 != 41.45);
  snap_points(p);
  const auto &a = p.leaves[0].mesh.points, &b = p.leaves[1].mesh.points;
  CHECK(a[1].y == 41.45);
  CHECK(a[2].y == 41.45);
  CHECK((b[0].x == 3.000001 && b[1].x == 3 && b[2] == Vec3{7.25, 41.45, 12}));
  CHECK((a[0] == Vec3{0, 0, 0} && a[1].x == 100 && a[2].z == 10));
  CHECK(snap_gap(173.2) == Approx(1.732e-8));
}

TEST_CASE("kernel/point_snap: the result does not depend on the order of the points", "[kernel][unit]") {
  SolidProgram p, q;
  p.leaves.resize(1);
  q.leaves.resize(1);
  p.leaves[0].mesh.points = {{34.55 + 6.9, 0, 0}, {41.45, 1, 0}, {10, 2, 0}};
  q.leaves[0].mesh.points = {{10, 2, 0}, {41.45, 1, 0}, {34.55 + 6.9, 0, 0}};
  snap_points(p);
  snap_points(q);
  CHECK(p.leaves[0].mesh.points[0].x == q.leaves[0].mesh.points[2].x);
  CHECK(p.leaves[0].mesh.points[0].x == p.leaves[0].mesh.points[1].x);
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
