// SPDX-License-Identifier: AGPL-3.0-or-later
// reasoners/sheet_geometry.h: split_or_refuse refuses a cut through a vertex of the face's
// loops (one of the two faces would have a loop that runs out along a line and back), and
// makes the same cut stopped at that vertex.
#include <catch2/catch.hpp>

#include <algorithm>
#include <tuple>

#include "kernel/build_model.h"
#include "reasoners/sheet_geometry.h"
#include "tests/support/vt_fixtures.h"

using namespace vtm;
using namespace vtm::reasoners;
using kernel::Vec3;

namespace {

/// Whether two edges of f overlap: a segment's midpoint of one lies on another.
bool has_overlapping_edges(const vt::AnalysisTopology& t, vt::AFaceId f) {
  std::vector<vt::AEdgeId> edges;
  for (const vt::ALoop& l : t.face(f).loops)
    for (const vt::AOrientedEdge& oe : l.edges) edges.push_back(oe.edge);
  for (vt::AEdgeId e : edges) {
    const auto& poly = t.edge(e).polyline;
    for (std::size_t i = 1; i < poly.size(); ++i)
      for (vt::AEdgeId o : edges)
        if (o != e && kernel::dist_to_polyline(0.5 * (poly[i - 1] + poly[i]), t.edge(o).polyline) < 1e-9) return true;
  }
  return false;
}

/// The L-bracket's front face (y = 0), an L with its inner corner at (5, 0, 5), with vertices
/// split in at the foot (5, 0, 0) and the top (5, 0, 8) of the wall's inner side; the
/// topology checks itself after every operator.
struct FrontFace {
  kernel::Model m = kernel::build_model(test::kLBracketCsg, "part.csg").model;
  vt::AnalysisTopology t = checked(vt::AnalysisTopology::from_design(m));
  vt::AVertexId foot = t.split_edge(test::edge_through(t, {5, 0, 0}), {5, 0, 0}).vertex;
  vt::AVertexId top = t.split_edge(test::edge_through(t, {5, 0, 8}), {5, 0, 8}).vertex;
  vt::AVertexId corner = test::vertex_at(t, {5, 0, 5});
  vt::AFaceId front = test::face_with(t, foot, top, {0, -1, 0});

  static vt::AnalysisTopology checked(vt::AnalysisTopology t) {
    t.set_checking(true);
    return t;
  }
};

}  // namespace

TEST_CASE("reasoners/sheet_geometry: a cut through a corner of the face, on along its edge, is refused", "[reasoners][unit]") {
  // The L-bracket's front face (y = 0) is an L whose inner corner is (5, 0, 5); the cut from
  // (5, 0, 0) up the wall's inner side to (5, 0, 8) passes that corner and runs on along the
  // edge from it: the piece beside the plate's end would go out along that edge and come
  // back (seed 101000517's plate top, cut so by a lateral edge).
  FrontFace ff;
  vt::AnalysisTopology& t = ff.t;
  const auto [foot, top, corner, front] = std::tuple(ff.foot, ff.top, ff.corner, ff.front);
  const std::size_t faces_before = t.faces().size();
  try {
    split_or_refuse(t, front, foot, top);
    FAIL("the cut through the corner was made");
  } catch (const Refusal& r) {
    INFO(r.what());
    CHECK(std::string(r.what()).find("passes through its vertex " + std::to_string(corner.value())) != std::string::npos);
  }
  CHECK(t.faces().size() == faces_before);  // nothing changed
  CHECK(t.face(front).alive);
  test::require_valid(t);
  // Stopped at the corner, the cut splits the face into two faces without overlapping edges.
  const auto r = split_or_refuse(t, front, foot, corner);
  test::require_valid(t);
  for (vt::AFaceId f : r.faces) {
    REQUIRE(f.valid());
    CHECK_FALSE(has_overlapping_edges(t, f));
  }
}

TEST_CASE("reasoners/sheet_geometry: a cut across the face between two of its edges is made", "[reasoners][unit]") {
  // The control: the plate's end cut off the front face from (50, 0, 0) to (50, 0, 5) touches
  // no other vertex.
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "part.csg").model;
  auto t = vt::AnalysisTopology::from_design(m);
  t.set_checking(true);
  const vt::AVertexId low = t.split_edge(test::edge_through(t, {50, 0, 0}), {50, 0, 0}).vertex;
  const vt::AVertexId high = t.split_edge(test::edge_through(t, {50, 0, 5}), {50, 0, 5}).vertex;
  const auto r = split_or_refuse(t, test::face_with(t, low, high, {0, -1, 0}), low, high);
  test::require_valid(t);
  CHECK(r.faces[0].valid());
  CHECK(r.faces[1].valid());
}

TEST_CASE("reasoners/sheet_geometry: straight_path stops at the corner and takes the edge on from there", "[reasoners][unit]") {
  // The same course as above through straight_path: a new edge from (5, 0, 0) to the corner,
  // then the edge already there up the wall's side to (5, 0, 8).
  FrontFace ff;
  vt::AnalysisTopology& t = ff.t;
  const auto [foot, top, corner, front] = std::tuple(ff.foot, ff.top, ff.corner, ff.front);
  const vt::AEdgeId along_wall = test::edge_between(t, corner, top);
  REQUIRE(t.bodies().size() == 1);
  const auto path = straight_path(t, t.bodies()[0], t.face(front).surface, foot, top, 1e-6);
  test::require_valid(t);
  REQUIRE(path.size() == 2);
  CHECK(t.start_of(path[0]) == foot);
  CHECK(t.end_of(path[0]) == corner);
  CHECK(path[1].edge == along_wall);
  CHECK(t.end_of(path[1]) == top);
  for (vt::AFaceId f : t.faces_of(path[0].edge)) CHECK_FALSE(has_overlapping_edges(t, f));
}
