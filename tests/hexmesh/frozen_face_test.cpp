// SPDX-License-Identifier: AGPL-3.0-or-later
// hexmesh/frozen_face.h: the frozen nodes on each edge of a face, in order along it, and the
// refusal of an edge that carries another number of them than its divisions + 1.
#include <catch2/catch.hpp>

#include "hexmesh/frozen_face.h"
#include "kernel/error.h"
#include "tests/support/fixtures.h"

using namespace vtm;

namespace {

/// A 2 x 2 grid of quads on the cube's face x = 0 (y, z in [0, 1]); node (j, k) = 1 + j + 3k.
struct Grid {
  std::vector<kernel::Vec3> points;
  std::vector<std::array<std::uint32_t, 4>> quads;
};
Grid grid_on_xmin() {
  Grid g;
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 2; ++j) g.points.push_back({0, 0.5 * j, 0.5 * k});
  for (std::uint32_t k = 0; k < 2; ++k)
    for (std::uint32_t j = 0; j < 2; ++j) {
      const std::uint32_t a = 1 + j + 3 * k;
      g.quads.push_back({a, a + 1, a + 4, a + 3});
    }
  return g;
}

}  // namespace

TEST_CASE("hexmesh/frozen_face: each edge of the face gets its boundary nodes from its start", "[hexmesh][unit]") {
  const kernel::Model model = test::unit_cube_model();
  const auto t = vt::AnalysisTopology::from_design(model);
  const vt::AFaceId xmin(0);
  const Grid g = grid_on_xmin();
  const std::vector<int> divisions(t.edge_count(), 2);
  const auto edges = hexmesh::frozen_edges(t, xmin, g.quads, g.points, divisions, 1e-9);
  REQUIRE(edges.size() == 4);
  for (const auto& fe : edges) {
    INFO("edge " << fe.edge.value());
    REQUIRE(fe.nodes.size() == 3);
    const vt::AEdge& e = t.edge(fe.edge);
    CHECK(g.points[fe.nodes.front() - 1] == t.vertex(e.start).point);
    CHECK(g.points[fe.nodes.back() - 1] == t.vertex(e.end).point);
    CHECK(g.points[fe.nodes[1] - 1] == 0.5 * (t.vertex(e.start).point + t.vertex(e.end).point));
    CHECK(fe.nodes[1] != 5);  // never the grid's inner node
  }
}

TEST_CASE("hexmesh/frozen_face: an edge with other divisions than its frozen nodes is refused, naming it",
          "[hexmesh][unit]") {
  const kernel::Model model = test::unit_cube_model();
  const auto t = vt::AnalysisTopology::from_design(model);
  const vt::AFaceId xmin(0);
  const Grid g = grid_on_xmin();
  std::vector<int> divisions(t.edge_count(), 2);
  const vt::AEdgeId e = t.face(xmin).loops.front().edges.back().edge;
  divisions[e.value()] = 3;
  try {
    (void)hexmesh::frozen_edges(t, xmin, g.quads, g.points, divisions, 1e-9);
    FAIL("no ContractError");
  } catch (const ContractError& err) {
    CHECK_THAT(err.what(), Catch::Matchers::Contains("frozen face 0, edge " + std::to_string(e.value())) &&
                               Catch::Matchers::Contains("3 divisions need 4"));
  }
  // A node id outside the points.
  Grid bad = grid_on_xmin();
  bad.quads[0][0] = 99;
  CHECK_THROWS_AS(hexmesh::frozen_edges(t, xmin, bad.quads, bad.points, std::vector<int>(t.edge_count(), 2), 1e-9),
                  ContractError);
}
