// SPDX-License-Identifier: AGPL-3.0-or-later
// check_valid(const Cds&): the invariants listed in cds.h, one message per violation.
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "vt/cds.h"

namespace vtm::vt {
namespace {

std::string id_text(EntityId id) {
  return id.valid() ? std::to_string(id.value()) : std::string("<invalid>");
}

std::string key_text(const Parameter& p) { return "name '" + p.name + "'"; }
std::string key_text(const RunFile& f) { return "name '" + f.name + "'"; }
std::string key_text(const Entity& e) { return "id " + id_text(e.id); }
std::string key_text(const TopologyRow& r) {
  return "(bounded " + id_text(r.bounded) + ", position " + std::to_string(r.position) + ")";
}
std::string key_text(const VtRow& r) {
  return "(operation " + std::to_string(r.operation) + ", virtual " + id_text(r.virtual_entity) +
         ", host " + (r.host.valid() ? id_text(r.host) : std::string("none")) + ")";
}
std::string key_text(const RecipeRow& r) {
  return "(entity " + id_text(r.entity) + ", key '" + r.key + "')";
}
std::string key_text(const CollectorRow& r) { return "cell " + id_text(r.cell); }
std::string key_text(const BandRow& r) {
  return "(cell " + id_text(r.cell) + ", position " + std::to_string(r.position) + ")";
}

bool finite(const kernel::Vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}
bool finite(const std::vector<kernel::Vec3>& ps) {
  for (const kernel::Vec3& p : ps)
    if (!finite(p)) return false;
  return true;
}
bool finite(const kernel::Surface& s) {
  struct Visitor {
    bool operator()(const kernel::Plane& p) const { return finite(p.origin) && finite(p.normal); }
    bool operator()(const kernel::Cylinder& c) const {
      return finite(c.origin) && finite(c.axis) && std::isfinite(c.radius);
    }
    bool operator()(const kernel::Cone& c) const {
      return finite(c.apex) && finite(c.axis) && std::isfinite(c.half_angle);
    }
    bool operator()(const kernel::Sphere& s) const {
      return finite(s.center) && std::isfinite(s.radius);
    }
    bool operator()(const kernel::Torus& t) const {
      return finite(t.center) && finite(t.axis) && std::isfinite(t.major_radius) &&
             std::isfinite(t.minor_radius);
    }
    bool operator()(const kernel::FreeForm&) const { return true; }
  };
  return std::visit(Visitor{}, s);
}

// The type of the cells that bound a cell of type t in a topology relation (cds.h table).
std::optional<EntityType> bounding_type(EntityType t) {
  switch (t) {
    case EntityType::Edge: return EntityType::Vertex;
    case EntityType::Loop: return EntityType::Edge;
    case EntityType::Face: return EntityType::Loop;
    case EntityType::Shell: return EntityType::Face;
    case EntityType::Body: return EntityType::Shell;
    case EntityType::Vertex: break;
  }
  return std::nullopt;
}

// The geometry alternative each type must carry (index into Geometry).
std::size_t geometry_index(EntityType t) {
  switch (t) {
    case EntityType::Vertex: return 1;
    case EntityType::Edge: return 2;
    case EntityType::Face: return 3;
    default: return 0;
  }
}

class Checker {
 public:
  explicit Checker(const Cds& cds) : cds_(cds) {
    for (std::size_t i = 0; i < cds.entities.size(); ++i)
      index_.emplace(cds.entities[i].id.value(), i);  // keeps the first of duplicates
  }

  std::vector<std::string> run() {
    if (cds_.schema_version != kSchemaVersion)
      fail("schema_version is " + std::to_string(cds_.schema_version) + ", expected " +
           std::to_string(kSchemaVersion));
    check_order(cds_.parameters, "parameters");
    for (const Parameter& p : cds_.parameters)
      if (p.name.empty()) fail("parameters: a parameter has an empty name");
    check_order(cds_.files, "files");
    for (std::size_t i = 0; i < cds_.files.size(); ++i)
      if (cds_.files[i].name.empty() || cds_.files[i].name.find(' ') != std::string::npos ||
          (i > 0 && cds_.files[i - 1].name == cds_.files[i].name))
        fail("files: the name '" + cds_.files[i].name + "' is empty, has a blank or is repeated");
    for (std::size_t i = 0; i < cds_.reasoners.size(); ++i)
      if (cds_.reasoners[i].empty()) fail("reasoners: entry " + std::to_string(i) + " is empty");
    check_entities();
    check_identity();
    check_topology(cds_.design_topology, "design_topology", true);
    check_topology(cds_.analysis_topology, "analysis_topology", false);
    check_design_coverage();
    check_vt_relation();
    check_recipe();
    check_collectors();
    check_bands();
    if (!std::isfinite(cds_.size) || cds_.size < 0) fail("size " + std::to_string(cds_.size) + " is not a size");
    return std::move(out_);
  }

 private:
  void fail(std::string message) { out_.push_back("check_valid: " + std::move(message)); }

  const Entity* find(EntityId id) const {
    const auto it = index_.find(id.value());
    return it == index_.end() ? nullptr : &cds_.entities[it->second];
  }

  std::string describe(const Entity& e) const {
    std::string s = std::string(to_string(e.type)) + " " + id_text(e.id);
    return e.name.empty() ? s : s + " '" + e.name + "'";
  }

  // Strictly increasing canonical keys: no duplicates and nothing out of order.
  template <class Row>
  void check_order(const std::vector<Row>& rows, const std::string& relation) {
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (canonical_less(rows[i - 1], rows[i])) continue;
      const bool duplicate = !canonical_less(rows[i], rows[i - 1]);
      fail(relation + ": rows " + std::to_string(i - 1) + " and " + std::to_string(i) +
           (duplicate ? " have the same key " : " are out of canonical order at ") +
           key_text(rows[i]));
    }
  }

  // A reference from `where` to an entity: it must exist; returns it or nullptr.
  const Entity* require(EntityId id, const std::string& where) {
    const Entity* e = find(id);
    if (!e) fail(where + ": refers to missing entity " + id_text(id));
    return e;
  }

  void check_entities() {
    check_order(cds_.entities, "entities");
    std::map<std::tuple<EntityType, Origin, std::string>, EntityId> names;
    for (const Entity& e : cds_.entities) {
      if (!e.id.valid()) fail("entities: " + describe(e) + " has the invalid id");
      if ((e.origin == Origin::Design) != (e.kind == Kind::Original))
        fail("entities: " + describe(e) + " has kind " + std::string(to_string(e.kind)) +
             " but origin " + std::string(to_string(e.origin)));
      if (!e.name.empty()) {
        const auto [it, fresh] = names.emplace(std::tuple(e.type, e.origin, e.name), e.id);
        if (!fresh)
          fail("entities: duplicate name '" + e.name + "' among " +
               std::string(to_string(e.type)) + "s of origin " +
               std::string(to_string(e.origin)) + ": entities " + id_text(it->second) +
               " and " + id_text(e.id));
      }
      check_geometry(e);
    }
  }

  // Ids at most last_id; per type, design indices of the design entities and analysis indices
  // of the analysis entities exactly 0..n-1; an analysis topology row names only entities with
  // an analysis index (loops and shells excepted).
  void check_identity() {
    std::map<EntityType, std::set<std::uint32_t>> design, analysis;
    for (const Entity& e : cds_.entities) {
      if (e.id.valid() && e.id.value() > cds_.last_id)
        fail("entities: " + describe(e) + " has an id above last_id " + std::to_string(cds_.last_id));
      const bool has_design = e.design_index != kNoIndex;
      if ((e.origin == Origin::Design) != has_design)
        fail("entities: " + describe(e) + (has_design ? " is virtual but has" : " is a design entity without") +
             " a design index");
      if (has_design && !design[e.type].insert(e.design_index).second)
        fail("entities: " + describe(e) + " repeats design index " + std::to_string(e.design_index));
      const bool indexed_type = e.type != EntityType::Loop && e.type != EntityType::Shell;
      if (e.analysis_index == kNoIndex) continue;
      if (!indexed_type)
        fail("entities: " + describe(e) + " has an analysis index, but loops and shells have none");
      else if (!analysis[e.type].insert(e.analysis_index).second)
        fail("entities: " + describe(e) + " repeats analysis index " + std::to_string(e.analysis_index));
    }
    for (const auto& [type, indices] : design)
      if (!indices.empty() && *indices.rbegin() + 1 != indices.size())
        fail("entities: the design indices of type " + std::string(to_string(type)) + " are not 0.." +
             std::to_string(indices.size() - 1));
    for (const auto& [type, indices] : analysis)
      if (!indices.empty() && *indices.rbegin() + 1 != indices.size())
        fail("entities: the analysis indices of type " + std::string(to_string(type)) + " are not 0.." +
             std::to_string(indices.size() - 1));
    for (const TopologyRow& r : cds_.analysis_topology)
      for (EntityId id : {r.bounded, r.bounding})
        if (const Entity* e = find(id); e && e->type != EntityType::Loop && e->type != EntityType::Shell &&
                                        e->analysis_index == kNoIndex)
          fail("analysis_topology: " + describe(*e) + " has no analysis index");
  }

  void check_geometry(const Entity& e) {
    if (e.geometry.index() != geometry_index(e.type)) {
      fail("entities: " + describe(e) + " carries geometry that does not fit its type");
      return;
    }
    if (const auto* v = std::get_if<VertexGeometry>(&e.geometry); v && !finite(v->point))
      fail("entities: " + describe(e) + " has a non-finite point");
    if (const auto* g = std::get_if<EdgeGeometry>(&e.geometry)) check_edge(e, *g);
    if (const auto* g = std::get_if<FaceGeometry>(&e.geometry)) check_face(e, *g);
  }

  void check_edge(const Entity& e, const EdgeGeometry& g) {
    if (!finite(g.midpoint) || !std::isfinite(g.length) || !finite(g.polyline))
      fail("entities: " + describe(e) + " has non-finite geometry");
    else if (g.length < 0)
      fail("entities: " + describe(e) + " has negative length " + std::to_string(g.length));
    for (EntityId end : {g.start, g.end}) {
      const Entity* v = require(end, "entities: " + describe(e) + " end vertex");
      if (v && v->type != EntityType::Vertex)
        fail("entities: " + describe(e) + " ends at " + describe(*v) + ", not a vertex");
      if (v && e.origin == Origin::Design && v->origin != Origin::Design)
        fail("entities: design " + describe(e) + " ends at analysis " + describe(*v));
    }
  }

  void check_face(const Entity& e, const FaceGeometry& g) {
    if (!std::isfinite(g.area) || !finite(g.centroid) || !finite(g.surface) ||
        !finite(g.patch.points))
      fail("entities: " + describe(e) + " has non-finite geometry");
    else if (g.area < 0)
      fail("entities: " + describe(e) + " has negative area " + std::to_string(g.area));
    for (std::size_t t = 0; t < g.patch.triangles.size(); ++t)
      for (std::uint32_t p : g.patch.triangles[t])
        if (p >= g.patch.points.size())
          fail("entities: " + describe(e) + " patch triangle " + std::to_string(t) +
               " refers to point " + std::to_string(p) + " of " +
               std::to_string(g.patch.points.size()));
  }

  void check_topology(const std::vector<TopologyRow>& rows, const std::string& relation,
                      bool design_only) {
    check_order(rows, relation);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const TopologyRow& r = rows[i];
      const std::string where = relation + " row " + std::to_string(i) + " " + key_text(r);
      // Positions of one bounded entity run 0, 1, 2, ... in canonical order.
      const bool continues = i > 0 && rows[i - 1].bounded == r.bounded;
      const std::uint32_t expected = continues ? rows[i - 1].position + 1 : 0;
      if (r.position != expected)
        fail(where + ": position " + std::to_string(r.position) + ", expected " +
             std::to_string(expected));
      if (r.orientation != 1 && r.orientation != -1)
        fail(where + ": orientation " + std::to_string(r.orientation) + " is not +1 or -1");
      const Entity* bounded = require(r.bounded, where);
      const Entity* bounding = require(r.bounding, where);
      if (!bounded || !bounding) continue;
      if (design_only && (bounded->origin != Origin::Design || bounding->origin != Origin::Design))
        fail(where + ": joins " + describe(*bounded) + " and " + describe(*bounding) +
             ", but the design topology holds only design entities");
      check_row_types(r, *bounded, *bounding, where);
    }
  }

  void check_row_types(const TopologyRow& r, const Entity& bounded, const Entity& bounding,
                       const std::string& where) {
    const auto expected = bounding_type(bounded.type);
    if (!expected || *expected != bounding.type) {
      fail(where + ": " + describe(bounded) + " cannot be bounded by " + describe(bounding));
      return;
    }
    Role role = Role::None;
    if (bounded.type == EntityType::Edge) {
      role = r.position == 0 ? Role::Start : Role::End;
      const auto* g = std::get_if<EdgeGeometry>(&bounded.geometry);  // checked with the entity
      const EntityId end = !g ? bounding.id : (r.position == 0 ? g->start : g->end);
      if (r.position <= 1 && end != bounding.id)
        fail(where + ": " + describe(bounded) + " has " + std::string(to_string(role)) +
             " vertex " + id_text(end) + " in its attributes, not " + id_text(bounding.id));
      if (r.position > 1) fail(where + ": " + describe(bounded) + " has more than two ends");
      if (r.orientation != (r.position == 0 ? -1 : +1))
        fail(where + ": the start of an edge has orientation -1, its end +1");
    }
    const bool outer_inner = bounded.type == EntityType::Face || bounded.type == EntityType::Body;
    const bool role_ok = outer_inner ? (r.role == Role::Outer || r.role == Role::Inner)
                                     : r.role == role;
    if (!role_ok)
      fail(where + ": role " + std::string(to_string(r.role)) + " does not fit " +
           describe(bounded) + " <- " + describe(bounding));
  }

  // Every design entity takes part in the design topology, and every edge has both ends.
  void check_design_coverage() {
    std::set<std::uint32_t> seen;
    std::map<std::uint32_t, int> ends;
    for (const TopologyRow& r : cds_.design_topology) {
      seen.insert(r.bounded.value());
      seen.insert(r.bounding.value());
      ++ends[r.bounded.value()];
    }
    for (const Entity& e : cds_.entities) {
      if (e.origin != Origin::Design) continue;
      if (!seen.count(e.id.value()))
        fail("design_topology: " + describe(e) + " does not appear in it");
      else if (e.type == EntityType::Edge && ends[e.id.value()] != 2)
        fail("design_topology: " + describe(e) + " has " + std::to_string(ends[e.id.value()]) +
             " end rows, expected 2");
    }
  }

  void check_vt_relation() {
    check_order(cds_.vt_relation, "vt_relation");
    std::map<std::uint32_t, VtOperation> kinds;
    for (std::size_t i = 0; i < cds_.vt_relation.size(); ++i) {
      const VtRow& r = cds_.vt_relation[i];
      const std::string where = "vt_relation row " + std::to_string(i) + " " + key_text(r);
      const auto [it, fresh] = kinds.emplace(r.operation, r.kind);
      if (!fresh && it->second != r.kind)
        fail(where + ": operation is " + std::string(to_string(r.kind)) + " here but " +
             std::string(to_string(it->second)) + " in an earlier row");
      if (r.orientation != 1 && r.orientation != -1)
        fail(where + ": orientation " + std::to_string(r.orientation) + " is not +1 or -1");
      const Entity* v = require(r.virtual_entity, where);
      const Entity* host = r.host.valid() ? require(r.host, where) : nullptr;
      if (v) check_vt_kinds(*v, host, r.host.valid(), where);
    }
  }

  void check_vt_kinds(const Entity& v, const Entity* host, bool has_host,
                      const std::string& where) {
    if (v.origin != Origin::Analysis) {
      fail(where + ": virtual " + describe(v) + " is not an analysis entity");
      return;
    }
    if ((v.kind == Kind::Orphan) == has_host)
      fail(where + ": " + std::string(to_string(v.kind)) + " " + describe(v) +
           (has_host ? " has a host" : " has no host"));
    if (!host) return;
    const bool ok = v.kind == Kind::Parasite ? dimension(host->type) > dimension(v.type)
                                             : host->type == v.type;
    if (!ok)
      fail(where + ": " + std::string(to_string(v.kind)) + " " + describe(v) +
           " cannot have host " + describe(*host));
  }

  void check_recipe() {
    check_order(cds_.recipe, "recipe");
    for (std::size_t i = 0; i < cds_.recipe.size(); ++i) {
      const RecipeRow& r = cds_.recipe[i];
      const std::string where = "recipe row " + std::to_string(i) + " " + key_text(r);
      require(r.entity, where);
      if (r.key.empty()) fail(where + ": empty key");
      if (const double* d = std::get_if<double>(&r.value); d && !std::isfinite(*d))
        fail(where + ": non-finite value");
    }
  }

  void check_collectors() {
    check_order(cds_.collectors, "collectors");
    std::map<std::pair<EntityType, std::uint32_t>, EntityId> properties;  // per deck: bodies, faces
    for (std::size_t i = 0; i < cds_.collectors.size(); ++i) {
      const CollectorRow& r = cds_.collectors[i];
      const std::string where = "collectors row " + std::to_string(i) + " " + key_text(r);
      const Entity* cell = require(r.cell, where);
      if (cell && cell->type != EntityType::Body && cell->type != EntityType::Face)
        fail(where + ": " + describe(*cell) + " is neither a body nor a face");
      if (!cell) continue;
      const auto [it, fresh] = properties.emplace(std::pair(cell->type, r.property_id), r.cell);
      if (!fresh)
        fail(where + ": property id " + std::to_string(r.property_id) + " also used by cell " +
             id_text(it->second));
      for (std::size_t k = 0; k < r.nodes.size(); ++k)
        if (r.nodes[k] == 0 || (k > 0 && r.nodes[k - 1] >= r.nodes[k])) {
          fail(where + ": its node ids are not positive and strictly ascending at position " + std::to_string(k));
          break;
        }
      const bool empty_ok = r.first_element == 0 && r.last_element == 0;
      const bool range_ok = r.element_count == 0
                                ? empty_ok
                                : r.first_element <= r.last_element &&
                                      r.element_count - 1 <= r.last_element - r.first_element;
      if (!range_ok)
        fail(where + ": " + std::to_string(r.element_count) + " elements do not fit ids [" +
             std::to_string(r.first_element) + ", " + std::to_string(r.last_element) + "]");
    }
  }

  void check_bands() {
    check_order(cds_.bands, "bands");
    for (std::size_t i = 0; i < cds_.bands.size(); ++i) {
      const BandRow& r = cds_.bands[i];
      const std::string where = "bands row " + std::to_string(i) + " " + key_text(r);
      const bool continues = i > 0 && cds_.bands[i - 1].cell == r.cell;
      if (r.position != (continues ? cds_.bands[i - 1].position + 1 : 0))
        fail(where + ": the bands of a cell are not numbered 0, 1, ...");
      if (const Entity* cell = require(r.cell, where); cell && cell->type != EntityType::Body)
        fail(where + ": " + describe(*cell) + " is not a body");
      if (!std::isfinite(r.from) || !std::isfinite(r.to) || !(r.from < r.to))
        fail(where + ": heights " + std::to_string(r.from) + " .. " + std::to_string(r.to) + " are not a band");
      if (r.layers < 1) fail(where + ": " + std::to_string(r.layers) + " layers");
    }
  }

  const Cds& cds_;
  std::map<std::uint32_t, std::size_t> index_;  // entity id -> row
  std::vector<std::string> out_;
};

}  // namespace

std::vector<std::string> check_valid(const Cds& cds) { return Checker(cds).run(); }

}  // namespace vtm::vt
