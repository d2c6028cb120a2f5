// SPDX-License-Identifier: AGPL-3.0-or-later
// Design classification (paper §4.1): parts written as CSG here, changed, classified.
#include "vt/design_classification.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "kernel/build_model.h"
#include "vt/cds.h"

namespace Catch {
template <>
struct StringMaker<vtm::vt::ChangeCounts> {
  static std::string convert(const vtm::vt::ChangeCounts& c) {
    return "{original " + std::to_string(c.original) + ", modified " + std::to_string(c.modified) + ", new " +
           std::to_string(c.added) + ", deprecated " + std::to_string(c.deprecated) + "}";
  }
};
}  // namespace Catch

namespace vtm::vt {
namespace {

std::string translate(double x, double y, double z, const std::string& child) {
  return "multmatrix([[1,0,0," + std::to_string(x) + "],[0,1,0," + std::to_string(y) + "],[0,0,1," + std::to_string(z) +
         "],[0,0,0,1]]) { " + child + " }";
}
std::string cube(double x, double y, double z) {
  return "cube(size = [" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) + "]);";
}
std::string cylinder(double r, double h) {
  return "cylinder($fn = 16, $fa = 12, $fs = 2, h = " + std::to_string(h) + ", r1 = " + std::to_string(r) +
         ", r2 = " + std::to_string(r) + ");";
}
// A 60 x 30 x t plate with a hole of radius r at each x in xs (y = 15).
std::string plate(double t, std::vector<std::pair<double, double>> holes) {
  std::string s = "difference() { " + cube(60, 30, t);
  for (const auto& [x, r] : holes) s += " " + translate(x, 15, -1, cylinder(r, t + 2));
  return s + " }";
}

Cds cds_of(const std::string& csg) { return make_cds(kernel::build_model(csg, "test.csg").model, ""); }

const Entity& named(const Cds& cds, EntityType t, const std::string& name) {
  const auto it = std::find_if(cds.entities.begin(), cds.entities.end(),
                               [&](const Entity& e) { return e.type == t && e.name == name; });
  REQUIRE(it != cds.entities.end());
  return *it;
}

std::size_t count_type(const Cds& cds, EntityType t) {
  return static_cast<std::size_t>(std::count_if(cds.entities.begin(), cds.entities.end(), [t](const Entity& e) { return e.type == t; }));
}

// Prints a classification for a failing test's log.
std::string describe(const Cds& a, const Cds& b, const DesignClassification& c) {
  std::string s;
  for (const StoredEntityClass& e : c.stored) {
    const Entity& x = entity(a, e.stored);
    s += std::string(to_string(x.type)) + " " + std::to_string(x.id.value()) + " '" + x.name + "' " +
         std::string(to_string(e.change)) + (e.fresh.valid() ? " -> '" + entity(b, e.fresh).name + "'" : "") + "\n";
  }
  for (const FreshEntityClass& e : c.fresh)
    if (e.change == DesignChange::New)
      s += "new " + std::string(to_string(e.type)) + " '" + entity(b, e.fresh).name + "'\n";
  return s;
}

ChangeCounts counts(std::size_t o, std::size_t m, std::size_t n, std::size_t d) { return ChangeCounts{o, m, n, d}; }

}  // namespace

TEST_CASE("vt/design_classification: an unchanged part is all Original", "[vt][update]") {
  const Cds a = cds_of(plate(5, {{15, 4}, {45, 4}}));
  const DesignClassification c = classify_design(a, cds_of(plate(5, {{15, 4}, {45, 4}})));
  INFO(describe(a, a, c));
  CHECK(is_unchanged(c));
  CHECK(c.tolerance > 0);
  for (EntityType t : {EntityType::Vertex, EntityType::Edge, EntityType::Loop, EntityType::Face, EntityType::Shell, EntityType::Body})
    CHECK(counts_of(c, t) == counts(count_type(a, t), 0, 0, 0));
  for (const StoredEntityClass& e : c.stored) CHECK(e.fresh == e.stored);  // make_cds numbers both alike
  CHECK(c.splits.empty());
  CHECK(c.merges.empty());
  CHECK(c.open_loops.empty());
  CHECK(c.new_edges_by_face.empty());
  CHECK(c.topology_modified_bodies.empty());
}

TEST_CASE("vt/design_classification: a thicker plate moves its top, nothing new or deprecated", "[vt][update]") {
  const Cds a = cds_of(plate(5, {{15, 4}, {45, 4}}));
  const Cds b = cds_of(plate(6, {{15, 4}, {45, 4}}));
  const DesignClassification c = classify_design(a, b);
  INFO(describe(a, b, c));
  // Bottom: 4 corners and 2 hole vertices stay; the top 6 move.
  CHECK(counts_of(c, EntityType::Vertex) == counts(6, 6, 0, 0));
  // Bottom 4 edges and 2 circles stay; top 4, vertical 4 and top circles 2 move.
  CHECK(counts_of(c, EntityType::Edge) == counts(6, 10, 0, 0));
  // zmin's 3 loops and the bottom loop of each hole's side stay.
  CHECK(counts_of(c, EntityType::Loop) == counts(5, 9, 0, 0));
  CHECK(counts_of(c, EntityType::Face) == counts(1, 7, 0, 0));
  CHECK(counts_of(c, EntityType::Body) == counts(0, 1, 0, 0));
  CHECK(stored_class(c, named(a, EntityType::Face, "difference0/base/cube0:zmin").id).change == DesignChange::Original);
  CHECK(stored_class(c, named(a, EntityType::Face, "difference0/base/cube0:zmax").id).change == DesignChange::Modified);
  CHECK(c.topology_modified_bodies.empty());
  CHECK(c.open_loops.empty());
}

TEST_CASE("vt/design_classification: a wider hole modifies that hole only", "[vt][update]") {
  const Cds a = cds_of(plate(5, {{15, 4}, {45, 4}}));
  const Cds b = cds_of(plate(5, {{15, 5}, {45, 4}}));
  const DesignClassification c = classify_design(a, b);
  INFO(describe(a, b, c));
  CHECK(counts_of(c, EntityType::Vertex) == counts(10, 2, 0, 0));
  CHECK(counts_of(c, EntityType::Edge) == counts(14, 2, 0, 0));
  CHECK(counts_of(c, EntityType::Face) == counts(5, 3, 0, 0));
  const auto change = [&](const std::string& name) { return stored_class(c, named(a, EntityType::Face, name).id).change; };
  CHECK(change("difference0/cut/cylinder0:side") == DesignChange::Modified);
  CHECK(change("difference0/cut/cylinder1:side") == DesignChange::Original);
  CHECK(change("difference0/base/cube0:zmax") == DesignChange::Modified);  // its inner loop moved
  CHECK(change("difference0/base/cube0:xmin") == DesignChange::Original);
}

TEST_CASE("vt/design_classification: removing the first hole leaves the second Original", "[vt][update]") {
  const Cds a = cds_of(plate(5, {{15, 4}, {45, 4}}));
  const Cds b = cds_of(plate(5, {{45, 4}}));  // the second hole is now "cylinder0"
  const DesignClassification c = classify_design(a, b);
  INFO(describe(a, b, c));
  const auto& second = stored_class(c, named(a, EntityType::Face, "difference0/cut/cylinder1:side").id);
  CHECK(second.change == DesignChange::Original);
  CHECK(entity(b, second.fresh).name == "difference0/cut/cylinder0:side");
  CHECK(stored_class(c, named(a, EntityType::Face, "difference0/cut/cylinder0:side").id).change == DesignChange::Deprecated);
  for (const char* edge : {"difference0/base/cube0:zmax|difference0/cut/cylinder1:side",
                           "difference0/base/cube0:zmin|difference0/cut/cylinder1:side"})
    CHECK(stored_class(c, named(a, EntityType::Edge, edge).id).change == DesignChange::Original);
  for (const char* edge : {"difference0/base/cube0:zmax|difference0/cut/cylinder0:side",
                           "difference0/base/cube0:zmin|difference0/cut/cylinder0:side"})
    CHECK(stored_class(c, named(a, EntityType::Edge, edge).id).change == DesignChange::Deprecated);
  CHECK(counts_of(c, EntityType::Vertex) == counts(10, 0, 0, 2));
  CHECK(counts_of(c, EntityType::Edge) == counts(14, 0, 0, 2));
  CHECK(counts_of(c, EntityType::Loop) == counts(10, 0, 0, 4));
  CHECK(counts_of(c, EntityType::Face) == counts(5, 2, 0, 1));  // top and bottom lost a loop
  CHECK(c.topology_modified_bodies.size() == 1);
  CHECK(c.open_loops.empty());  // whole loops went, no boundary is left open
}

TEST_CASE("vt/design_classification: removing the first hole of a thicker plate keeps the second's identity", "[vt][update]") {
  // The second hole's top circle moves and takes the first hole's name: the name alone would
  // pair it with the first hole's circle; the bottom circle, matched on its geometry, ties its
  // side face to the second hole.
  const Cds a = cds_of(plate(5, {{15, 4}, {45, 4}}));
  const Cds b = cds_of(plate(6, {{45, 4}}));
  const DesignClassification c = classify_design(a, b);
  INFO(describe(a, b, c));
  const auto& second = stored_class(c, named(a, EntityType::Face, "difference0/cut/cylinder1:side").id);
  CHECK(second.change == DesignChange::Modified);
  CHECK(second.fresh == named(b, EntityType::Face, "difference0/cut/cylinder0:side").id);
  const auto& top = stored_class(c, named(a, EntityType::Edge, "difference0/base/cube0:zmax|difference0/cut/cylinder1:side").id);
  CHECK(top.change == DesignChange::Modified);
  CHECK(entity(b, top.fresh).name == "difference0/base/cube0:zmax|difference0/cut/cylinder0:side");
  CHECK(stored_class(c, named(a, EntityType::Face, "difference0/cut/cylinder0:side").id).change == DesignChange::Deprecated);
  CHECK(counts_of(c, EntityType::Edge) == counts(5, 9, 0, 2));
  CHECK(counts_of(c, EntityType::Face) == counts(0, 7, 0, 1));  // the bottom lost a loop
}

TEST_CASE("vt/design_classification: a boss that loses its hole keeps its top face", "[vt][update]") {
  const std::string boss = "union() { " + cube(60, 30, 5) + " " + translate(30, 15, 0, cylinder(6, 15)) + " }";
  const Cds a = cds_of("difference() { " + boss + " " + translate(30, 15, -1, cylinder(2, 17)) + " }");
  const Cds b = cds_of("difference() { " + boss + " }");
  const DesignClassification c = classify_design(a, b);
  INFO(describe(a, b, c));
  // The top's one live edge is the boss's outer circle: a closed edge bounds the disk alone.
  CHECK(stored_class(c, named(a, EntityType::Face, "difference0/base/cylinder0:top").id).change == DesignChange::Modified);
  CHECK(stored_class(c, named(a, EntityType::Face, "difference0/cut/cylinder0:side").id).change == DesignChange::Deprecated);
  CHECK(counts_of(c, EntityType::Face).added == 0);
  CHECK(counts_of(c, EntityType::Face).deprecated == 1);
}

TEST_CASE("vt/design_classification: a block inserted first leaves the others Original", "[vt][update]") {
  const std::string base = cube(40, 20, 5) + " " + translate(0, 0, 0, cube(5, 20, 30));
  const Cds a = cds_of("union() { " + base + " }");
  const Cds b = cds_of("union() { " + translate(100, 0, 0, cube(10, 10, 10)) + " " + base + " }");
  const DesignClassification c = classify_design(a, b);
  INFO(describe(a, b, c));
  REQUIRE(named(b, EntityType::Face, "cube2:zmax").type == EntityType::Face);  // the others were renamed
  const std::array<std::size_t, 6> added{8, 12, 6, 6, 1, 1};
  for (std::size_t t = 0; t < 6; ++t)
    CHECK(c.counts[t] == counts(count_type(a, static_cast<EntityType>(t)), 0, added[t], 0));
}

TEST_CASE("vt/design_classification: edges between faces no longer adjacent are Deprecated (Figure 7, e1)", "[vt][update]") {
  // A rib standing on a plate, then lifted off it: the rib keeps its side faces, but the edges
  // where they met the plate's top are gone, whatever their names.
  const std::string slab = cube(40, 20, 5);
  const Cds a = cds_of("union() { " + slab + " " + translate(10, 5, 0, cube(5, 10, 15)) + " }");
  const Cds b = cds_of("union() { " + slab + " " + translate(10, 5, 8, cube(5, 10, 7)) + " }");
  const DesignClassification c = classify_design(a, b);
  INFO(describe(a, b, c));
  for (const char* side : {"xmin", "xmax", "ymin", "ymax"}) {
    CHECK(stored_class(c, named(a, EntityType::Edge, std::string("cube0:zmax|cube1:") + side).id).change ==
          DesignChange::Deprecated);
    CHECK(stored_class(c, named(a, EntityType::Face, std::string("cube1:") + side).id).change == DesignChange::Modified);
  }
  CHECK(stored_class(c, named(a, EntityType::Edge, "cube1:xmin|cube1:ymin").id).change == DesignChange::Modified);
  CHECK(stored_class(c, named(a, EntityType::Face, "cube0:zmax").id).change == DesignChange::Modified);
  CHECK(counts_of(c, EntityType::Edge).deprecated == 4);
  CHECK(counts_of(c, EntityType::Edge).added == 4);   // the rib's bottom
  CHECK(counts_of(c, EntityType::Face).added == 1);
  CHECK(counts_of(c, EntityType::Body) == counts(0, 1, 1, 0));
  CHECK(c.topology_modified_bodies.size() == 1);
}

TEST_CASE("vt/design_classification: a slot across the top splits it, removing it merges (Figure 8)", "[vt][update]") {
  const Cds a = cds_of("difference() { " + cube(60, 30, 5) + " }");
  const Cds b = cds_of("difference() { " + cube(60, 30, 5) + " " + translate(25, -1, 3, cube(10, 32, 3)) + " }");
  SECTION("split") {
    const DesignClassification c = classify_design(a, b);
    INFO(describe(a, b, c));
    const EntityId top = named(a, EntityType::Face, "difference0/base/cube0:zmax").id;
    CHECK(stored_class(c, top).change == DesignChange::Modified);
    REQUIRE(c.splits.size() == 1);
    CHECK(c.splits[0].stored_face == top);
    CHECK(c.splits[0].fresh_faces == std::vector<EntityId>{named(b, EntityType::Face, "difference0/base/cube0:zmax#0").id,
                                                           named(b, EntityType::Face, "difference0/base/cube0:zmax#1").id});
    CHECK(std::count(c.splits[0].fresh_faces.begin(), c.splits[0].fresh_faces.end(), stored_class(c, top).fresh) == 1);
    // 8 corners stay; the slot brings 8 vertices, 12 edges, 3 faces and the second top piece.
    CHECK(counts_of(c, EntityType::Vertex) == counts(8, 0, 8, 0));
    CHECK(counts_of(c, EntityType::Face) == counts(3, 3, 4, 0));
    // Bottom 4, vertical 4 and the top's two x-edges stay; its y-edges are cut in two.
    CHECK(counts_of(c, EntityType::Edge) == counts(10, 2, 12, 0));
    CHECK(c.merges.empty());
  }
  SECTION("merge") {
    const DesignClassification c = classify_design(b, a);
    INFO(describe(b, a, c));
    REQUIRE(c.merges.size() == 1);
    CHECK(c.merges[0].fresh_face == named(a, EntityType::Face, "difference0/base/cube0:zmax").id);
    CHECK(c.merges[0].stored_faces == std::vector<EntityId>{named(b, EntityType::Face, "difference0/base/cube0:zmax#0").id,
                                                            named(b, EntityType::Face, "difference0/base/cube0:zmax#1").id});
    CHECK(counts_of(c, EntityType::Face) == counts(3, 3, 0, 4));
    CHECK(counts_of(c, EntityType::Vertex) == counts(8, 0, 0, 8));
    CHECK(c.splits.empty());
    CHECK_FALSE(c.open_loops.empty());  // the surviving top piece lost the slot's edge
  }
}

TEST_CASE("vt/design_classification: A -> B and B -> A mirror each other", "[vt][update]") {
  const Cds a = cds_of(plate(5, {{15, 4}, {45, 4}}));
  const Cds b = cds_of(plate(6, {{45, 3}}));
  const DesignClassification ab = classify_design(a, b), ba = classify_design(b, a);
  for (std::size_t t = 0; t < 6; ++t) {
    INFO("type " << to_string(static_cast<EntityType>(t)));
    CHECK(ab.counts[t].original == ba.counts[t].original);
    CHECK(ab.counts[t].modified == ba.counts[t].modified);
    CHECK(ab.counts[t].added == ba.counts[t].deprecated);
    CHECK(ab.counts[t].deprecated == ba.counts[t].added);
  }
  for (const StoredEntityClass& e : ab.stored)
    if (e.fresh.valid()) CHECK(stored_class(ba, e.fresh).fresh == e.stored);
}

}  // namespace vtm::vt
