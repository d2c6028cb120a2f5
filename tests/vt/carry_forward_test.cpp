// SPDX-License-Identifier: AGPL-3.0-or-later
// The stored decomposition carried onto a variant (paper §4.2-§4.3): the VT history replayed
// on the variant's design topology, refused where the variant moved away from it.
#include "vt/carry_forward.h"

#include <catch2/catch.hpp>

#include <string>

#include "kernel/build_model.h"
#include "tests/support/vt_fixtures.h"
#include "vt/analysis_cds.h"
#include "vt/cds.h"

namespace vtm::vt {
namespace {

kernel::Model model_of(const std::string& csg) { return kernel::build_model(csg, "test.csg").model; }

// The L-bracket of tests/support/vt_fixtures.h with its base leg `base` long and its upright
// `upright` thick.
std::string l_bracket(double base, double upright) {
  return "union() { cube(size = [" + std::to_string(base) + ", 40, 5]); cube(size = [" + std::to_string(upright) + ", 40, 80]); }";
}

// The base sheet cut off by hand, then the bottom parasite edge split once more, so that the
// parasite face's loop holds subsets made after it (the replay reads them back as their edge).
AnalysisTopology decomposed(const kernel::Model& m) {
  AnalysisTopology t = AnalysisTopology::from_design(m);
  const test::LBracketCut cut = test::cut_l_bracket_base(t);
  t.split_edge(cut.bottom.edge, {5, 20, 0});
  test::require_valid(t);
  return t;
}

constexpr double kTol = 1e-6;

// t carried onto the variant by index with every operation replayed: the stored structure,
// valid.
AnalysisTopology carried_whole(const AnalysisTopology& t, const kernel::Model& variant) {
  const Expected<CarriedTopology> carried = carry_forward(t, variant, {}, kTol);
  REQUIRE(carried);
  CHECK(carried.value().skipped.empty());
  const AnalysisTopology& c = carried.value().topology;
  CHECK(structure_gap(t, c).empty());
  CHECK(c.check_valid().empty());
  return c;
}

}  // namespace

TEST_CASE("vt/carry_forward: on the same design the replay gives the stored topology back", "[vt][update]") {
  const kernel::Model m = model_of(test::kLBracketCsg);
  const AnalysisTopology t = decomposed(m);
  const Expected<CarriedTopology> again = carry_forward(t, m, {}, kTol);
  REQUIRE(again);
  CHECK(again.value().skipped.empty());
  CHECK(again.value().topology == t);  // geometry and history included
  for (std::size_t d = 0; d < 4; ++d)
    for (const auto& [from, to] : again.value().ids[d]) CHECK(from == to);
  // From the CDS, whose tombstones have no boundary: the same structure and alive geometry.
  Cds cds = make_cds(m, "hash");
  store_analysis(cds, m, t);
  const AnalysisTopology loaded = load_analysis(cds);
  const Expected<CarriedTopology> carried = carry_forward(loaded, m, {}, kTol);
  REQUIRE(carried);
  CHECK(structure_gap(loaded, carried.value().topology).empty());
  CHECK(carried.value().topology.history() == t.history());
  for (AVertexId v : t.vertices()) CHECK(carried.value().topology.vertex(v).point == t.vertex(v).point);
}

TEST_CASE("vt/carry_forward: a longer base leg keeps every parasite where it was", "[vt][update]") {
  const AnalysisTopology t = decomposed(model_of(test::kLBracketCsg));
  const AnalysisTopology c = carried_whole(t, model_of(l_bracket(120, 5)));
  for (AVertexId v : t.vertices())
    if (t.vertex(v).kind == Kind::Parasite) CHECK(c.vertex(v).point == t.vertex(v).point);
  // The base's far end moved with the variant: some original vertex is at x = 120.
  bool far = false;
  for (AVertexId v : c.vertices()) far = far || c.vertex(v).point.x == 120;
  CHECK(far);
}

TEST_CASE("vt/carry_forward: a thicker upright moves the cut with the upright's face (two-way projection)", "[vt][update]") {
  const AnalysisTopology t = decomposed(model_of(test::kLBracketCsg));
  const AnalysisTopology c = carried_whole(t, model_of(l_bracket(100, 6)));
  // The parasite vertices on the bottom edges and the cutting piece follow the face at x = 6.
  for (AVertexId v : t.vertices())
    if (t.vertex(v).kind == Kind::Parasite && t.vertex(v).host.dim == 1 && t.vertex(v).point.y != 20)
      CHECK(c.vertex(v).point.x == Approx(6));
  for (AFaceId f : c.faces())
    if (c.face(f).kind == Kind::Parasite) {
      const auto& pl = std::get<kernel::Plane>(c.face(f).surface);
      CHECK(std::abs(pl.origin.x) == Approx(6));
      CHECK(pl.normal.x == Approx(1));  // the stored piece's side
    }
}

TEST_CASE("vt/carry_forward: a cut the variant leaves behind is skipped, and its body stays whole", "[vt][update]") {
  // A cut across the base at x = 50 (no design face beside it) on a base 40 long: the
  // parasite vertices keep their place along their edges (half way along the bottom ones),
  // which leaves the cutting plane x = 50 behind.
  const kernel::Model m = model_of(test::kLBracketCsg);
  AnalysisTopology t = AnalysisTopology::from_design(m);
  const AVertexId a = t.split_edge(test::edge_through(t, {50, 0, 0}), {50, 0, 0}).vertex;
  const AVertexId b = t.split_edge(test::edge_through(t, {50, 40, 0}), {50, 40, 0}).vertex;
  const AVertexId c = t.split_edge(test::edge_through(t, {50, 0, 5}), {50, 0, 5}).vertex;
  const AVertexId d = t.split_edge(test::edge_through(t, {50, 40, 5}), {50, 40, 5}).vertex;
  const AEdgeId bottom = t.split_face(test::face_with(t, a, b, {0, 0, -1}), a, b).edge;
  const AEdgeId top = t.split_face(test::face_with(t, c, d, {0, 0, 1}), c, d).edge;
  const AEdgeId side0 = t.split_face(test::face_with(t, a, c, {0, -1, 0}), a, c).edge;
  const AEdgeId side1 = t.split_face(test::face_with(t, b, d, {0, 1, 0}), b, d).edge;
  const SplitBodyResult cut =
      t.split_body(t.bodies().front(),
                   {test::from_to(t, bottom, a), test::from_to(t, side1, b), test::from_to(t, top, d), test::from_to(t, side0, c)},
                   kernel::Plane{{50, 20, 2.5}, {1, 0, 0}});
  test::require_valid(t);
  const Expected<CarriedTopology> carried = carry_forward(t, model_of(l_bracket(40, 5)), {}, kTol);
  REQUIRE(carried);
  const CarriedTopology& k = carried.value();
  REQUIRE(k.skipped.size() == 1);
  CHECK_THAT(k.skipped[0], Catch::Contains("split_body") && Catch::Contains("off its plane"));
  CHECK(k.topology.check_valid().empty());
  CHECK(k.topology.bodies().size() == 1);  // the split was not made: one cell, for the reasoners
  CHECK_FALSE(k.ids[3].count(cut.bodies[0].value()));
  CHECK_FALSE(k.ids[2].count(cut.face.value()));
  // What came before the cut was carried: a at x = 20, half way along its edge as stored.
  REQUIRE(k.ids[0].count(a.value()));
  CHECK(k.topology.vertex(AVertexId(k.ids[0].at(a.value()))).point.x == Approx(20));
}

TEST_CASE("vt/carry_forward: through the design classification, the cut is carried onto a bracket with a hole added", "[vt][update]") {
  const kernel::Model m = model_of(test::kLBracketCsg);
  const AnalysisTopology t = decomposed(m);
  const std::string holed = "difference() { " + l_bracket(100, 5) +
                            " multmatrix([[1,0,0,60],[0,1,0,20],[0,0,1,-1],[0,0,0,1]]) { cylinder($fn = 12, $fa = 12, $fs = 2, "
                            "h = 7, r1 = 4, r2 = 4); } }";
  const kernel::Model variant = model_of(holed);
  SECTION("by index, the other design entities are refused") {
    const Expected<CarriedTopology> carried = carry_forward(t, variant, {}, kTol);
    REQUIRE_FALSE(carried);
    CHECK(carried.error().code == "not_carried");
    CHECK_THAT(carried.error().message, Catch::Contains("the stored design has"));
  }
  SECTION("through the classification, every operation is replayed on the entities it names") {
    Cds cds = make_cds(m, "hash");
    store_analysis(cds, m, t);
    const DesignClassification dc = classify_design(cds, make_cds(variant, "other"));
    const Expected<CarriedTopology> carried = carry_forward(load_analysis(cds), variant, design_map(cds, dc), kTol);
    REQUIRE(carried);
    const CarriedTopology& k = carried.value();
    CHECK(k.skipped.empty());
    CHECK(k.topology.check_valid().empty());
    CHECK(k.topology.bodies().size() == 2);  // the base sheet (with the hole) and the rest
    for (AVertexId v : t.vertices())
      if (t.vertex(v).kind == Kind::Parasite) {
        REQUIRE(k.ids[0].count(v.value()));
        CHECK(k.topology.vertex(AVertexId(k.ids[0].at(v.value()))).point == t.vertex(v).point);
      }
  }
}

}  // namespace vtm::vt
