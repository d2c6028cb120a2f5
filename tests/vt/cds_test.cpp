// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vt/cds.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <string>

#include "kernel/error.h"
#include "tests/support/fixtures.h"

namespace vtm::vt {
namespace {

using kernel::Sense;

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// True if some violation contains every one of `parts`.
bool reports(const std::vector<std::string>& violations, std::initializer_list<std::string> parts) {
  return std::any_of(violations.begin(), violations.end(), [&](const std::string& v) {
    return std::all_of(parts.begin(), parts.end(),
                       [&](const std::string& p) { return v.find(p) != std::string::npos; });
  });
}

std::size_t count_type(const Cds& cds, EntityType t) {
  return static_cast<std::size_t>(std::count_if(cds.entities.begin(), cds.entities.end(),
                                                [t](const Entity& e) { return e.type == t; }));
}

std::vector<TopologyRow> rows_of(const std::vector<TopologyRow>& rows, EntityId bounded) {
  std::vector<TopologyRow> out;
  for (const TopologyRow& r : rows)
    if (r.bounded == bounded) out.push_back(r);
  return out;
}

// Entity ids of make_cds: 1 + offset of the type + kernel index (see cds.h).
constexpr std::uint32_t kFirstEdge = 9, kFirstLoop = 21, kFirstFace = 27, kShell = 33, kBody = 34;

}  // namespace

TEST_CASE("vt/fixtures: the unit cube is a closed, consistently oriented 2-manifold",
          "[vt][unit]") {
  const kernel::Model m = test::unit_cube_model();
  REQUIRE(m.num_vertices() == 8);
  REQUIRE(m.num_edges() == 12);
  REQUIRE(m.num_loops() == 6);
  REQUIRE(m.num_faces() == 6);
  // Euler-Poincare: V - E + F - (L - F) = 2 (S - G) with S = 1, G = 0.
  const long chi = 8 - 12 + 6 - (6 - 6);
  CHECK(chi == 2);
  std::map<std::uint32_t, int> forward, reversed;
  for (kernel::LoopId l : m.loops()) {
    const kernel::Loop& loop = m.loop(l);
    for (std::size_t k = 0; k < loop.edges.size(); ++k) {
      const kernel::OrientedEdge& a = loop.edges[k];
      const kernel::OrientedEdge& b = loop.edges[(k + 1) % loop.edges.size()];
      const auto head = a.sense == Sense::Forward ? m.edge(a.edge).end : m.edge(a.edge).start;
      const auto tail = b.sense == Sense::Forward ? m.edge(b.edge).start : m.edge(b.edge).end;
      CHECK(head == tail);  // the loop is closed
      (a.sense == Sense::Forward ? forward : reversed)[a.edge.value()]++;
      CHECK(m.edge(a.edge).faces[a.sense == Sense::Forward ? 0 : 1] == loop.face);
    }
  }
  for (kernel::EdgeId e : m.edges()) {
    INFO("edge " << m.edge(e).name);
    CHECK(forward[e.value()] == 1);
    CHECK(reversed[e.value()] == 1);
  }
  // Each triangle winds counter-clockwise around its face's outward normal.
  for (const kernel::Triangle& t : m.triangles()) {
    const auto& p = m.points();
    const kernel::Vec3 n = cross(p[t.v[1]] - p[t.v[0]], p[t.v[2]] - p[t.v[1]]);
    CHECK(dot(n, std::get<kernel::Plane>(m.face(t.face).surface).normal) > 0);
  }
  CHECK(m.edge(kernel::EdgeId(0)).name == "cube0:ymin|cube0:zmin");
}

TEST_CASE("vt/make_cds: one entity per kernel entity, numbered by type", "[vt][unit]") {
  const Cds cds = make_cds(test::unit_cube_model(), "hash-1");
  REQUIRE(cds.entities.size() == 34);
  CHECK(count_type(cds, EntityType::Vertex) == 8);
  CHECK(count_type(cds, EntityType::Edge) == 12);
  CHECK(count_type(cds, EntityType::Loop) == 6);
  CHECK(count_type(cds, EntityType::Face) == 6);
  CHECK(count_type(cds, EntityType::Shell) == 1);
  CHECK(count_type(cds, EntityType::Body) == 1);
  for (std::size_t i = 0; i < cds.entities.size(); ++i) {
    CHECK(cds.entities[i].id == EntityId(static_cast<std::uint32_t>(i + 1)));
    CHECK(cds.entities[i].kind == Kind::Original);
    CHECK(cds.entities[i].origin == Origin::Design);
  }
  CHECK(entity(cds, EntityId(kFirstEdge)).type == EntityType::Edge);
  CHECK(entity(cds, EntityId(kFirstEdge)).name == "cube0:ymin|cube0:zmin");
  CHECK(entity(cds, EntityId(kFirstFace)).name == "cube0:xmin");
  CHECK(entity(cds, EntityId(kFirstFace + 5)).name == "cube0:zmax");
  CHECK(entity(cds, EntityId(kBody)).name == "cube0");
  CHECK(entity(cds, EntityId(1)).name.empty());  // vertices carry no name (§4.1.2)
  CHECK(cds.source_hash == "hash-1");
  CHECK(cds.schema_version == kSchemaVersion);
}

TEST_CASE("vt/make_cds: design topology with orientations", "[vt][unit]") {
  const kernel::Model m = test::unit_cube_model();
  const Cds cds = make_cds(m, "h");
  // 12 edges x 2 ends + 6 loops x 4 edges + 6 faces x 1 loop + 1 shell x 6 faces + 1 body.
  REQUIRE(cds.design_topology.size() == 24 + 24 + 6 + 6 + 1);
  for (kernel::EdgeId e : m.edges()) {
    const EntityId id(kFirstEdge + e.value());
    const auto ends = rows_of(cds.design_topology, id);
    REQUIRE(ends.size() == 2);
    CHECK(ends[0].bounding == EntityId(1 + m.edge(e).start.value()));
    CHECK((ends[0].role == Role::Start && ends[0].orientation == -1));
    CHECK(ends[1].bounding == EntityId(1 + m.edge(e).end.value()));
    CHECK((ends[1].role == Role::End && ends[1].orientation == +1));
    // The loop that uses the edge Forward belongs to Edge::faces[0].
    int forward_loops = 0;
    for (const TopologyRow& r : cds.design_topology) {
      if (r.bounding != id || r.orientation != +1) continue;
      ++forward_loops;
      const EntityId face(kFirstFace + m.edge(e).faces[0].value());
      const auto face_rows = rows_of(cds.design_topology, face);
      REQUIRE(face_rows.size() == 1);
      CHECK(face_rows[0].bounding == r.bounded);
    }
    CHECK(forward_loops == 1);
  }
  const auto loop0 = rows_of(cds.design_topology, EntityId(kFirstLoop));
  REQUIRE(loop0.size() == 4);
  for (std::uint32_t k = 0; k < 4; ++k) {
    const kernel::OrientedEdge& oe = m.loop(kernel::LoopId(0)).edges[k];
    CHECK(loop0[k].position == k);
    CHECK(loop0[k].bounding == EntityId(kFirstEdge + oe.edge.value()));
    CHECK(loop0[k].orientation == (oe.sense == Sense::Forward ? 1 : -1));
  }
  const auto face0 = rows_of(cds.design_topology, EntityId(kFirstFace));
  REQUIRE(face0.size() == 1);
  CHECK((face0[0].bounding == EntityId(kFirstLoop) && face0[0].role == Role::Outer));
  CHECK(rows_of(cds.design_topology, EntityId(kShell)).size() == 6);
  const auto body = rows_of(cds.design_topology, EntityId(kBody));
  REQUIRE(body.size() == 1);
  CHECK((body[0].bounding == EntityId(kShell) && body[0].role == Role::Outer));
}

TEST_CASE("vt/make_cds: inner loops and void shells get role Inner", "[vt][unit]") {
  kernel::Model m = test::unit_cube_model();
  m.loop(kernel::LoopId(2)).outer = false;
  m.shell(kernel::ShellId(0)).outer = false;
  const Cds cds = make_cds(m, "h");
  const auto face2 = rows_of(cds.design_topology, EntityId(kFirstFace + 2));
  REQUIRE(face2.size() == 1);
  CHECK(face2[0].role == Role::Inner);
  CHECK(rows_of(cds.design_topology, EntityId(kFirstFace + 1))[0].role == Role::Outer);
  CHECK(rows_of(cds.design_topology, EntityId(kBody))[0].role == Role::Inner);
  CHECK(check_valid(cds).empty());
}

TEST_CASE("vt/make_cds: geometric attributes of vertices, edges and faces", "[vt][unit]") {
  const Cds cds = make_cds(test::unit_cube_model(), "h");
  CHECK(entity(cds, EntityId(8)).vertex().point == kernel::Vec3{1, 1, 1});
  const EdgeGeometry& e = entity(cds, EntityId(kFirstEdge + 11)).edge();  // edge 3 -> 7
  CHECK(e.start == EntityId(4));
  CHECK(e.end == EntityId(8));
  CHECK(e.midpoint == kernel::Vec3{1, 1, 0.5});
  CHECK(e.length == 1);
  CHECK(e.polyline == std::vector<kernel::Vec3>{{1, 1, 0}, {1, 1, 1}});
  const FaceGeometry& f = entity(cds, EntityId(kFirstFace + 1)).face();  // cube0:xmax
  CHECK(f.area == 1);
  CHECK(f.centroid == kernel::Vec3{1, 0.5, 0.5});
  CHECK(kernel::surface_kind(f.surface) == "plane");
  CHECK(std::get<kernel::Plane>(f.surface).normal == kernel::Vec3{1, 0, 0});
  CHECK(f.provenance == std::vector<std::string>{"cube0:xmax"});
  REQUIRE(f.patch.points.size() == 4);
  REQUIRE(f.patch.triangles.size() == 2);
  for (const kernel::Vec3& p : f.patch.points) CHECK(p.x == 1);
  CHECK_THROWS_AS(entity(cds, EntityId(1)).edge(), ContractError);
}

TEST_CASE("vt/make_cds: the analysis topology starts as a copy of the design", "[vt][unit]") {
  const Cds cds = make_cds(test::unit_cube_model(), "h");
  CHECK_FALSE(cds.design_topology.empty());
  CHECK(cds.analysis_topology == cds.design_topology);
  CHECK(cds.vt_relation.empty());
  CHECK(cds.recipe.empty());
  CHECK(cds.collectors.empty());
  CHECK(make_cds(test::unit_cube_model(), "h") == cds);  // deterministic
}

TEST_CASE("vt/check_valid: make_cds of the unit cube is valid", "[vt][unit]") {
  const Cds cds = make_cds(test::unit_cube_model(), "h");
  const auto violations = check_valid(cds);
  INFO(joined(violations));
  CHECK(violations.empty());
  CHECK(sorted(cds) == cds);
}

TEST_CASE("vt/check_valid: catches a dangling id", "[vt][unit]") {
  Cds cds = make_cds(test::unit_cube_model(), "h");
  cds.analysis_topology[5].bounding = EntityId(999);
  const auto violations = check_valid(cds);
  INFO(joined(violations));
  CHECK(reports(violations, {"analysis_topology row 5", "missing entity 999"}));
  CHECK(violations.size() == 1);
}

TEST_CASE("vt/check_valid: catches broken invariants", "[vt][unit]") {
  Cds cds = make_cds(test::unit_cube_model(), "h");
  SECTION("duplicate id") {
    cds.entities[3].id = cds.entities[2].id;
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"entities: rows 2 and 3 have the same key id 3"}));
  }
  SECTION("duplicate name within a type and origin") {
    cds.entities[kFirstFace].name = "cube0:xmin";  // face kFirstFace + 1
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"duplicate name 'cube0:xmin'", "faces of origin design", "27", "28"}));
  }
  SECTION("a row joining the wrong types") {
    cds.design_topology.back().bounding = EntityId(1);  // body <- vertex
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"design_topology row 60", "body 34 'cube0' cannot be bounded by vertex 1"}));
  }
  SECTION("rows out of order") {
    std::swap(cds.analysis_topology[0], cds.analysis_topology[1]);
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"analysis_topology: rows 0 and 1 are out of canonical order"}));
  }
  SECTION("a bad orientation") {
    cds.design_topology[30].orientation = 0;
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"design_topology row 30", "orientation 0"}));
  }
  SECTION("an edge whose end rows contradict its attributes") {
    std::swap(cds.design_topology[0].bounding, cds.design_topology[1].bounding);
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"design_topology row 0", "has start vertex 1 in its attributes, not 2"}));
  }
  SECTION("a virtual entity in the design topology, with a wrong kind") {
    cds.entities[0].origin = Origin::Analysis;
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"vertex 1 has kind original but origin analysis"}));
    CHECK(reports(v, {"design_topology row 0", "holds only design entities"}));
  }
  SECTION("vt_relation: dangling host, parasite of a lower dimension, orphan with a host") {
    Entity parasite{next_entity_id(cds), EntityType::Face, "", Kind::Parasite, Origin::Analysis,
                    FaceGeometry{}};
    Entity orphan{EntityId(parasite.id.value() + 1), EntityType::Edge, "", Kind::Orphan,
                  Origin::Analysis, EdgeGeometry{EntityId(1), EntityId(8), {}, 1.7, {}}};
    cds.entities.push_back(parasite);
    cds.entities.push_back(orphan);
    cds.vt_relation = {{1, VtOperation::SplitBody, parasite.id, EntityId(kFirstEdge), 1},
                       {1, VtOperation::SplitBody, parasite.id, EntityId(777), 1},
                       {1, VtOperation::SplitBody, orphan.id, EntityId(kBody), 1}};
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"vt_relation row 0", "parasite face 35 cannot have host edge 9"}));
    CHECK(reports(v, {"vt_relation row 1", "missing entity 777"}));
    CHECK(reports(v, {"vt_relation row 2", "orphan edge 36 has a host"}));
  }
  SECTION("recipe and collectors") {
    cds.recipe = {{EntityId(kFirstEdge), "divisions", std::int64_t{4}},
                  {EntityId(500), "divisions", std::int64_t{4}}};
    // Property ids are unique per deck: a body's (mesh.bdf) may equal a face's (interfaces.bdf).
    cds.collectors = {{EntityId(kFirstLoop), 1, 1, 10, 10, {}},
                      {EntityId(kFirstFace), 2, 1, 4, 4, {1, 2, 3}},
                      {EntityId(kFirstFace + 1), 2, 5, 8, 4, {4, 4}},
                      {EntityId(kBody), 2, 5, 6, 3, {}}};
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"recipe row 1", "missing entity 500"}));
    CHECK(reports(v, {"collectors row 0", "loop 21 is neither a body nor a face"}));
    CHECK(reports(v, {"collectors row 2", "property id 2 also used by cell 27"}));
    CHECK(reports(v, {"collectors row 2", "not positive and strictly ascending at position 1"}));
    CHECK(reports(v, {"collectors row 3", "3 elements do not fit ids [5, 6]"}));
    CHECK_FALSE(reports(v, {"collectors row 3", "property id"}));
  }
  SECTION("bands and size") {
    cds.bands = {{EntityId(kBody), 0, 0, 1, 2}, {EntityId(kBody), 2, 1, 0.5, 0}, {EntityId(kFirstFace), 0, 0, 1, 1}};
    cds.size = -1;
    const auto v = check_valid(cds);
    INFO(joined(v));
    CHECK(reports(v, {"bands row 1", "not numbered 0, 1"}));
    CHECK(reports(v, {"bands row 1", "are not a band"}));
    CHECK(reports(v, {"bands row 1", "0 layers"}));
    CHECK(reports(v, {"bands row 2", "face 27", "is not a body"}));
    CHECK(reports(v, {"size -1"}));
  }
}

TEST_CASE("vt/cds: a regular value with canonical order and id helpers", "[vt][unit]") {
  const Cds cds = make_cds(test::unit_cube_model(), "h");
  Cds copy = cds;
  CHECK(copy == cds);
  std::get<VertexGeometry>(copy.entities[0].geometry).point.x = 0.25;
  CHECK_FALSE(copy == cds);

  Cds shuffled = cds;
  std::reverse(shuffled.entities.begin(), shuffled.entities.end());
  std::reverse(shuffled.analysis_topology.begin(), shuffled.analysis_topology.end());
  CHECK_FALSE(check_valid(shuffled).empty());
  CHECK(sorted(shuffled) == cds);

  CHECK(next_entity_id(cds) == EntityId(35));
  CHECK(next_entity_id(Cds{}) == EntityId(1));
  CHECK(has_entity(cds, EntityId(34)));
  CHECK_FALSE(has_entity(cds, EntityId(35)));
  CHECK_THROWS_AS(entity(cds, EntityId(35)), ContractError);
}

TEST_CASE("vt/cds: enum names round trip", "[vt][unit]") {
  for (int i = 0; i < 6; ++i) {
    const auto t = static_cast<EntityType>(i);
    CHECK(entity_type_from_string(to_string(t)) == t);
    const auto op = static_cast<VtOperation>(i);
    CHECK(vt_operation_from_string(to_string(op)) == op);
  }
  for (int i = 0; i < 5; ++i) {
    CHECK(kind_from_string(to_string(static_cast<Kind>(i))) == static_cast<Kind>(i));
    CHECK(role_from_string(to_string(static_cast<Role>(i))) == static_cast<Role>(i));
  }
  CHECK(origin_from_string("analysis") == Origin::Analysis);
  CHECK(to_string(VtOperation::MergeFaces) == "merge_faces");
  CHECK_FALSE(entity_type_from_string("solid").has_value());
  CHECK(dimension(EntityType::Loop) == 1);
  CHECK(dimension(EntityType::Shell) == 2);
  CHECK(dimension(EntityType::Body) == 3);
}


TEST_CASE("vt/cds: ids are never given out twice", "[vt][unit]") {
  Cds cds = make_cds(test::unit_cube_model(), "h");
  CHECK(cds.last_id == 34);
  // The explicit indices: kernel ids, and the analysis topology's copy of the design.
  CHECK(cds.entities[0].design_index == 0);
  CHECK(cds.entities[0].analysis_index == 0);
  CHECK(entity(cds, EntityId(21)).type == EntityType::Loop);
  CHECK(entity(cds, EntityId(21)).design_index == 0);
  CHECK(entity(cds, EntityId(21)).analysis_index == kNoIndex);
  CHECK(entity(cds, EntityId(34)).analysis_index == 0);  // the body
  // Removing the entity with the largest id does not free its id.
  cds.entities.pop_back();
  CHECK(next_entity_id(cds) == EntityId(35));
  CHECK(issue_entity_id(cds) == EntityId(35));
  CHECK(cds.last_id == 35);
  CHECK(next_entity_id(cds) == EntityId(36));
  // An entity above last_id breaks the invariant that the next id is new.
  Cds bad = make_cds(test::unit_cube_model(), "h");
  bad.last_id = 30;
  CHECK_THROWS_AS(next_entity_id(bad), ContractError);
}

TEST_CASE("vt/check_valid: identity violations", "[vt][unit]") {
  const Cds good = make_cds(test::unit_cube_model(), "h");
  Cds cds = good;
  SECTION("an id above last_id") {
    cds.last_id = 33;
    CHECK(reports(check_valid(cds), {"body 34", "above last_id 33"}));
  }
  SECTION("a repeated design index") {
    cds.entities[1].design_index = 0;
    CHECK(reports(check_valid(cds), {"vertex 2", "repeats design index 0"}));
  }
  SECTION("a gap in the analysis indices") {
    cds.entities[7].analysis_index = 9;  // the last vertex: indices 0..6, 9
    CHECK(reports(check_valid(cds), {"analysis indices of type vertex are not 0..7"}));
  }
  SECTION("a virtual entity with a design index") {
    Entity v{issue_entity_id(cds), EntityType::Vertex, "", Kind::Parasite, Origin::Analysis, VertexGeometry{}};
    v.design_index = 8;
    v.analysis_index = 8;
    cds.entities.push_back(v);
    CHECK(reports(check_valid(cds), {"vertex 35", "is virtual but has a design index"}));
  }
  SECTION("an analysis row naming an entity without an analysis index") {
    cds.entities[8].analysis_index = kNoIndex;  // edge 9
    CHECK(reports(check_valid(cds), {"analysis_topology: edge 9", "has no analysis index"}));
  }
  CHECK_FALSE(check_valid(cds).empty());
  CHECK(check_valid(good).empty());
}

}  // namespace vtm::vt
