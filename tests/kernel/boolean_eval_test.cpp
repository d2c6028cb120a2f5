// SPDX-License-Identifier: AGPL-3.0-or-later
// The exact booleans with and without grouping of operands whose boxes are apart
// (kernel/boolean_plan.h): the same solid (volume, area per primitive face, B-rep topology
// and names), fewer corefinements, and no grouping of solids that touch.
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "kernel/boolean_eval.h"
#include "kernel/boolean_plan.h"
#include "kernel/brep_builder.h"
#include "kernel/csg_tree.h"
#include "kernel/mesh_cleanup.h"
#include "kernel/point_snap.h"
#include "kernel/solid_program.h"

using namespace vtm::kernel;

namespace {

SolidProgram program_of(const std::string& csg) {
  SolidProgram p = flatten_csg(parse_csg(csg, "test.csg"));
  snap_points(p);
  return p;
}

std::string at(double x, double y, double z, const std::string& body) {
  return "multmatrix([[1,0,0," + std::to_string(x) + "],[0,1,0," + std::to_string(y) + "],[0,0,1," +
         std::to_string(z) + "],[0,0,0,1]]) { " + body + " }\n";
}

std::string cube(double x, double y, double z) {
  return "cube(size = [" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) + "]);";
}

const std::string kHole = "cylinder($fn = 16, $fa = 12, $fs = 2, h = 6, r1 = 2, r2 = 2, center = false);";

double volume(const TriangleSoup& s) {
  double v = 0;
  for (const auto& t : s.triangles)
    v += dot(s.points[t[0]], cross(s.points[t[1]], s.points[t[2]])) / 6.0;
  return v;
}

/// Area of the result per primitive face (leaf, face): the provenance, whatever the triangulation.
std::map<std::pair<std::uint32_t, std::uint32_t>, double> area_per_source(const TriangleSoup& s) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> area;
  for (std::size_t i = 0; i < s.triangles.size(); ++i) {
    const auto& t = s.triangles[i];
    const Vec3 a = s.points[t[0]], b = s.points[t[1]], c = s.points[t[2]];
    area[{s.source[i].leaf, s.source[i].face}] += 0.5 * norm(cross(b - a, c - a));
  }
  return area;
}

struct Evaluated {
  SolidProgram program;
  TriangleSoup soup;
  BooleanStats stats;
  Model model;
};

Evaluated evaluate(const SolidProgram& p, bool group) {
  Evaluated e{p, {}, {}, {}};
  e.soup = evaluate_booleans(p, BooleanOptions{group}, &e.stats);
  e.model = build_brep(canonical_order(e.soup), p);
  return e;
}

/// The grouped and the sequential evaluation give the same solid; returns the grouped one.
Evaluated require_same_solid(const std::string& csg) {
  const SolidProgram p = program_of(csg);
  Evaluated grouped = evaluate(p, true), sequential = evaluate(p, false);
  CHECK(volume(grouped.soup) == Approx(volume(sequential.soup)).epsilon(1e-12));
  const auto ga = area_per_source(grouped.soup), sa = area_per_source(sequential.soup);
  REQUIRE(ga.size() == sa.size());
  for (const auto& [source, area] : sa) {
    INFO("leaf " << source.first << " face " << source.second);
    REQUIRE(ga.count(source) == 1);
    CHECK(ga.at(source) == Approx(area).epsilon(1e-12));
  }
  const Model &g = grouped.model, &s = sequential.model;
  CHECK(g.num_vertices() == s.num_vertices());
  CHECK(g.num_edges() == s.num_edges());
  CHECK(g.num_loops() == s.num_loops());
  REQUIRE(g.num_faces() == s.num_faces());
  for (FaceId f : s.faces()) {
    CHECK(g.face(f).name == s.face(f).name);
    CHECK(g.face(f).provenance == s.face(f).provenance);
    CHECK(g.face(f).area == Approx(s.face(f).area).epsilon(1e-12));
  }
  CHECK(sequential.stats.corefinements >= grouped.stats.corefinements);
  return grouped;
}

/// The box [x0, x1] x [0, 1] x [0, 1].
Box3 box(double x0, double x1) {
  Box3 b;
  b.add(Vec3{x0, 0, 0}, Vec3{x1, 1, 1});
  return b;
}

}  // namespace

TEST_CASE("kernel/boolean_plan: boxes that touch or share a face are not apart", "[kernel]") {
  Box3 a, b, c, d;
  a.add(Vec3{0, 0, 0}, Vec3{1, 1, 1});
  b.add(Vec3{1, 0, 0}, Vec3{2, 1, 1});        // shares the face x = 1
  c.add(Vec3{1, 1, 1}, Vec3{2, 2, 2});        // touches at a corner
  d.add(Vec3{1.001, 0, 0}, Vec3{2, 1, 1});    // a gap of 0.001
  CHECK_FALSE(boxes_apart(a, b));
  CHECK_FALSE(boxes_apart(a, c));
  CHECK(boxes_apart(a, d));
  CHECK(boxes_apart(d, a));
  CHECK(boxes_apart(a, Box3{}));  // empty
  CHECK_FALSE(boxes_apart(a, a));
}

TEST_CASE("kernel/boolean_plan: greedy runs of operands pairwise apart", "[kernel]") {
  using K = PlanStep::Kind;
  // base [0, 10]; 1: [20, 21] misses it; 2, 3 cut it and are apart; 4 overlaps 3; 5 misses
  // all, so it is added (union) or skipped (difference) ahead of the run {4} it ends in.
  const std::vector<Box3> boxes{box(0, 10), box(20, 21), box(1, 2), box(3, 4), box(3.5, 5), box(30, 31)};
  const std::vector<PlanStep> uni = plan_boolean(PlanOp::Union, boxes);
  const std::vector<PlanStep> uni_expected{{K::Add, {1}}, {K::Combine, {2, 3}}, {K::Add, {5}}, {K::Combine, {4}}};
  CHECK(uni == uni_expected);
  const std::vector<PlanStep> dif = plan_boolean(PlanOp::Difference, boxes);
  const std::vector<PlanStep> dif_expected{{K::Skip, {1}}, {K::Combine, {2, 3}}, {K::Skip, {5}}, {K::Combine, {4}}};
  CHECK(dif == dif_expected);
  const std::vector<PlanStep> inter = plan_boolean(PlanOp::Intersection, boxes);
  REQUIRE(inter.size() == 5);
  for (const PlanStep& s : inter) CHECK(s.operands.size() == 1);
  const std::vector<PlanStep> fold = plan_boolean(PlanOp::Union, boxes, false);
  REQUIRE(fold.size() == 5);
  for (std::uint32_t i = 0; i < 5; ++i) CHECK(fold[i] == PlanStep{K::Combine, {i + 1}});
}

TEST_CASE("kernel/boolean_plan: an operand that meets an added one is corefined", "[kernel]") {
  using K = PlanStep::Kind;
  // 1 cuts the base; 2 misses base and 1 (added); 3 overlaps 2 only: it must meet the
  // accumulator holding 2 in the run's corefinement, never be added by concatenation.
  const std::vector<Box3> boxes{box(0, 10), box(5, 6), box(20, 22), box(21, 23)};
  const std::vector<PlanStep> expected{{K::Add, {2}}, {K::Combine, {1, 3}}};
  CHECK(plan_boolean(PlanOp::Union, boxes) == expected);
}

TEST_CASE("kernel/boolean_eval: a plate minus a row of holes is one corefinement", "[kernel]") {
  std::string csg = "difference() { " + cube(60, 10, 4) + "\n";
  for (int i = 0; i < 5; ++i) csg += at(6 + 12 * i, 5, -1, kHole);
  csg += "}";
  const Evaluated e = require_same_solid(csg);
  CHECK(e.stats.corefinements == 1);
  CHECK(e.model.num_faces() == 6 + 5);
}

TEST_CASE("kernel/boolean_eval: stiffeners on a web, apart from one another, are one corefinement", "[kernel]") {
  // A rib: two flanges (apart: the second is added), a web through both, four stiffeners.
  std::string csg = "union() { " + cube(100, 20, 2) + "\n" + at(0, 0, 28, cube(100, 20, 2)) +
                    at(0, 9, 1, cube(100, 2, 28));
  for (int i = 1; i < 5; ++i) csg += at(20 * i - 1, 4, 1, cube(2, 12, 28));
  csg += "}";
  const Evaluated e = require_same_solid(csg);
  CHECK(e.stats.added == 1);
  CHECK(e.stats.corefinements == 2);
}

TEST_CASE("kernel/boolean_eval: cubes in a row that share faces are not grouped", "[kernel]") {
  // Each cube shares a face with the next: their boxes touch, so every one needs its own
  // corefinement, which merges the shared faces away (a plain concatenation would keep them).
  std::string csg = "union() { " + cube(1, 1, 1) + "\n";
  for (int i = 1; i < 4; ++i) csg += at(i, 0, 0, cube(1, 1, 1));
  csg += "}";
  const Evaluated e = require_same_solid(csg);
  CHECK(e.stats.corefinements == 3);
  CHECK(e.stats.added == 0);
  CHECK(volume(e.soup) == Approx(4.0));
  CHECK(e.model.num_faces() == 6);  // the long box: coplanar pieces merge, shared faces gone
  for (const auto& [source, a] : area_per_source(e.soup)) {  // only the end cubes keep an end face
    const std::string& label = e.program.leaves.at(source.first).mesh.faces.at(source.second).label;
    if (label == "xmax") CHECK(source.first == 3);
    if (label == "xmin") CHECK(source.first == 0);
  }
}

TEST_CASE("kernel/boolean_eval: slots that share a face are cut one at a time", "[kernel]") {
  // Two tools side by side, sharing the face x = 10: together they are no valid operand of
  // one corefinement (two components glued along a face), so they must not be grouped; a
  // third tool apart from both joins the second's run.
  const std::string csg = "difference() { " + cube(40, 20, 4) + "\n" + at(5, 5, -1, cube(5, 10, 6)) +
                          at(10, 5, -1, cube(5, 10, 6)) + at(25, 5, -1, cube(5, 10, 6)) + at(60, 0, 0, cube(1, 1, 1)) +
                          "}";
  const Evaluated e = require_same_solid(csg);
  CHECK(e.stats.corefinements == 2);
  CHECK(e.stats.skipped == 1);
  CHECK(volume(e.soup) == Approx(40 * 20 * 4 - 3 * 5 * 10 * 4));
}

TEST_CASE("kernel/boolean_eval: nested booleans and an intersection keep their results", "[kernel]") {
  // (plate u two bosses apart from each other) - (two holes through the bosses), intersected
  // with a box that cuts the plate's end off.
  const std::string bosses = at(10, 10, 4, "cylinder($fn = 16, $fa = 12, $fs = 2, h = 5, r1 = 4, r2 = 4);") +
                             at(30, 10, 4, "cylinder($fn = 16, $fa = 12, $fs = 2, h = 5, r1 = 4, r2 = 4);");
  const std::string holes = at(10, 10, -1, "cylinder($fn = 16, $fa = 12, $fs = 2, h = 12, r1 = 2, r2 = 2);") +
                            at(30, 10, -1, "cylinder($fn = 16, $fa = 12, $fs = 2, h = 12, r1 = 2, r2 = 2);");
  const std::string csg = "intersection() { difference() { union() { " + cube(40, 20, 4) + "\n" + bosses + "}\n" +
                          holes + "}\n" + at(-1, -1, -1, cube(37, 22, 12)) + "}";
  const Evaluated e = require_same_solid(csg);
  CHECK(e.stats.corefinements == 3);  // union: 1, difference: 1, intersection: 1
  // Evaluated again in the same process: the same solid. (Not the same triangles inside each
  // face: CGAL's corefinement orders its box intersections by address, so a second run in one
  // process may triangulate a face's inside otherwise; whole runs are byte for byte the same,
  // tests/app/reproducible_test.cpp.)
  const TriangleSoup again = evaluate_booleans(e.program);
  CHECK(volume(again) == Approx(volume(e.soup)).epsilon(1e-12));
  const auto a = area_per_source(again), b = area_per_source(e.soup);
  REQUIRE(a.size() == b.size());
  for (const auto& [source, area] : b) CHECK(a.at(source) == Approx(area).epsilon(1e-12));
}

TEST_CASE("kernel/boolean_eval: leaves triangulated on doubles give CGAL's exact-kernel triangles", "[kernel]") {
  // Quads (cylinder bands: rectangles, an exact tie of CGAL's quad rule), n-gons (caps, a
  // non-convex extrusion), a cone's apex, a tilted frame (rounded plane normals), a sphere,
  // and a polyhedron whose side quads are not planar (the diagonal changes the solid) with
  // pentagonal caps.
  const std::string tilt = "multmatrix([[1, 0, 0, 30], [0, 0.992546, -0.121869, 0], [0, 0.121869, 0.992546, 0], [0, 0, 0, 1]])";
  const std::string twisted_prism =
      "polyhedron(points = [[0, 0, 0], [4, 0, 0], [4, 3, 0], [2, 5, 0], [0, 3, 0],"
      " [0.3, -0.2, 3], [4.2, 0.3, 3], [3.9, 3.2, 3], [1.8, 5.1, 3], [-0.2, 2.9, 3]],"
      " faces = [[0, 1, 2, 3, 4], [9, 8, 7, 6, 5], [0, 5, 6, 1], [1, 6, 7, 2], [2, 7, 8, 3], [3, 8, 9, 4], [4, 9, 5, 0]],"
      " convexity = 1);";
  const std::string csg =
      "union() { cylinder($fn = 24, $fa = 12, $fs = 2, h = 6, r1 = 3, r2 = 3, center = false);\n" +
      at(10, 0, 0, "cylinder($fn = 7, $fa = 12, $fs = 2, h = 5, r1 = 3, r2 = 0, center = false);") +
      at(20, 0, 0, "sphere($fn = 12, $fa = 12, $fs = 2, r = 3);") + tilt + " { " +
      "cylinder($fn = 19, $fa = 12, $fs = 2, h = 4, r1 = 2.77, r2 = 2.77, center = false); }\n" +
      at(40, 0, 0,
         "linear_extrude(height = 3, center = false, convexity = 1, scale = [1.5, 0.5], $fn = 0, $fa = 12, $fs = 2) {"
         " polygon(points = [[1.11, 7.28], [0, 7.28], [-5.86, 0], [-5.86, -1.11], [1.11, -1.11]], paths = undef, convexity = 1); }") +
      at(60, 0, 0, twisted_prism) + "}";
  const SolidProgram p = program_of(csg);
  BooleanOptions fast, exact;
  exact.fast_leaves = false;
  const TriangleSoup a = canonical_order(evaluate_booleans(p, fast)), b = canonical_order(evaluate_booleans(p, exact));
  CHECK(a.points == b.points);
  CHECK(a.triangles == b.triangles);
  CHECK(a.source == b.source);
  CHECK(volume(a) > 0);
}

namespace {

/// A program of one leaf: the given polygons over the given points, one primitive face each.
SolidProgram one_leaf(std::vector<Vec3> points, std::vector<std::vector<int>> polygons) {
  SolidProgram p;
  SolidLeaf leaf;
  leaf.name = "polyhedron0";
  leaf.line = 1;
  leaf.mesh.points = std::move(points);
  leaf.mesh.polygons = std::move(polygons);
  for (std::size_t i = 0; i < leaf.mesh.polygons.size(); ++i) {
    leaf.mesh.polygon_face.push_back(static_cast<int>(i));
    leaf.mesh.faces.push_back({"face" + std::to_string(i), Plane{}});
    leaf.face_names.push_back(leaf.name + ":face" + std::to_string(i));
  }
  p.leaves.push_back(std::move(leaf));
  p.root.op = SolidNode::Op::Leaf;
  p.root.leaf = 0;
  return p;
}

}  // namespace

TEST_CASE("kernel/boolean_eval: a leaf of no volume or turned inside out is rejected", "[kernel]") {
  // (The primitives reject these first; the evaluator checks again, on both leaf paths.)
  // Two copies of one triangle facing away from each other: closed but flat, a sign the
  // interval test cannot decide and the exact one finds zero.
  const SolidProgram flat = one_leaf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}});
  // A tetrahedron with its faces clockwise seen from outside.
  const SolidProgram inward =
      one_leaf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
  const SolidProgram outward =
      one_leaf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  for (bool fast : {true, false}) {
    BooleanOptions o;
    o.fast_leaves = fast;
    CHECK_THROWS_WITH(evaluate_booleans(flat, o), Catch::Contains("no volume"));
    CHECK_THROWS_WITH(evaluate_booleans(inward, o), Catch::Contains("point inwards"));
    CHECK(volume(evaluate_booleans(outward, o)) == Approx(1.0 / 6));
  }
}
