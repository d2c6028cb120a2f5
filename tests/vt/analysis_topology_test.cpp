// SPDX-License-Identifier: AGPL-3.0-or-later
// The VT operators on real B-reps: every operator keeps the analysis topology valid, records
// itself in the VT relation, and merges undo splits (paper §3.3).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <variant>

#include "kernel/build_model.h"
#include "kernel/error.h"
#include "tests/support/vt_fixtures.h"
#include "vt/analysis_topology.h"

using namespace vtm;
using namespace vtm::vt;
using kernel::Vec3;
using namespace vtm::test;

namespace {

}  // namespace

TEST_CASE("vt/analysis_topology: starts as a copy of the design topology", "[vt][unit]") {
  const kernel::Model m = kernel::build_model(kLBracketCsg, "l.csg").model;
  const AnalysisTopology t = AnalysisTopology::from_design(m);
  require_valid(t);
  CHECK(t.vertices().size() == m.num_vertices());
  CHECK(t.edges().size() == m.num_edges());
  CHECK(t.faces().size() == m.num_faces());
  CHECK(t.bodies().size() == 1);
  CHECK(t.history().empty());
  CHECK(t.design_host(2, 3) == Host{2, 3, true});
}

TEST_CASE("vt/analysis_topology: cutting the L-bracket's base sheet off and merging it back", "[vt][property]") {
  const kernel::Model m = kernel::build_model(kLBracketCsg, "l.csg").model;
  AnalysisTopology t = AnalysisTopology::from_design(m);
  const AnalysisTopology pristine = t;
  const LBracketCut r = cut_l_bracket_base(t);  // checks validity after every operator
  CHECK(t.vertex(r.s0.vertex).kind == Kind::Parasite);
  CHECK(t.edge(r.s0.edges[0]).kind == Kind::Subset);
  CHECK(t.edge(r.bottom.edge).kind == Kind::Parasite);
  CHECK(t.bodies().size() == 2);
  const auto small = t.body(r.cut.bodies[0]).faces.size(), large = t.body(r.cut.bodies[1]).faces.size();
  CHECK(std::min(small, large) == 6);  // the base sheet is a box
  CHECK(t.face(r.cut.face).kind == Kind::Parasite);
  CHECK(t.face(r.cut.face).cells[0].valid());
  CHECK(t.face(r.cut.face).cells[1].valid());
  CHECK(t.design_host(3, r.cut.bodies[0].value()) == Host{3, 0, true});
  CHECK(t.design_host(2, r.bottom.faces[0].value()).design);

  // The VT relation holds every step: 3 records per split.
  CHECK(t.history().size() == 3 * 6);
  CHECK(t.history().back().kind == VtOperation::SplitBody);

  // Undo by merges: body, then faces across the parasite edges, then the parasite vertices.
  t.merge_bodies(r.cut.face);
  require_valid(t);
  for (AEdgeId e : {r.bottom.edge, r.side0.edge, r.side1.edge}) {
    t.merge_faces(e);
    require_valid(t);
  }
  t.merge_edges(r.s0.vertex);
  require_valid(t);
  t.merge_edges(r.s1.vertex);
  require_valid(t);
  CHECK(t.vertices().size() == pristine.vertices().size());
  CHECK(t.edges().size() == pristine.edges().size());
  CHECK(t.faces().size() == pristine.faces().size());
  CHECK(t.bodies().size() == 1);
}

TEST_CASE("vt/analysis_topology: operators refuse what they cannot do", "[vt][unit]") {
  const kernel::Model m = kernel::build_model(kLBracketCsg, "l.csg").model;
  AnalysisTopology t = AnalysisTopology::from_design(m);
  const AVertexId v0 = vertex_at(t, {0, 0, 0});
  CHECK_THROWS_AS(t.merge_edges(v0), vtm::ContractError);          // a corner bounds 3 edges
  CHECK_THROWS_AS(t.split_edge(edge_through(t, {50, 0, 0}), {0, 0, 0}), vtm::ContractError);  // at an end
  CHECK_THROWS_AS(t.merge_bodies(AFaceId(0)), vtm::ContractError);  // a boundary face
  CHECK(t.check_valid().empty());
}

TEST_CASE("vt/analysis_topology: a chord of a hole's ring closes off a disk beside the hole", "[vt][unit]") {
  // A plate with a square hole; a cut from the hole's right side round to its top side,
  // through the plate, closes off a piece of the top face; the rest keeps the hole's loop.
  const kernel::Model m =
      kernel::build_model("difference() { cube(size = [10, 10, 1]); multmatrix([[1, 0, 0, 4], [0, 1, 0, 4], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [2, 2, 3]); } }",
                          "hole.csg")
          .model;
  AnalysisTopology t = AnalysisTopology::from_design(m);
  t.set_checking(true);
  const AVertexId a = t.split_edge(edge_through(t, {6, 5, 1}), {6, 5, 1}).vertex;
  const AVertexId b = t.split_edge(edge_through(t, {5, 6, 1}), {5, 6, 1}).vertex;
  const AFaceId top = face_with(t, a, b, {0, 0, 1});
  REQUIRE(t.face(top).loops.size() == 2);
  const SplitFaceResult r = t.split_face(top, a, b, {{7, 7, 1}});
  REQUIRE(r.faces[1].valid());
  std::size_t disks = 0, with_hole = 0;
  for (AFaceId f : r.faces) {
    disks += t.face(f).loops.size() == 1 && t.face(f).loops[0].edges.size() == 3;  // the chord and the two half sides of the hole at its corner
    with_hole += t.face(f).loops.size() == 2;
  }
  CHECK(disks == 1);
  CHECK(with_hole == 1);
  CHECK(t.check_valid().empty());
}

TEST_CASE("vt/analysis_topology: a ring round a hole's cylinder splits it at that height", "[vt][unit]") {
  const kernel::Model m = kernel::build_model(
      "difference() { cube(size = [10, 10, 2]); multmatrix([[1, 0, 0, 5], [0, 1, 0, 5], [0, 0, 1, -1], [0, 0, 0, 1]]) "
      "{ cylinder($fn = 12, h = 4, r1 = 2, r2 = 2, center = false); } }",
      "bore.csg").model;
  AnalysisTopology t = AnalysisTopology::from_design(m);
  t.set_checking(true);
  AFaceId side;
  for (AFaceId f : t.faces())
    if (std::holds_alternative<kernel::Cylinder>(t.face(f).surface)) side = f;
  REQUIRE(side.valid());
  REQUIRE(t.face(side).loops.size() == 2);
  std::vector<Vec3> ring;
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * std::numbers::pi * k / 12;
    ring.push_back({5 + 2 * std::cos(a), 5 + 2 * std::sin(a), 1.5});
  }
  const auto r = t.imprint_loop(side, ring, {0});
  for (AFaceId f : r.faces) {
    CHECK(t.face(f).loops.size() == 2);  // one of the hole's circles and the ring
    double lo = 1e300, hi = -1e300;
    for (const ALoop& l : t.face(f).loops)
      for (const AOrientedEdge& oe : l.edges)
        for (const Vec3& p : t.edge(oe.edge).polyline) lo = std::min(lo, p.z), hi = std::max(hi, p.z);
    CHECK((hi - lo == Approx(1.5) || hi - lo == Approx(0.5)));
  }
  CHECK(t.check_valid().empty());
}
