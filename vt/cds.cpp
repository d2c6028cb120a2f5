// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vt/cds.h"

#include <algorithm>
#include <limits>
#include <tuple>

#include "kernel/error.h"

namespace vtm::vt {
namespace {

constexpr std::array<std::string_view, 6> kTypeNames{"vertex", "edge", "loop",
                                                     "face",   "shell", "body"};
constexpr std::array<std::string_view, 5> kKindNames{"original", "parasite", "subset",
                                                     "superset", "orphan"};
constexpr std::array<std::string_view, 2> kOriginNames{"design", "analysis"};
constexpr std::array<std::string_view, 5> kRoleNames{"none", "outer", "inner", "start", "end"};
constexpr std::array<std::string_view, 6> kOperationNames{
    "split_edge", "split_face", "split_body", "merge_edges", "merge_faces", "merge_bodies"};

template <class E, std::size_t N>
std::string_view name_of(const std::array<std::string_view, N>& names, E e) {
  const auto i = static_cast<std::size_t>(e);
  VTM_REQUIRE(i < N, "to_string: enum value " + std::to_string(i) + " out of range");
  return names[i];
}

template <class E, std::size_t N>
std::optional<E> parse(const std::array<std::string_view, N>& names, std::string_view s) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == s) return static_cast<E>(i);
  return std::nullopt;
}

// Entity id = offset of the kernel entity's type + its kernel index (see cds.h).
struct Offsets {
  std::uint32_t vertex, edge, loop, face, shell, body;
};

Offsets offsets_of(const kernel::Model& m) {
  const std::size_t total = 1 + m.num_vertices() + m.num_edges() + m.num_loops() +
                            m.num_faces() + m.num_shells() + m.num_bodies();
  VTM_REQUIRE(total < std::numeric_limits<std::uint32_t>::max(),
              "make_cds: too many entities (" + std::to_string(total) + ")");
  Offsets o{};
  o.vertex = 1;
  o.edge = o.vertex + static_cast<std::uint32_t>(m.num_vertices());
  o.loop = o.edge + static_cast<std::uint32_t>(m.num_edges());
  o.face = o.loop + static_cast<std::uint32_t>(m.num_loops());
  o.shell = o.face + static_cast<std::uint32_t>(m.num_faces());
  o.body = o.shell + static_cast<std::uint32_t>(m.num_shells());
  return o;
}

template <class IdT>
EntityId to_entity(std::uint32_t offset, std::size_t count, IdT id, const char* what) {
  VTM_REQUIRE(id.valid() && id.value() < count,
              std::string("make_cds: reference to a missing ") + what + " id " +
                  std::to_string(id.value()));
  return EntityId(offset + id.value());
}

int orientation_of(kernel::Sense s) { return s == kernel::Sense::Forward ? +1 : -1; }

Patch face_patch(const kernel::Model& m, const kernel::Face& f) {
  std::vector<std::uint32_t> used;  // global point indices, ascending: the local numbering
  for (std::uint32_t t : f.triangles) {
    VTM_REQUIRE(t < m.triangles().size(),
                "make_cds: face '" + f.name + "' lists missing triangle " + std::to_string(t));
    for (std::uint32_t p : m.triangles()[t].v) {
      VTM_REQUIRE(p < m.points().size(), "make_cds: triangle " + std::to_string(t) +
                                             " refers to missing point " + std::to_string(p));
      used.push_back(p);
    }
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  Patch patch;
  for (std::uint32_t p : used) patch.points.push_back(m.points()[p]);
  const auto local = [&](std::uint32_t p) {
    return static_cast<std::uint32_t>(std::lower_bound(used.begin(), used.end(), p) - used.begin());
  };
  for (std::uint32_t t : f.triangles) {
    const auto& v = m.triangles()[t].v;
    patch.triangles.push_back({local(v[0]), local(v[1]), local(v[2])});
  }
  return patch;
}

// A first design's entity: its kernel index is its design index and, for the types the
// analysis topology holds, its analysis index (AnalysisTopology::from_design keeps the order).
Entity design_entity(EntityId id, EntityType type, std::uint32_t index, std::string name, Geometry geometry) {
  const bool analysed = type != EntityType::Loop && type != EntityType::Shell;
  return Entity{id, type, std::move(name), Kind::Original, Origin::Design, std::move(geometry), index,
                analysed ? index : kNoIndex};
}

std::vector<Entity> design_entities(const kernel::Model& m, const Offsets& o) {
  std::vector<Entity> out;
  for (kernel::VertexId v : m.vertices())
    out.push_back(design_entity(EntityId(o.vertex + v.value()), EntityType::Vertex, v.value(), "",
                                VertexGeometry{m.vertex(v).point}));
  for (kernel::EdgeId e : m.edges()) {
    const kernel::Edge& edge = m.edge(e);
    EdgeGeometry g{to_entity(o.vertex, m.num_vertices(), edge.start, "vertex"),
                   to_entity(o.vertex, m.num_vertices(), edge.end, "vertex"), edge.midpoint,
                   edge.length, edge.polyline};
    out.push_back(design_entity(EntityId(o.edge + e.value()), EntityType::Edge, e.value(), edge.name, g));
  }
  for (kernel::LoopId l : m.loops())
    out.push_back(design_entity(EntityId(o.loop + l.value()), EntityType::Loop, l.value(), "", {}));
  for (kernel::FaceId f : m.faces()) {
    const kernel::Face& face = m.face(f);
    FaceGeometry g{face.area, face.centroid, face.surface, face.provenance, face_patch(m, face)};
    out.push_back(design_entity(EntityId(o.face + f.value()), EntityType::Face, f.value(), face.name, g));
  }
  for (kernel::ShellId s : m.shells())
    out.push_back(design_entity(EntityId(o.shell + s.value()), EntityType::Shell, s.value(), "", {}));
  for (kernel::BodyId b : m.bodies())
    out.push_back(
        design_entity(EntityId(o.body + b.value()), EntityType::Body, b.value(), m.body(b).name, {}));
  return out;
}

// Rows for edges (<- vertices) and loops (<- edges).
std::vector<TopologyRow> edge_and_loop_rows(const kernel::Model& m, const Offsets& o) {
  std::vector<TopologyRow> rows;
  for (kernel::EdgeId e : m.edges()) {
    const EntityId id(o.edge + e.value());
    const kernel::Edge& edge = m.edge(e);
    rows.push_back({id, to_entity(o.vertex, m.num_vertices(), edge.start, "vertex"), -1,
                    Role::Start, 0});
    rows.push_back(
        {id, to_entity(o.vertex, m.num_vertices(), edge.end, "vertex"), +1, Role::End, 1});
  }
  for (kernel::LoopId l : m.loops()) {
    const auto& edges = m.loop(l).edges;
    for (std::uint32_t i = 0; i < edges.size(); ++i)
      rows.push_back({EntityId(o.loop + l.value()),
                      to_entity(o.edge, m.num_edges(), edges[i].edge, "edge"),
                      orientation_of(edges[i].sense), Role::None, i});
  }
  return rows;
}

// Rows for faces (<- loops), shells (<- faces) and bodies (<- shells).
std::vector<TopologyRow> face_shell_body_rows(const kernel::Model& m, const Offsets& o) {
  std::vector<TopologyRow> rows;
  for (kernel::FaceId f : m.faces()) {
    const auto& loops = m.face(f).loops;
    for (std::uint32_t i = 0; i < loops.size(); ++i)
      rows.push_back({EntityId(o.face + f.value()),
                      to_entity(o.loop, m.num_loops(), loops[i], "loop"), +1,
                      m.loop(loops[i]).outer ? Role::Outer : Role::Inner, i});
  }
  for (kernel::ShellId s : m.shells()) {
    const auto& faces = m.shell(s).faces;
    for (std::uint32_t i = 0; i < faces.size(); ++i)
      rows.push_back({EntityId(o.shell + s.value()),
                      to_entity(o.face, m.num_faces(), faces[i].face, "face"),
                      orientation_of(faces[i].sense), Role::None, i});
  }
  for (kernel::BodyId b : m.bodies()) {
    const auto& shells = m.body(b).shells;
    for (std::uint32_t i = 0; i < shells.size(); ++i)
      rows.push_back({EntityId(o.body + b.value()),
                      to_entity(o.shell, m.num_shells(), shells[i], "shell"), +1,
                      m.shell(shells[i]).outer ? Role::Outer : Role::Inner, i});
  }
  return rows;
}

template <class Row>
void sort_canonical(std::vector<Row>& rows) {
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Row& a, const Row& b) { return canonical_less(a, b); });
}

}  // namespace

int dimension(EntityType t) {
  switch (t) {
    case EntityType::Vertex: return 0;
    case EntityType::Edge:
    case EntityType::Loop: return 1;
    case EntityType::Face:
    case EntityType::Shell: return 2;
    case EntityType::Body: return 3;
  }
  VTM_REQUIRE(false, "dimension: entity type out of range");
  return -1;
}

std::string_view to_string(EntityType t) { return name_of(kTypeNames, t); }
std::string_view to_string(Kind k) { return name_of(kKindNames, k); }
std::string_view to_string(Origin o) { return name_of(kOriginNames, o); }
std::string_view to_string(Role r) { return name_of(kRoleNames, r); }
std::string_view to_string(VtOperation op) { return name_of(kOperationNames, op); }
std::optional<EntityType> entity_type_from_string(std::string_view s) {
  return parse<EntityType>(kTypeNames, s);
}
std::optional<Kind> kind_from_string(std::string_view s) { return parse<Kind>(kKindNames, s); }
std::optional<Origin> origin_from_string(std::string_view s) {
  return parse<Origin>(kOriginNames, s);
}
std::optional<Role> role_from_string(std::string_view s) { return parse<Role>(kRoleNames, s); }
std::optional<VtOperation> vt_operation_from_string(std::string_view s) {
  return parse<VtOperation>(kOperationNames, s);
}

const VertexGeometry& Entity::vertex() const {
  VTM_REQUIRE(std::holds_alternative<VertexGeometry>(geometry),
              "Entity::vertex: entity " + std::to_string(id.value()) + " is a " +
                  std::string(to_string(type)) + " without vertex attributes");
  return std::get<VertexGeometry>(geometry);
}
const EdgeGeometry& Entity::edge() const {
  VTM_REQUIRE(std::holds_alternative<EdgeGeometry>(geometry),
              "Entity::edge: entity " + std::to_string(id.value()) + " is a " +
                  std::string(to_string(type)) + " without edge attributes");
  return std::get<EdgeGeometry>(geometry);
}
const FaceGeometry& Entity::face() const {
  VTM_REQUIRE(std::holds_alternative<FaceGeometry>(geometry),
              "Entity::face: entity " + std::to_string(id.value()) + " is a " +
                  std::string(to_string(type)) + " without face attributes");
  return std::get<FaceGeometry>(geometry);
}

Cds make_cds(const kernel::Model& model, std::string source_hash) {
  const Offsets o = offsets_of(model);
  Cds cds;
  cds.source_hash = std::move(source_hash);
  cds.entities = design_entities(model, o);
  cds.last_id = cds.entities.empty() ? 0 : cds.entities.back().id.value();
  cds.design_topology = edge_and_loop_rows(model, o);
  const std::vector<TopologyRow> upper = face_shell_body_rows(model, o);
  cds.design_topology.insert(cds.design_topology.end(), upper.begin(), upper.end());
  sort_canonical(cds.design_topology);
  // §3.1: the design topology "is duplicated in an analysis topology relation".
  cds.analysis_topology = cds.design_topology;
  return cds;
}

bool canonical_less(const Parameter& a, const Parameter& b) { return a.name < b.name; }
bool canonical_less(const Entity& a, const Entity& b) { return a.id < b.id; }
bool canonical_less(const TopologyRow& a, const TopologyRow& b) {
  return std::tie(a.bounded, a.position) < std::tie(b.bounded, b.position);
}
bool canonical_less(const VtRow& a, const VtRow& b) {
  // The invalid id (no host) is the largest value, so orphans come last.
  return std::tie(a.operation, a.virtual_entity, a.host) <
         std::tie(b.operation, b.virtual_entity, b.host);
}
bool canonical_less(const RecipeRow& a, const RecipeRow& b) {
  return std::tie(a.entity, a.key) < std::tie(b.entity, b.key);
}
bool canonical_less(const CollectorRow& a, const CollectorRow& b) { return a.cell < b.cell; }
bool canonical_less(const BandRow& a, const BandRow& b) {
  return std::tie(a.cell, a.position) < std::tie(b.cell, b.position);
}
bool canonical_less(const RunFile& a, const RunFile& b) { return a.name < b.name; }

Cds sorted(Cds cds) {
  sort_canonical(cds.parameters);
  sort_canonical(cds.entities);
  sort_canonical(cds.design_topology);
  sort_canonical(cds.analysis_topology);
  sort_canonical(cds.vt_relation);
  sort_canonical(cds.recipe);
  sort_canonical(cds.collectors);
  sort_canonical(cds.bands);
  sort_canonical(cds.files);
  return cds;
}

bool has_entity(const Cds& cds, EntityId id) {
  const auto it = std::lower_bound(cds.entities.begin(), cds.entities.end(), id,
                                   [](const Entity& e, EntityId x) { return e.id < x; });
  return it != cds.entities.end() && it->id == id;
}

const Entity& entity(const Cds& cds, EntityId id) {
  const auto it = std::lower_bound(cds.entities.begin(), cds.entities.end(), id,
                                   [](const Entity& e, EntityId x) { return e.id < x; });
  VTM_REQUIRE(it != cds.entities.end() && it->id == id,
              "entity: no entity " + std::to_string(id.value()) + " in the CDS");
  return *it;
}

EntityId next_entity_id(const Cds& cds) {
  for (const Entity& e : cds.entities)
    VTM_REQUIRE(!e.id.valid() || e.id.value() <= cds.last_id,
                "next_entity_id: entity " + std::to_string(e.id.value()) + " lies above last_id " +
                    std::to_string(cds.last_id));
  VTM_REQUIRE(cds.last_id + 1 < std::numeric_limits<std::uint32_t>::max(), "next_entity_id: ids exhausted");
  return EntityId(cds.last_id + 1);
}

EntityId issue_entity_id(Cds& cds) {
  const EntityId id = next_entity_id(cds);
  cds.last_id = id.value();
  return id;
}

}  // namespace vtm::vt
