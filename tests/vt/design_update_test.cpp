// SPDX-License-Identifier: AGPL-3.0-or-later
// The design update of the CDS (paper §4.2): ids persist through a change.
#include "vt/design_update.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "kernel/build_model.h"
#include "kernel/error.h"
#include "tests/support/vt_fixtures.h"
#include "vt/analysis_cds.h"

namespace vtm::vt {
namespace {

kernel::Model model_of(const std::string& csg) { return kernel::build_model(csg, "test.csg").model; }

// A 60 x 30 x t plate with holes of radius 4 at the given x (y = 15).
std::string plate(double t, const std::vector<int>& xs) {
  std::string s = "difference() { cube(size = [60, 30, " + std::to_string(t) + "]);";
  for (int x : xs)
    s += " multmatrix([[1,0,0," + std::to_string(x) + "],[0,1,0,15],[0,0,1,-1],[0,0,0,1]]) { cylinder($fn = 16, $fa = 12, "
         "$fs = 2, h = " + std::to_string(t + 2) + ", r1 = 4, r2 = 4); }";
  return s + " }";
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// The CDS after the update holds the new design: every entity as make_cds has it but its id.
void require_holds(const Cds& cds, const kernel::Model& model, const DesignUpdate& u) {
  const Cds fresh = make_cds(model, "");
  REQUIRE(u.ids.size() == fresh.entities.size());
  for (std::size_t i = 0; i < fresh.entities.size(); ++i) {
    const Entity& e = entity(cds, u.ids[i]);
    CHECK(e.type == fresh.entities[i].type);
    CHECK(e.name == fresh.entities[i].name);
    CHECK(e.design_index == fresh.entities[i].design_index);
    if (e.type == EntityType::Face) CHECK(e.face() == fresh.entities[i].face());
    if (e.type == EntityType::Vertex) CHECK(e.vertex() == fresh.entities[i].vertex());
  }
  CHECK(cds.entities.size() == fresh.entities.size());
  CHECK(cds.analysis_topology == cds.design_topology);
  // Classified again against the same model, everything is Original and matched to itself.
  const DesignClassification again = classify_design(cds, fresh);
  CHECK(is_unchanged(again));
  for (std::size_t i = 0; i < again.fresh.size(); ++i) CHECK(again.fresh[i].stored == u.ids[i]);
}

}  // namespace

TEST_CASE("vt/design_update: matched entities keep their ids, new ones get ids above last_id", "[vt][update]") {
  Cds cds = make_cds(model_of(plate(5, {15, 45})), "hash");
  const Cds before = cds;
  const kernel::Model changed = model_of(plate(6, {45}));  // thicker, the first hole removed
  const DesignClassification c = classify_design(cds, make_cds(changed, ""));
  REQUIRE(counts_of(c, EntityType::Edge).deprecated == 2);
  const DesignUpdate u = update_design(cds, changed, c);
  const auto violations = check_valid(cds);
  INFO(joined(violations));
  REQUIRE(violations.empty());
  require_holds(cds, changed, u);
  for (std::size_t i = 0; i < c.fresh.size(); ++i)
    if (c.fresh[i].change == DesignChange::New) CHECK(u.ids[i].value() > before.last_id);
    else CHECK(u.ids[i] == c.fresh[i].stored);
  // The second hole's side is the same entity as before, renamed by the kernel.
  const auto side = std::find_if(before.entities.begin(), before.entities.end(),
                                 [](const Entity& e) { return e.name == "difference0/cut/cylinder1:side"; });
  REQUIRE(side != before.entities.end());
  CHECK(entity(cds, side->id).name == "difference0/cut/cylinder0:side");
  for (const StoredEntityClass& s : c.stored) CHECK(has_entity(cds, s.stored) == (s.change != DesignChange::Deprecated));
  CHECK(u.removed.size() == static_cast<std::size_t>(std::count_if(c.stored.begin(), c.stored.end(), [](const auto& s) {
          return s.change == DesignChange::Deprecated;
        })));
  CHECK(cds.last_id == before.last_id + u.added.size());
  CHECK(cds.source_hash == "hash");
}

TEST_CASE("vt/design_update: a split face keeps its id on one piece, the other is new (Figure 8)", "[vt][update]") {
  const kernel::Model flat = model_of("difference() { cube(size = [60, 30, 5]); }");
  const kernel::Model slotted = model_of(
      "difference() { cube(size = [60, 30, 5]); multmatrix([[1,0,0,25],[0,1,0,-1],[0,0,1,3],[0,0,0,1]]) { cube(size = [10, 32, 3]); } }");
  Cds cds = make_cds(flat, "");
  const std::uint32_t last = cds.last_id;
  const DesignClassification c = classify_design(cds, make_cds(slotted, ""));
  REQUIRE(c.splits.size() == 1);
  const DesignUpdate u = update_design(cds, slotted, c);
  REQUIRE(check_valid(cds).empty());
  require_holds(cds, slotted, u);
  CHECK(u.added.size() == 8 + 12 + 4 + 4);  // the slot's vertices, edges, loops and faces
  CHECK(u.added.front().value() == last + 1);
  CHECK(has_entity(cds, c.splits[0].stored_face));
}

TEST_CASE("vt/design_update: A -> B -> A keeps A's ids for what survived both steps", "[vt][update]") {
  const kernel::Model a = model_of(plate(5, {15, 45})), b = model_of(plate(6, {45}));
  Cds cds = make_cds(a, "");
  const Cds first = cds;
  const DesignUpdate ab = update_design(cds, b, classify_design(cds, make_cds(b, "")));
  const DesignClassification back = classify_design(cds, make_cds(a, ""));
  const DesignUpdate ba = update_design(cds, a, back);
  REQUIRE(check_valid(cds).empty());
  require_holds(cds, a, ba);
  // The counts of B -> A mirror those of A -> B.
  const DesignClassification there = classify_design(first, make_cds(b, ""));
  for (std::size_t t = 0; t < 6; ++t) {
    CHECK(back.counts[t].added == there.counts[t].deprecated);
    CHECK(back.counts[t].deprecated == there.counts[t].added);
  }
  // Entities that were never deprecated are where they started, under A's ids.
  for (std::size_t i = 0; i < first.entities.size(); ++i) {
    const Entity& e = first.entities[i];
    if (!has_entity(cds, e.id)) continue;
    CHECK(entity(cds, e.id).design_index == e.design_index);
    CHECK(entity(cds, e.id).geometry == e.geometry);
  }
  CHECK(std::count_if(first.entities.begin(), first.entities.end(), [&](const Entity& e) { return has_entity(cds, e.id); }) ==
        static_cast<long>(first.entities.size() - ab.removed.size()));
  // The first hole came back under new ids, never its old ones.
  for (EntityId id : ab.removed) CHECK_FALSE(has_entity(cds, id));
}

TEST_CASE("vt/design_update: a decomposed CDS is left ready for its new analysis", "[vt][update]") {
  const kernel::Model m = model_of(test::kLBracketCsg);
  AnalysisTopology t = AnalysisTopology::from_design(m);
  test::cut_l_bracket_base(t);
  Cds cds = make_cds(m, "hash");
  store_analysis(cds, m, t);
  cds.recipe.push_back({cds.entities.back().id, "divisions", std::int64_t{4}});
  REQUIRE(check_valid(cds).empty());
  const std::uint32_t last = cds.last_id;
  const kernel::Model thicker = model_of("union() { cube(size = [100, 40, 6]); cube(size = [5, 40, 80]); }");
  const DesignClassification c = classify_design(cds, make_cds(thicker, ""));
  CHECK(counts_of(c, EntityType::Face).deprecated == 0);
  const DesignUpdate u = update_design(cds, thicker, c);
  const auto violations = check_valid(cds);
  INFO(joined(violations));
  REQUIRE(violations.empty());
  CHECK(std::none_of(cds.entities.begin(), cds.entities.end(), [](const Entity& e) { return e.origin == Origin::Analysis; }));
  CHECK(cds.vt_relation.empty());
  CHECK(cds.recipe.empty());
  CHECK(cds.last_id == last + u.added.size());
  require_holds(cds, thicker, u);
  // The next step can store an analysis of the new design on it.
  store_analysis(cds, thicker, AnalysisTopology::from_design(thicker));
  CHECK(check_valid(cds).empty());
}

TEST_CASE("vt/design_update: a classification of another design is refused", "[vt][update]") {
  const kernel::Model a = model_of(plate(5, {15, 45})), b = model_of(plate(5, {45}));
  Cds cds = make_cds(a, "");
  const DesignClassification of_b = classify_design(make_cds(b, ""), make_cds(a, ""));
  CHECK_THROWS_AS(update_design(cds, a, of_b), ContractError);
  const DesignClassification right = classify_design(cds, make_cds(b, ""));
  CHECK_THROWS_AS(update_design(cds, a, right), ContractError);  // not the model it was made with
  CHECK_NOTHROW(update_design(cds, b, right));
}

}  // namespace vtm::vt
