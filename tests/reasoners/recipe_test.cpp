// SPDX-License-Identifier: AGPL-3.0-or-later
// The meshing recipe on decomposed parts: the interval problem is feasible, every constraint
// holds, sheets get their layers through the thickness, and mapped walls match.
#include <catch2/catch.hpp>

#include "kernel/build_model.h"
#include "reasoners/decompose.h"
#include "reasoners/recipe.h"
#include "tests/support/corpus.h"
#include "tests/support/vt_fixtures.h"

using namespace vtm;
using namespace vtm::reasoners;

TEST_CASE("reasoners/recipe: the L-bracket's divisions", "[reasoners][golden]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  const auto r = make_recipe(m, t, d, {.size = 2.5, .min_layers = 2, .intervals = {}, .fixed_divisions = {}, .fixed_bands = {}});
  REQUIRE(r.has_value());
  CHECK(check_solution(r.value().problem, r.value().solution.divisions).empty());
  // Thickness 5 at size 2.5: two layers in each sheet.
  for (const Band& b : r.value().bands)
    if (b.to - b.from == Approx(5)) CHECK(b.layers == 2);
  // The 100 mm bottom edge of the base: 95 mm in the sheet -> 38 divisions at 2.5.
  int long_edges = 0;
  for (vt::AEdgeId e : t.edges())
    if (r.value().edge_divisions[e.value()] == 38) ++long_edges;
  CHECK(long_edges >= 4);
}

TEST_CASE("reasoners/recipe: every decomposed corpus model gets a feasible recipe", "[reasoners][property]") {
  for (const test::CorpusModel& cm : test::corpus()) {
    INFO("model " << cm.name);
    const kernel::Model m = test::build_corpus_model(cm);
    vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
    const Decomposition d = decompose(m, t);
    const auto r = make_recipe(m, t, d);
    if (!r) FAIL(r.error().message);
    CHECK(check_solution(r.value().problem, r.value().solution.divisions).empty());
    WARN(cm.name << ": " << r.value().problem.vars.size() << " variables, " << r.value().problem.equalities.size()
                 << " equalities, " << r.value().problem.even_sums.size() << " even sums, status "
                 << r.value().solution.solver_status << ", " << r.value().solution.stats.seconds << " s");
  }
}

TEST_CASE("reasoners/recipe: every loop of a paved face with holes gets >= 6 divisions", "[reasoners][unit]") {
  // A plate with a 3 x 3 square hole at the default size (10.3): one division a side would
  // give the hole a ring of 4 nodes, which the quad mesher cannot pave around.
  const kernel::Model m = kernel::build_model(
                              "difference() { cube(size = [400, 100, 3]);"
                              " multmatrix([[1,0,0,100],[0,1,0,50],[0,0,1,-1],[0,0,0,1]]) { cube(size = [3, 3, 5]); } }",
                              "plate.csg")
                              .model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  const auto r = make_recipe(m, t, d);
  REQUIRE(r.has_value());
  CHECK(check_solution(r.value().problem, r.value().solution.divisions).empty());
  int holed = 0;
  for (vt::AFaceId f : r.value().paved) {
    if (t.face(f).loops.size() < 2) continue;
    ++holed;
    for (const vt::ALoop& l : t.face(f).loops) {
      int n = 0;
      for (const vt::AOrientedEdge& oe : l.edges) n += r.value().edge_divisions[oe.edge.value()];
      CHECK(n >= 6);
    }
  }
  CHECK(holed == 2);  // the plate's top and bottom
}
