// SPDX-License-Identifier: AGPL-3.0-or-later
// The B-rep builder on small CSG trees written inline (no OpenSCAD needed): hand-counted
// topology, validity, names, the degenerate cases of README "Toolchain notes": CGAL booleans, OpenSCAD, bad results.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>

#include "io/model_report.h"
#include "kernel/build_model.h"
#include "kernel/check_valid.h"
#include "kernel/error.h"
#include "kernel/polyline.h"

using namespace vtm;
using namespace vtm::kernel;

namespace {

Model build(const std::string& csg) { return build_model(csg, "test.csg").model; }

struct Counts {
  std::size_t v, e, f, l, s, b;
};
Counts counts(const Model& m) {
  return {m.num_vertices(), m.num_edges(), m.num_faces(), m.num_loops(), m.num_shells(), m.num_bodies()};
}

void require_valid(const Model& m) {
  const auto violations = check_valid(m);
  for (const auto& v : violations) UNSCOPED_INFO(v.entity << ": " << v.message);
  REQUIRE(violations.empty());
}

std::set<std::string> face_names(const Model& m) {
  std::set<std::string> names;
  for (FaceId f : m.faces()) names.insert(m.face(f).name);
  return names;
}

}  // namespace

TEST_CASE("kernel/brep_builder: a cube has 8 vertices, 12 edges, 6 faces", "[kernel][golden]") {
  const Model m = build("cube(size = [2, 3, 4], center = false);");
  const Counts c = counts(m);
  CHECK(c.v == 8);
  CHECK(c.e == 12);
  CHECK(c.f == 6);
  CHECK(c.l == 6);
  CHECK(c.s == 1);
  CHECK(c.b == 1);
  require_valid(m);
  const auto top = m.find_face("cube0:zmax");
  REQUIRE(top);
  CHECK(m.face(*top).area == Approx(6.0));
  const auto* plane = std::get_if<Plane>(&m.face(*top).surface);
  REQUIRE(plane);
  CHECK(plane->normal.z == Approx(1.0));
  CHECK(m.face(*top).centroid.z == Approx(4.0));
  REQUIRE(m.find_edge("cube0:xmin|cube0:zmax"));
  CHECK(m.edge(*m.find_edge("cube0:xmin|cube0:zmax")).length == Approx(3.0));
}

//   T-section, extruded along y:     +-----------+   flange 40 x 5
//                                    +----+ +----+
//                                         | |        web 5 x 30
//                                         +-+
// The flange's and the web's end faces are coplanar and merge into one T-shaped face.
TEST_CASE("kernel/brep_builder: T-section end faces merge into one face", "[kernel][golden]") {
  const Model m = build(
      "union() { multmatrix([[1,0,0,0],[0,1,0,0],[0,0,1,30],[0,0,0,1]]) { cube(size = [40, 100, 5]); }\n"
      "          multmatrix([[1,0,0,17.5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) { cube(size = [5, 100, 30]); } }");
  const Counts c = counts(m);
  CHECK(c.v == 16);
  CHECK(c.e == 24);
  CHECK(c.f == 10);
  CHECK(c.l == 10);
  require_valid(m);
  const auto end = m.find_face("cube0:ymin");
  REQUIRE(end);
  CHECK(m.face(*end).area == Approx(40 * 5 + 5 * 30));
  CHECK(m.face(*end).provenance == std::vector<std::string>{"cube0:ymin", "cube1:ymin"});
}

//   plate 20 x 20 x 4 with a through hole, r = 3, $fn = 32:  one closed edge per circle,
//   one vertex on each; the hole side is one cylindrical face with two loops.
TEST_CASE("kernel/brep_builder: a plate with a through hole has genus 1", "[kernel][golden]") {
  const Model m = build(
      "difference() { cube(size = [20, 20, 4]);\n"
      "  multmatrix([[1,0,0,10],[0,1,0,10],[0,0,1,-1],[0,0,0,1]]) {\n"
      "    cylinder($fn = 32, $fa = 12, $fs = 2, h = 6, r1 = 3, r2 = 3, center = false); } }");
  const Counts c = counts(m);
  CHECK(c.v == 10);
  CHECK(c.e == 14);
  CHECK(c.f == 7);
  CHECK(c.l == 10);
  CHECK(m.shell(ShellId(0)).genus == 1);
  require_valid(m);
  FaceId side;
  for (FaceId f : m.faces())
    if (surface_kind(m.face(f).surface) == "cylinder") side = f;
  REQUIRE(side.valid());
  CHECK(m.face(side).loops.size() == 2);
  CHECK(m.face(side).sense == Sense::Reversed);  // the solid lies outside the hole
  CHECK(std::get<Cylinder>(m.face(side).surface).radius == Approx(3.0));
  int closed = 0;
  for (EdgeId e : m.edges()) closed += m.edge(e).start == m.edge(e).end;
  CHECK(closed == 2);
}

// README "Toolchain notes", CGAL booleans: a hole concentric with a boss, both with the same $fn, leaves zero-area
// triangles after rounding on an inexact kernel; the exact booleans plus the clean-up must
// give a valid B-rep with no zero-area face.
TEST_CASE("kernel/brep_builder: concentric boss and hole with the same $fn stay valid", "[kernel][property]") {
  std::string csg = "difference() { union() { cube(size = [40, 40, 5]);\n";
  for (int i = 0; i < 3; ++i)
    csg += "  multmatrix([[1,0,0," + std::to_string(10 + 10 * i) +
           "],[0,1,0,20],[0,0,1,0],[0,0,0,1]]) { cylinder($fn = 32, $fa = 12, $fs = 2, h = 12, r1 = 4, r2 = 4); }\n";
  csg += "}\n";
  for (int i = 0; i < 3; ++i)
    csg += "  multmatrix([[1,0,0," + std::to_string(10 + 10 * i) +
           "],[0,1,0,20],[0,0,1,-1],[0,0,0,1]]) { cylinder($fn = 32, $fa = 12, $fs = 2, h = 14, r1 = 2, r2 = 2); }\n";
  csg += "}";
  const Model m = build(csg);
  require_valid(m);
  for (FaceId f : m.faces()) CHECK(m.face(f).area > 1e-6);
  // 6 plate faces + per boss: side, top, hole side  => 15 faces; genus 3.
  CHECK(m.num_faces() == 15);
  CHECK(m.shell(ShellId(0)).genus == 3);
}

// README "Toolchain notes", OpenSCAD: the .csg prints rotations with 6 digits (cos 7 deg = 0.992546). Two cubes
// under the same frame tilted about x, one on top of the other, must still share a face: the
// block's corners are transformed on their own and land on the plate's top plane only up to
// rounding.
TEST_CASE("kernel/brep_builder: 6-digit rotation matrices keep stacked faces coplanar", "[kernel][property]") {
  const std::string rot = "multmatrix([[1, 0, 0, 0], [0, 0.992546, -0.121869, 0], [0, 0.121869, 0.992546, 0], [0, 0, 0, 1]])";
  const Model m = build("union() { " + rot + " { cube(size = [10, 10, 2]);\n" +
                        "  multmatrix([[1,0,0,2],[0,1,0,3],[0,0,1,2],[0,0,0,1]]) { cube(size = [3, 4, 5]); } } }");
  require_valid(m);
  // plate: 6 faces with the top holding an inner loop; block: 5 faces.
  CHECK(m.num_faces() == 11);
  CHECK(m.num_edges() == 24);
  CHECK(m.num_vertices() == 16);
}

TEST_CASE("kernel/brep_builder: a hollow cube has a void shell", "[kernel][golden]") {
  const Model m = build("difference() { cube(size = 10, center = true); cube(size = 2, center = true); }");
  CHECK(m.num_bodies() == 1);
  CHECK(m.num_shells() == 2);
  CHECK(m.num_faces() == 12);
  require_valid(m);
  CHECK(m.shell(m.body(BodyId(0)).shells[0]).outer);
  CHECK_FALSE(m.shell(m.body(BodyId(0)).shells[1]).outer);
}

TEST_CASE("kernel/brep_builder: disjoint solids are separate bodies", "[kernel][golden]") {
  const Model m = build("cube(size = 1);\nmultmatrix([[1,0,0,5],[0,1,0,0],[0,0,1,0],[0,0,0,1]]) { cube(size = 1); }");
  CHECK(m.num_bodies() == 2);
  CHECK(m.num_faces() == 12);
  CHECK(face_names(m).count("cube1:zmax") == 1);
  require_valid(m);
}

TEST_CASE("kernel/brep_builder: a sphere is one face without edges", "[kernel][golden]") {
  const Model m = build("sphere($fn = 24, $fa = 12, $fs = 2, r = 5);");
  CHECK(counts(m).f == 1);
  CHECK(counts(m).e == 0);
  CHECK(counts(m).v == 0);
  require_valid(m);
  CHECK(surface_kind(m.face(FaceId(0)).surface) == "sphere");
}

TEST_CASE("kernel/brep_builder: coaxial equal cylinders merge their sides", "[kernel][golden]") {
  const Model m = build(
      "union() { cylinder($fn = 16, $fa = 12, $fs = 2, h = 5, r1 = 2, r2 = 2);\n"
      "  multmatrix([[1,0,0,0],[0,1,0,0],[0,0,1,3],[0,0,0,1]]) { cylinder($fn = 16, $fa = 12, $fs = 2, h = 5, r1 = 2, r2 = 2); } }");
  CHECK(counts(m).f == 3);
  CHECK(counts(m).e == 2);
  require_valid(m);
}

TEST_CASE("kernel/brep_builder: names do not depend on values nor on other features", "[kernel][property]") {
  auto plate = [](double t, bool hole) {
    std::string s = "difference() { cube(size = [40, 20, " + std::to_string(t) + "]);\n";
    if (hole)
      s += "  group() { multmatrix([[1,0,0,10],[0,1,0,10],[0,0,1,-1],[0,0,0,1]]) { cylinder($fn = 16, $fa = 12, "
           "$fs = 2, h = 20, r1 = 2, r2 = 2); } }\n";
    s += "  multmatrix([[1,0,0,25],[0,1,0,5],[0,0,1,-1],[0,0,0,1]]) { cube(size = [10, 10, 30]); } }";
    return s;
  };
  const Model a = build(plate(5, true)), b = build(plate(7.5, true)), c = build(plate(5, false));
  CHECK(face_names(a) == face_names(b));
  // Without the hole every face that is not the hole's keeps its name.
  std::set<std::string> without_hole;
  for (const std::string& n : face_names(a))
    if (n.find("cylinder") == std::string::npos) without_hole.insert(n);
  CHECK(face_names(c) == without_hole);
}

TEST_CASE("kernel/brep_builder: the same input gives the same model and the same JSON", "[kernel][property]") {
  const std::string csg =
      "difference() { cube(size = [30, 20, 6]);\n"
      "  multmatrix([[1,0,0,8],[0,1,0,10],[0,0,1,-1],[0,0,0,1]]) { cylinder($fn = 20, $fa = 12, $fs = 2, h = 8, r1 = 3, r2 = 3); }\n"
      "  multmatrix([[1,0,0,20],[0,1,0,10],[0,0,1,-1],[0,0,0,1]]) { cylinder($fn = 20, $fa = 12, $fs = 2, h = 8, r1 = 3, r2 = 3); } }";
  const Model a = build(csg), b = build(csg);
  CHECK(a == b);
  CHECK(io::model_json(a, {}) == io::model_json(b, {}));
}

TEST_CASE("kernel/brep_builder: bad results are clear errors", "[kernel][unit]") {
  SECTION("solids touching along an edge") {
    CHECK_THROWS_WITH(build("union() { cube(size = 1); multmatrix([[1,0,0,1],[0,1,0,1],[0,0,1,0],[0,0,0,1]]) { cube(size = 1); } }"),
                      Catch::Contains("non-manifold") && Catch::Contains("test.csg"));
  }
  SECTION("nothing left") {
    CHECK_THROWS_WITH(build("difference() { cube(size = 1); cube(size = 3, center = true); }"),
                      Catch::Contains("empty result"));
  }
  SECTION("2D only") {
    CHECK_THROWS_WITH(build("square(size = [2, 2], center = false);"), Catch::Contains("2D"));
  }
  SECTION("no object") { CHECK_THROWS_AS(build("group() { }"), InputError); }
}

// Seed 71000497: a hole of 19 facets through a plate, its bottom ring a closed edge whose
// points on the facet opposite the first vertex differ in x by rounding only. The seam was
// put at the smallest point, there in the middle of that facet (then the ring has 20
// segments, and its arcs after a split one facet more than the same ring's arcs on the top):
// a closed edge now starts at a corner of its polygon.
TEST_CASE("kernel/brep_builder: a closed edge starts at a corner of its polygon", "[kernel][property]") {
  const Model m = build(R"csg(difference() {
	union() {
		difference() {
			cube(size = [103.67, 152.51, 6.73], center = false);
			multmatrix([[1, 0, 0, 78.44], [0, 1, 0, 44.29], [0, 0, 1, -1], [0, 0, 0, 1]]) {
				cylinder($fn = 29, $fa = 12, $fs = 2, h = 8.73, r1 = 11.67, r2 = 11.67, center = false);
			}
		}
		multmatrix([[1, 0, 0, 8.09], [0, 1, 0, 0], [0, 0, 1, 6.73], [0, 0, 0, 1]]) {
			cube(size = [2.22, 152.51, 66.28], center = false);
		}
		multmatrix([[1, 0, 0, 10.31], [0, 1, 0, 1.23], [0, 0, 1, 6.73], [0, 0, 0, 1]]) {
			cube(size = [93.36, 7.32, 5.79], center = false);
		}
		multmatrix([[1, 0, 0, 0], [0, 1, 0, 113.73], [0, 0, 1, 6.73], [0, 0, 0, 1]]) {
			cube(size = [103.67, 3.95, 7.62], center = false);
		}
		multmatrix([[1, 0, 0, 8.09], [0, 1, 0, 15.3], [0, 0, 1, 6.73], [0, 0, 0, 1]]) {
			multmatrix([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]]) {
				linear_extrude(height = 6.46, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {
					polygon(points = [[1.11, 7.28], [0, 7.28], [-5.86, 0], [-5.86, -1.11], [1.11, -1.11]], paths = undef, convexity = 1);
				}
			}
		}
	}
	multmatrix([[1, 0, 0, 10.31], [0, 1, 0, 4.89], [0, 0, 1, -1], [0, 0, 0, 1]]) {
		cylinder($fn = 19, $fa = 12, $fs = 2, h = 8.73, r1 = 2.77, r2 = 2.77, center = false);
	}
}

)csg");
  require_valid(m);
  int closed = 0;
  for (EdgeId e : m.edges()) {
    if (m.edge(e).start != m.edge(e).end) continue;
    ++closed;
    std::vector<Vec3> ring = m.edge(e).polyline;
    REQUIRE(ring.size() > 3);
    ring.pop_back();  // the start, repeated at the end
    const auto corners = polygon_corners(ring);
    INFO("edge " << m.edge(e).name);
    CHECK(std::find(corners.begin(), corners.end(), 0u) != corners.end());
  }
  CHECK(closed >= 2);
}
