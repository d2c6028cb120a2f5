// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vt/analysis_cds.h"

#include <algorithm>
#include <map>
#include <set>

#include "kernel/error.h"
#include "vt/translator.h"

namespace vtm::vt {
namespace {

using kernel::Sense;

constexpr std::array<EntityType, 4> kByDim{EntityType::Vertex, EntityType::Edge, EntityType::Face, EntityType::Body};

/// Design entity ids by (type, design index): the current design's kernel ids.
class DesignIds {
 public:
  explicit DesignIds(const Cds& cds) {
    for (const Entity& e : cds.entities)
      if (e.origin == Origin::Design) ids_[{e.type, e.design_index}] = e.id;
  }
  /// Pre: the design holds that entity (else ContractError).
  EntityId operator()(EntityType t, std::uint32_t index) const {
    const auto it = ids_.find({t, index});
    VTM_REQUIRE(it != ids_.end(), "store_analysis: the CDS has no design " + std::string(to_string(t)) + " " +
                                      std::to_string(index) + ": it was not made from this design");
    return it->second;
  }

 private:
  std::map<std::pair<EntityType, std::uint32_t>, EntityId> ids_;
};

/// The first VT row of each virtual entity, in canonical (operation) order: the operation and
/// host that made it, its stable key across stores.
std::map<EntityId, const VtRow*> making_rows(const Cds& cds) {
  std::map<EntityId, const VtRow*> out;
  for (const VtRow& r : cds.vt_relation) out.try_emplace(r.virtual_entity, &r);
  return out;
}

int orient(Sense s) { return s == Sense::Forward ? +1 : -1; }

Entity virtual_entity(EntityId id, EntityType type, Kind kind, std::uint32_t analysis_index, Geometry g) {
  return Entity{id, type, "", kind, Origin::Analysis, std::move(g), kNoIndex, analysis_index};
}

// The ids of t's entities: the CDS's entity at the same analysis index where there is one
// (t continues the stored topology: same kind, made by the same operation on the same host),
// else a new virtual entity with a new id. Vertices first, then edges, faces, bodies.
AnalysisIds assign_ids(Cds& cds, const AnalysisTopology& t, const AnalysisTopology::Parts& parts) {
  const AnalysisIds stored(cds);
  const std::array<std::size_t, 4> sizes{parts.vertices.size(), parts.edges.size(), parts.faces.size(),
                                         parts.bodies.size()};
  auto kind_of = [&](int dim, std::uint32_t k) {
    return dim == 0 ? parts.vertices[k].kind : dim == 1 ? parts.edges[k].kind : dim == 2 ? parts.faces[k].kind : parts.bodies[k].kind;
  };
  // Check first, so that a refusal leaves the CDS as it was.
  const auto made_by = making_rows(cds);
  std::map<std::pair<int, std::uint32_t>, const VtRecord*> first_record;
  for (const VtRecord& r : t.history()) first_record.try_emplace({r.virtual_dim, r.virtual_id}, &r);
  for (int dim = 0; dim < 4; ++dim) {
    VTM_REQUIRE(stored.count(dim) <= sizes[dim], "store_analysis: the CDS holds more analysis entities of type " +
                                                     std::string(to_string(kByDim[dim])) + " than the topology");
    for (std::uint32_t k = 0; k < stored.count(dim); ++k) {
      const Entity& e = entity(cds, stored(dim, k));
      if (e.origin != Origin::Analysis) continue;
      const auto row = made_by.find(e.id);
      const auto rec = first_record.find({dim, k});
      bool same = kind_of(dim, k) == e.kind && row != made_by.end() && rec != first_record.end() &&
                  row->second->operation == rec->second->operation && row->second->kind == rec->second->kind;
      if (same) {
        const Host& h = rec->second->host;
        const bool stored_host = h.dim >= 0 && h.id < stored.count(h.dim);
        same = h.dim < 0 ? !row->second->host.valid() : stored_host && row->second->host == stored(h.dim, h.id);
      }
      VTM_REQUIRE(same, "store_analysis: the topology does not continue the CDS's analysis: " +
                            std::string(to_string(e.type)) + " " + std::to_string(k) + " (entity " +
                            std::to_string(e.id.value()) + ") was made by another operation or on another host");
    }
  }
  std::array<std::vector<EntityId>, 4> ids;
  for (int dim = 0; dim < 4; ++dim)
    for (std::uint32_t k = 0; k < sizes[dim]; ++k)
      ids[dim].push_back(k < stored.count(dim) ? stored(dim, k) : issue_entity_id(cds));
  return AnalysisIds(std::move(ids));
}

}  // namespace

AnalysisIds::AnalysisIds(const Cds& cds) {
  for (const Entity& e : cds.entities) {
    if (e.analysis_index == kNoIndex) continue;
    const auto it = std::find(kByDim.begin(), kByDim.end(), e.type);
    if (it == kByDim.end()) continue;
    auto& v = ids_[static_cast<std::size_t>(it - kByDim.begin())];
    if (v.size() <= e.analysis_index) v.resize(e.analysis_index + 1);
    v[e.analysis_index] = e.id;
  }
  for (int dim = 0; dim < 4; ++dim)
    for (std::size_t k = 0; k < ids_[dim].size(); ++k)
      if (!ids_[dim][k].valid())
        throw InputError("CDS: no entity of type " + std::string(to_string(kByDim[dim])) +
                         " has analysis index " + std::to_string(k));
}

EntityId AnalysisIds::operator()(int dim, std::uint32_t index) const {
  VTM_REQUIRE(dim >= 0 && dim < 4, "AnalysisIds: dimension out of range");
  VTM_REQUIRE(index < ids_[dim].size(), "AnalysisIds: no analysis " + std::string(to_string(kByDim[dim])) + " " +
                                             std::to_string(index) + " in the CDS");
  return ids_[dim][index];
}

std::size_t AnalysisIds::count(int dim) const {
  VTM_REQUIRE(dim >= 0 && dim < 4, "AnalysisIds: dimension out of range");
  return ids_[dim].size();
}

void store_analysis(Cds& cds, const kernel::Model& design, const AnalysisTopology& t) {
  cds = sorted(std::move(cds));
  const DesignIds d(cds);
  const auto parts = t.parts();
  const std::uint32_t stored_last = cds.last_id;  // every id above it is new in this store
  const AnalysisIds ids = assign_ids(cds, t, parts);
  // Loops and shells of the analysis topology are rebuilt; each keeps the id of the one it
  // replaces at the same (face or body, position).
  std::map<std::pair<EntityId, std::uint32_t>, EntityId> kept_boundary;
  for (const TopologyRow& r : cds.analysis_topology)
    if (const Entity& b = entity(cds, r.bounding); b.origin == Origin::Analysis &&
                                                   (b.type == EntityType::Loop || b.type == EntityType::Shell))
      kept_boundary[{r.bounded, r.position}] = r.bounding;
  std::erase_if(cds.entities, [](const Entity& e) {
    return e.origin == Origin::Analysis && (e.type == EntityType::Loop || e.type == EntityType::Shell);
  });
  auto boundary_id = [&](EntityId owner, std::uint32_t position) {
    const auto it = kept_boundary.find({owner, position});
    return it != kept_boundary.end() ? it->second : issue_entity_id(cds);
  };
  const Translator tr(design, t);
  // A stored entity is updated in place (the entities stay sorted by id); new ones, and the
  // loops and shells erased above, are gathered and put back at the end, in one sort.
  std::vector<Entity> fresh;
  auto put = [&](Entity e) {
    const auto it = e.id.value() > stored_last
                        ? cds.entities.end()
                        : std::lower_bound(cds.entities.begin(), cds.entities.end(), e.id,
                                           [](const Entity& x, EntityId id) { return x.id < id; });
    if (it != cds.entities.end() && it->id == e.id) *it = std::move(e);
    else fresh.push_back(std::move(e));
  };
  // An entity the CDS does not hold yet is a new virtual one.
  auto is_virtual = [&](int dim, std::uint32_t k) {
    const EntityId id = ids(dim, k);
    return id.value() > stored_last || entity(cds, id).origin == Origin::Analysis;
  };
  // The kernel entity of an analysis entity that is still its design entity, if it is one.
  auto design_of = [&](int dim, std::uint32_t k) -> std::optional<std::uint32_t> {
    const EntityId id = ids(dim, k);
    if (id.value() > stored_last) return std::nullopt;
    const Entity& e = entity(cds, id);
    return e.origin == Origin::Design ? std::optional(e.design_index) : std::nullopt;
  };

  // Virtual entities, dead ones included: their attributes as the topology has them now.
  for (std::uint32_t k = 0; k < parts.vertices.size(); ++k)
    if (is_virtual(0, k))
      put(virtual_entity(ids(0, k), EntityType::Vertex, parts.vertices[k].kind, k, VertexGeometry{parts.vertices[k].point}));
  for (std::uint32_t k = 0; k < parts.edges.size(); ++k)
    if (is_virtual(1, k)) {
      const AEdge& e = parts.edges[k];
      const AEdgeId id(k);
      put(virtual_entity(ids(1, k), EntityType::Edge, e.kind, k,
                         EdgeGeometry{ids(0, e.start.value()), ids(0, e.end.value()), tr.edge_midpoint(id), tr.edge_length(id), e.polyline}));
    }
  for (std::uint32_t k = 0; k < parts.faces.size(); ++k)
    if (is_virtual(2, k)) {
      const AFaceId id(k);
      put(virtual_entity(ids(2, k), EntityType::Face, parts.faces[k].kind, k,
                         FaceGeometry{tr.face_area(id), tr.face_centroid(id), parts.faces[k].surface, {}, {}}));
    }
  for (std::uint32_t k = 0; k < parts.bodies.size(); ++k)
    if (is_virtual(3, k)) put(virtual_entity(ids(3, k), EntityType::Body, parts.bodies[k].kind, k, {}));

  std::vector<TopologyRow> rows;
  for (AEdgeId e : t.edges()) {
    rows.push_back({ids(1, e.value()), ids(0, t.edge(e).start.value()), -1, Role::Start, 0});
    rows.push_back({ids(1, e.value()), ids(0, t.edge(e).end.value()), +1, Role::End, 1});
  }
  for (AFaceId f : t.faces()) {
    const AFace& fc = t.face(f);
    const EntityId face = ids(2, f.value());
    // Design loops are kept while the face is its design face with the same loops.
    std::vector<EntityId> loop_ids;
    if (const auto kf = design_of(2, f.value()); kf && fc.kind == Kind::Original) {
      const auto& dl = design.face(kernel::FaceId(*kf)).loops;
      bool same = dl.size() == fc.loops.size();
      for (std::size_t i = 0; same && i < dl.size(); ++i) {
        const auto& de = design.loop(dl[i]).edges;
        same = de.size() == fc.loops[i].edges.size();
        for (std::size_t k = 0; same && k < de.size(); ++k)
          same = design_of(1, fc.loops[i].edges[k].edge.value()) == de[k].edge.value() &&
                 de[k].sense == fc.loops[i].edges[k].sense;
      }
      if (same)
        for (kernel::LoopId l : dl) loop_ids.push_back(d(EntityType::Loop, l.value()));
    }
    const bool own_loops = loop_ids.empty();
    for (std::uint32_t i = 0; own_loops && i < fc.loops.size(); ++i) {
      loop_ids.push_back(boundary_id(face, i));
      put(virtual_entity(loop_ids.back(), EntityType::Loop, Kind::Subset, kNoIndex, {}));
    }
    for (std::size_t i = 0; i < fc.loops.size(); ++i) {
      const auto& edges = fc.loops[i].edges;
      for (std::uint32_t k = 0; k < edges.size(); ++k)
        rows.push_back({loop_ids[i], ids(1, edges[k].edge.value()), orient(edges[k].sense), Role::None, k});
    }
    for (std::uint32_t i = 0; i < loop_ids.size(); ++i)
      rows.push_back({face, loop_ids[i], +1, i == 0 ? Role::Outer : Role::Inner, i});
  }
  for (ABodyId b : t.bodies()) {
    const ABody& body = t.body(b);
    const EntityId cell = ids(3, b.value());
    // A body still made of exactly its design faces keeps its design shells and their rows.
    const auto kb = design_of(3, b.value());
    bool untouched = kb && body.kind == Kind::Original;
    if (untouched) {
      std::size_t design_faces = 0;
      for (kernel::ShellId s : design.body(kernel::BodyId(*kb)).shells) design_faces += design.shell(s).faces.size();
      for (const AOrientedFace& of : body.faces)
        untouched = untouched && design_of(2, of.face.value()) && t.face(of.face).kind == Kind::Original;
      untouched = untouched && design_faces == body.faces.size();
    }
    std::vector<EntityId> shell_ids;
    if (untouched) {
      for (kernel::ShellId s : design.body(kernel::BodyId(*kb)).shells) shell_ids.push_back(d(EntityType::Shell, s.value()));
      for (const TopologyRow& r : cds.design_topology)
        if (std::find(shell_ids.begin(), shell_ids.end(), r.bounded) != shell_ids.end()) rows.push_back(r);
    } else {
      shell_ids = {boundary_id(cell, 0)};
      put(virtual_entity(shell_ids[0], EntityType::Shell, Kind::Subset, kNoIndex, {}));
      for (std::uint32_t i = 0; i < body.faces.size(); ++i) {
        const AFace& fc = t.face(body.faces[i].face);
        const bool out_of_this = fc.cells[0] == b;
        rows.push_back({shell_ids[0], ids(2, body.faces[i].face.value()),
                        (fc.sense == Sense::Forward) == out_of_this ? +1 : -1, Role::None, i});
      }
    }
    for (std::uint32_t i = 0; i < shell_ids.size(); ++i)
      rows.push_back({cell, shell_ids[i], +1, i == 0 ? Role::Outer : Role::Inner, i});
  }
  cds.entities.insert(cds.entities.end(), std::make_move_iterator(fresh.begin()), std::make_move_iterator(fresh.end()));
  cds.analysis_topology = std::move(rows);
  cds.vt_relation.clear();
  for (const VtRecord& r : t.history())
    cds.vt_relation.push_back({r.operation, r.kind, ids(r.virtual_dim, r.virtual_id),
                               r.host.dim < 0 ? EntityId() : ids(r.host.dim, r.host.id), r.orientation});
  cds = sorted(std::move(cds));
}

AnalysisTopology load_analysis(const Cds& cds) {
  const AnalysisIds ids(cds);
  // Entity id -> analysis (dim, index), from the entities' analysis indices.
  std::map<EntityId, std::pair<int, std::uint32_t>> index;
  std::array<std::uint32_t, 4> count{};
  for (int dim = 0; dim < 4; ++dim) {
    count[dim] = static_cast<std::uint32_t>(ids.count(dim));
    for (std::uint32_t k = 0; k < count[dim]; ++k)
      if (!index.emplace(ids(dim, k), std::pair(dim, k)).second)
        throw InputError("CDS: entity " + std::to_string(ids(dim, k).value()) + " has two analysis indices");
  }
  std::map<EntityId, const Entity*> by_id;
  for (const Entity& e : cds.entities) by_id[e.id] = &e;
  auto at = [&](EntityId id, int dim) {
    const auto it = index.find(id);
    if (it == index.end() || it->second.first != dim)
      throw InputError("CDS: analysis topology refers to entity " + std::to_string(id.value()) +
                       ", which is not of dimension " + std::to_string(dim));
    return it->second.second;
  };
  std::map<EntityId, std::vector<const TopologyRow*>> below;  // bounded -> rows, in position order
  std::set<EntityId> alive;
  for (const TopologyRow& r : cds.analysis_topology) {
    below[r.bounded].push_back(&r);
    alive.insert(r.bounded);
    alive.insert(r.bounding);
  }
  std::map<EntityId, Host> host_of;  // the first VT row of a virtual entity names its host
  for (const VtRow& r : cds.vt_relation)
    if (!host_of.count(r.virtual_entity) && r.host.valid()) {
      const auto [dim, k] = index.at(r.host);
      host_of[r.virtual_entity] = Host{dim, k, false};
    }

  AnalysisTopology::Parts p;
  p.vertices.resize(count[0]);
  p.edges.resize(count[1]);
  p.faces.resize(count[2]);
  p.bodies.resize(count[3]);
  for (const auto& [id, di] : index) {
    const Entity& e = *by_id.at(id);
    const auto [dim, k] = di;
    const Host host = e.origin == Origin::Design ? Host{dim, e.design_index, true}
                                                 : (host_of.count(id) ? host_of.at(id) : Host{});
    const bool live = alive.count(id) > 0;
    if (dim == 0) p.vertices[k] = {e.vertex().point, e.kind, host, live};
    if (dim == 1)
      p.edges[k] = {AVertexId(at(e.edge().start, 0)), AVertexId(at(e.edge().end, 0)), e.edge().polyline, e.kind, host, live};
    if (dim == 2) p.faces[k] = {{}, {}, e.face().surface, Sense::Forward, e.kind, host, live};
    if (dim == 3) p.bodies[k] = {{}, e.kind, host, live};
    if (dim == 2 && live)
      for (const TopologyRow* fr : below[id]) {
        ALoop loop;
        for (const TopologyRow* lr : below[fr->bounding])
          loop.edges.push_back({AEdgeId(at(lr->bounding, 1)), lr->orientation > 0 ? Sense::Forward : Sense::Reversed});
        p.faces[k].loops.push_back(std::move(loop));
      }
  }
  // Faces of each body through its shells; the shell row orientation o is +1 where the
  // surface normal points out of the body, so with the face's surface sense s:
  // body == cells[0]  <=>  (o == +1) == (s == Forward).
  std::map<std::uint32_t, std::vector<std::pair<std::uint32_t, int>>> bodies_of_face;  // face -> (body, o)
  for (const auto& [id, di] : index) {
    if (di.first != 3 || !alive.count(id)) continue;
    for (const TopologyRow* br : below[id])
      for (const TopologyRow* sr : below[br->bounding]) bodies_of_face[at(sr->bounding, 2)].push_back({di.second, sr->orientation});
  }
  AnalysisTopology partial = AnalysisTopology::from_parts(p);
  for (auto& [f, users] : bodies_of_face) {
    AFace& fc = p.faces[f];
    if (users.size() == 1) {  // a boundary face: its loops run round the body's outside
      fc.sense = users[0].second > 0 ? Sense::Forward : Sense::Reversed;
      fc.cells = {ABodyId(users[0].first), ABodyId()};
    } else if (users.size() == 2) {  // an interior face: its sense from its geometry
      const auto rings = Translator(kernel::Model{}, partial).face_rings(AFaceId(f));
      kernel::Vec3 n;
      if (!rings.empty())
        for (std::size_t i = 0; i < rings[0].size(); ++i) n = n + kernel::cross(rings[0][i], rings[0][(i + 1) % rings[0].size()]);
      const kernel::Vec3 own = rings.empty() || rings[0].empty() ? kernel::Vec3{} : kernel::surface_normal(fc.surface, rings[0][0]);
      fc.sense = kernel::dot(own, n) < 0 ? Sense::Reversed : Sense::Forward;
      const bool first_is_out = (users[0].second > 0) == (fc.sense == Sense::Forward);
      fc.cells = first_is_out ? std::array{ABodyId(users[0].first), ABodyId(users[1].first)}
                              : std::array{ABodyId(users[1].first), ABodyId(users[0].first)};
    } else {
      throw InputError("CDS: analysis face entity bounds " + std::to_string(users.size()) + " bodies");
    }
    for (const auto& [b, o] : users)
      p.bodies[b].faces.push_back({AFaceId(f), fc.cells[0] == ABodyId(b) ? Sense::Forward : Sense::Reversed});
  }
  for (ABody& b : p.bodies)
    std::sort(b.faces.begin(), b.faces.end(), [](const AOrientedFace& x, const AOrientedFace& y) { return x.face < y.face; });
  for (const VtRow& r : cds.vt_relation) {
    const auto [vd, vk] = index.at(r.virtual_entity);
    Host h{};
    if (r.host.valid()) {
      const auto [hd, hk] = index.at(r.host);
      h = {hd, hk, false};
    }
    p.history.push_back({r.operation, r.kind, vd, vk, h, r.orientation});
  }
  return AnalysisTopology::from_parts(std::move(p));
}

}  // namespace vtm::vt
