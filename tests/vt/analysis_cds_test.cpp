// SPDX-License-Identifier: AGPL-3.0-or-later
// The analysis topology and VT relation in the CDS: valid, and read back to the same topology.
#include <catch2/catch.hpp>

#include <map>

#include "kernel/build_model.h"
#include "kernel/error.h"
#include "tests/support/vt_fixtures.h"
#include "vt/analysis_cds.h"

using namespace vtm;
using namespace vtm::vt;

namespace {

/// What must survive the CDS: every alive entity with its structure, and the history.
void require_same_alive(const AnalysisTopology& a, const AnalysisTopology& b) {
  REQUIRE(a.vertices() == b.vertices());
  REQUIRE(a.edges() == b.edges());
  REQUIRE(a.faces() == b.faces());
  REQUIRE(a.bodies() == b.bodies());
  for (AVertexId v : a.vertices()) CHECK(a.vertex(v) == b.vertex(v));
  for (AEdgeId e : a.edges()) CHECK(a.edge(e) == b.edge(e));
  for (AFaceId f : a.faces()) {
    INFO("face " << f.value());
    CHECK(a.face(f) == b.face(f));
  }
  for (ABodyId x : a.bodies()) CHECK(a.body(x) == b.body(x));
  CHECK(a.history() == b.history());
}

}  // namespace

TEST_CASE("vt/analysis_cds: an undecomposed model stores the design copy", "[vt][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  Cds cds = make_cds(m, "hash");
  const Cds fresh = cds;
  const AnalysisTopology t = AnalysisTopology::from_design(m);
  store_analysis(cds, m, t);
  CHECK(check_valid(cds).empty());
  CHECK(cds.analysis_topology == fresh.analysis_topology);  // §3.1: a copy of the design
  CHECK(cds.vt_relation.empty());
  require_same_alive(load_analysis(cds), t);
}

TEST_CASE("vt/analysis_cds: the L-bracket sheet cut round-trips through the CDS", "[vt][property]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  AnalysisTopology t = AnalysisTopology::from_design(m);
  const test::LBracketCut r = test::cut_l_bracket_base(t);
  Cds cds = make_cds(m, "hash");
  store_analysis(cds, m, t);
  const auto violations = check_valid(cds);
  for (const auto& v : violations) UNSCOPED_INFO(v);
  REQUIRE(violations.empty());
  CHECK(cds.vt_relation.size() == t.history().size());
  CHECK(cds.design_topology == make_cds(m, "hash").design_topology);  // the design is untouched
  const AnalysisTopology back = load_analysis(cds);
  test::require_valid(back);
  require_same_alive(back, t);

  // And after merging back, again.
  t.merge_bodies(r.cut.face);
  store_analysis(cds, m, t);
  REQUIRE(check_valid(cds).empty());
  require_same_alive(load_analysis(cds), t);
}

namespace {

/// (type, analysis index) -> entity id of every entity that has an analysis index.
std::map<std::pair<EntityType, std::uint32_t>, EntityId> analysis_ids_of(const Cds& cds) {
  std::map<std::pair<EntityType, std::uint32_t>, EntityId> out;
  for (const Entity& e : cds.entities)
    if (e.analysis_index != kNoIndex) out[{e.type, e.analysis_index}] = e.id;
  return out;
}

/// A point inside edge e (half way along its polyline's first segment).
kernel::Vec3 inside(const AnalysisTopology& t, AEdgeId e) {
  const auto& p = t.edge(e).polyline;
  return p[0] + (p[1] - p[0]) * 0.5;
}

/// The L-bracket with its base sheet cut off (tests/support/vt_fixtures.h).
AnalysisTopology cut_bracket(const kernel::Model& m) {
  AnalysisTopology t = AnalysisTopology::from_design(m);
  test::cut_l_bracket_base(t);
  return t;
}

/// The CDS of design m with analysis t stored.
Cds stored(const kernel::Model& m, const AnalysisTopology& t) {
  Cds cds = make_cds(m, "hash");
  store_analysis(cds, m, t);
  return cds;
}

}  // namespace

TEST_CASE("vt/analysis_cds: ids persist from store to store, new ones lie above every id issued", "[vt][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  const AnalysisTopology t = cut_bracket(m);
  Cds cds = stored(m, t);
  const auto before = analysis_ids_of(cds);
  const std::uint32_t last = cds.last_id;

  // Continue from what the CDS holds: one more split, on an edge the cut did not touch.
  AnalysisTopology more = load_analysis(cds);
  const AEdgeId e = more.edges().back();
  more.split_edge(e, inside(more, e));
  store_analysis(cds, m, more);
  REQUIRE(check_valid(cds).empty());
  require_same_alive(load_analysis(cds), more);
  const auto after = analysis_ids_of(cds);
  for (const auto& [key, id] : before) {
    INFO(to_string(key.first) << " " << key.second);
    CHECK(after.at(key) == id);  // nothing renumbered
  }
  std::size_t added = 0;
  for (const auto& [key, id] : after)
    if (!before.count(key)) {
      ++added;
      CHECK(id.value() > last);
    }
  CHECK(added == 3);  // the parasite vertex and the two subset edges
  // Storing the same topology again changes nothing.
  const Cds again_before = cds;
  store_analysis(cds, m, more);
  CHECK(cds == again_before);
}

TEST_CASE("vt/analysis_cds: a topology that does not continue the stored one is refused", "[vt][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  const AnalysisTopology t = cut_bracket(m);
  Cds cds = stored(m, t);
  // A fresh decomposition whose first operation splits another edge: its parasite vertex 0
  // has another host than the stored one.
  AnalysisTopology other = AnalysisTopology::from_design(m);
  const AEdgeId e = other.edges().back();
  other.split_edge(e, inside(other, e));
  const Cds kept = cds;
  CHECK_THROWS_AS(store_analysis(cds, m, other), ContractError);
  CHECK(cds == kept);  // refused before anything changed
}

TEST_CASE("vt/analysis_cds: ids are found through analysis indices, not by their values", "[vt][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  const AnalysisTopology t = cut_bracket(m);
  Cds cds = stored(m, t);
  // Give every entity a new id far apart (as after many updates), keeping every reference.
  std::map<EntityId, EntityId> moved;
  for (const Entity& e : cds.entities) moved[e.id] = EntityId(e.id.value() * 7 + 1000);
  auto move = [&](EntityId id) { return id.valid() ? moved.at(id) : id; };
  for (Entity& e : cds.entities) {
    e.id = move(e.id);
    if (auto* g = std::get_if<EdgeGeometry>(&e.geometry)) g->start = move(g->start), g->end = move(g->end);
  }
  for (auto* rows : {&cds.design_topology, &cds.analysis_topology})
    for (TopologyRow& r : *rows) r.bounded = move(r.bounded), r.bounding = move(r.bounding);
  for (VtRow& r : cds.vt_relation) r.virtual_entity = move(r.virtual_entity), r.host = move(r.host);
  cds.last_id = cds.last_id * 7 + 1000;
  cds = sorted(std::move(cds));
  REQUIRE(check_valid(cds).empty());
  require_same_alive(load_analysis(cds), t);
  const AnalysisIds ids(cds);
  CHECK(ids(3, 0) == moved.at(EntityId(make_cds(m, "hash").entities.back().id)));  // the design body
  CHECK(next_entity_id(cds).value() == cds.last_id + 1);
}
