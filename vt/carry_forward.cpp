// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vt/carry_forward.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <string>

#include "kernel/polyline.h"

namespace vtm::vt {
namespace {

using kernel::Vec3;

/// The surfaces the replay measures its points against: planes and cylinders (on the others
/// a point is checked against its stored place instead).
bool measurable(const kernel::Surface& s) {
  return std::holds_alternative<kernel::Plane>(s) || std::holds_alternative<kernel::Cylinder>(s);
}

/// How far p lies off a plane or a cylinder; nullopt for the other surfaces.
std::optional<double> off_surface(const kernel::Surface& s, Vec3 p) {
  if (!measurable(s)) return std::nullopt;
  return kernel::distance(p, *kernel::nearest_on_surface(s, p));
}

/// The point of a plane or a cylinder nearest p (p itself on the other surfaces).
Vec3 onto_surface(const kernel::Surface& s, Vec3 p) { return measurable(s) ? *kernel::nearest_on_surface(s, p) : p; }

/// Where the polyline crosses the plane (a segment lying in it crosses nowhere).
std::vector<Vec3> crossings(const std::vector<Vec3>& poly, const kernel::Plane& pl) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const double a = kernel::dot(pl.normal, poly[i] - pl.origin), b = kernel::dot(pl.normal, poly[i + 1] - pl.origin);
    if ((a > 0 && b > 0) || (a < 0 && b < 0) || a == b) continue;
    out.push_back(poly[i] + (a / (a - b)) * (poly[i + 1] - poly[i]));
  }
  return out;
}

std::string str(Vec3 p) { return fmt::format("({:.4g}, {:.4g}, {:.4g})", p.x, p.y, p.z); }

/// Why a replayed operation cannot stand on the variant, or nothing.
using Refusal = std::optional<std::string>;

/// A stored analysis id -> its carried id, per dimension (vertex, edge, face, body).
using IdMaps = std::array<std::map<std::uint32_t, std::uint32_t>, 4>;

/// One operation of the stored history, read back as the operator call that made it, and
/// replayed on the variant's topology `t` with its virtual geometry re-projected (§4.3.1):
///  - a cutting piece that lay on a design face's surface (a sheet cut along the face of the
///    wall beside it, a boss's cylinder carried through the plate) lies on that face's surface
///    in the variant: its "generator";
///  - a parasite vertex on an edge is where a cutting piece through it meets the edge: its
///    generator's surface crossed with the variant's edge (two-way, Figure 10(b)); without a
///    generator, its point, or where the edge moved, its place along it as a fraction of its
///    length (one-way, 10(a));
///  - a parasite edge's path, or an imprinted ring, follows the vertices it passes through and
///    the vertices across its (planar) face from its points (a loop projected through a sheet
///    follows the loop it is the projection of): each point between moves by the blend of
///    their moves, by arc length; then it is put back on its face's surface.
/// Each result is then checked: on its surface, within tol more than twice as far as the
/// stored one was (the fit of a faceted surface is no closer).
class Replay {
 public:
  Replay(const AnalysisTopology& stored, AnalysisTopology& t, const DesignMap& design, double tol)
      : s_(stored), t_(t), design_(design), tol_(tol) {
    // The design entities: each stored one is the variant's it maps to (its own index when
    // the map is the identity).
    auto count = [&](int dim) { return std::array{t.vertex_count(), t.edge_count(), t.face_count(), t.body_count()}[dim]; };
    const AnalysisTopology::Parts p = stored.parts();
    auto seed = [&](int dim, const auto& entities) {
      for (std::uint32_t i = 0; i < entities.size(); ++i)
        if (entities[i].host.design)
          if (const auto to = design_index(dim, entities[i].host.id); to && *to < count(dim)) ids_[dim][i] = *to;
    };
    seed(0, p.vertices), seed(1, p.edges), seed(2, p.faces), seed(3, p.bodies);
    for (AFaceId f : s_.faces())
      for (const ALoop& l : s_.face(f).loops)
        for (const AOrientedEdge& oe : l.edges) {
          faces_at_[oe.edge].push_back(f);
          if (s_.face(f).kind == Kind::Parasite && s_.face(f).host.dim == 3) pieces_at_[s_.start_of(oe)].push_back(f);
        }
    for (std::uint32_t v = 0; v < s_.vertex_count(); ++v) vertices_near_[cell_of(s_.vertex(AVertexId(v)).point)].push_back(AVertexId(v));
  }

  const IdMaps& ids() const { return ids_; }

  /// Records what a replayed operation made as the stored entities it stands for; false when
  /// it made another number or kind of entity (then the topologies part ways).
  bool made(std::span<const VtRecord> stored, std::span<const VtRecord> now) {
    if (stored.size() != now.size()) return false;
    for (std::size_t k = 0; k < stored.size(); ++k) {
      if (stored[k].virtual_dim != now[k].virtual_dim || stored[k].kind != now[k].kind) return false;
      ids_[static_cast<std::size_t>(stored[k].virtual_dim)][stored[k].virtual_id] = now[k].virtual_id;
    }
    return true;
  }

  /// The variant's design entity a stored design entity (kernel index) is, if any.
  std::optional<std::uint32_t> design_index(int dim, std::uint32_t stored) const {
    const auto& to = design_.to[static_cast<std::size_t>(dim)];
    if (design_.identity()) return stored;
    return stored < to.size() ? to[stored] : std::nullopt;
  }

  /// Replays the records of one operation (all with one operation number); `stored_edges`:
  /// how many edges the stored topology had before it.
  Refusal operation(std::span<const VtRecord> rs, std::size_t stored_edges) {
    stored_edges_ = stored_edges;
    const VtRecord& r = rs.front();
    switch (r.kind) {
      case VtOperation::SplitEdge: return split_edge(r);
      case VtOperation::SplitFace: return r.virtual_dim == 0 ? imprint(rs) : split_face(r);
      case VtOperation::SplitBody: return r.virtual_dim == 1 ? orphan_edge(r) : split_body(rs);
      default: return fmt::format("{} is not replayed (only splits are)", to_string(r.kind));
    }
  }

 private:
  template <class IdT>
  std::optional<IdT> carried(int dim, IdT stored) const {
    const auto it = ids_[static_cast<std::size_t>(dim)].find(stored.value());
    return it == ids_[static_cast<std::size_t>(dim)].end() ? std::nullopt : std::optional(IdT(it->second));
  }
  std::optional<AVertexId> V(AVertexId v) const { return carried(0, v); }
  std::optional<AEdgeId> E(AEdgeId e) const { return carried(1, e); }
  std::optional<AFaceId> F(AFaceId f) const { return carried(2, f); }
  std::optional<ABodyId> B(ABodyId b) const { return carried(3, b); }
  /// How far a stored vertex the variant has moved.
  Vec3 moved(AVertexId v) const { return t_.vertex(*V(v)).point - s_.vertex(v).point; }

  Refusal split_edge(const VtRecord& r) {
    const AEdgeId se(r.host.id);
    const AVertexId v(r.virtual_id);
    const auto e = E(se);
    if (!e || !t_.edge(*e).alive) return fmt::format("its host edge {} is not on the variant", se.value());
    const std::vector<Vec3>& poly = t_.edge(*e).polyline;
    const Vec3 was = s_.vertex(v).point;
    // The vertex lies on its edge and on the plane of every planar piece through it: of the
    // stored point (if still on the edge) and the points where those planes cross the edge,
    // the one on the most of them, then the nearest the stored point.
    std::vector<const kernel::Plane*> planes;
    for (AFaceId pf : pieces_at_[v])
      if (const auto* pl = std::get_if<kernel::Plane>(&piece_surface(pf))) planes.push_back(pl);
    std::vector<Vec3> candidates;
    if (kernel::dist_to_polyline(was, poly) <= tol_) candidates.push_back(was);
    for (const kernel::Plane* pl : planes)
      for (const Vec3& q : crossings(poly, *pl)) candidates.push_back(q);
    auto on_planes = [&](Vec3 q) { return std::count_if(planes.begin(), planes.end(), [&](const kernel::Plane* pl) { return *off_surface(*pl, q) <= tol_; }); };
    std::optional<Vec3> p;
    for (const Vec3& q : candidates)
      if (!p || on_planes(q) > on_planes(*p) || (on_planes(q) == on_planes(*p) && kernel::distance(q, was) < kernel::distance(*p, was))) p = q;
    if (!p) {  // its place along its host, as a fraction of the host's length
      const std::vector<Vec3>& then = s_.edge(se).polyline;
      p = kernel::polyline_point_at(poly, kernel::arc_length_at(then, was) / kernel::polyline_length(then));
    }
    if (std::min(kernel::distance(*p, poly.front()), kernel::distance(*p, poly.back())) <= tol_)
      return fmt::format("parasite vertex {} (stored at {}) falls on an end of its host edge {} (from {} to {}) on the variant",
                         v.value(), str(was), se.value(), str(poly.front()), str(poly.back()));
    t_.split_edge(*e, *p);
    return {};
  }

  /// split_face: a chord (or a bridge between two loops) along the parasite edge's path.
  Refusal split_face(const VtRecord& r) {
    const AFaceId sf(r.host.id);
    const auto f = F(sf);
    if (!f || !t_.face(*f).alive) return fmt::format("face {} is not on the variant", sf.value());
    const AEdge& pe = s_.edge(AEdgeId(r.virtual_id));
    const auto a = V(pe.start), b = V(pe.end);
    if (!a || !b) return fmt::format("an end of parasite edge {} is not on the variant", r.virtual_id);
    const kernel::Surface& surface = t_.face(*f).surface;
    std::vector<Vec3> path = followed(pe, &s_.face(sf).surface);
    if (!(surface == s_.face(sf).surface) || path != pe.polyline)
      for (std::size_t i = 1; i + 1 < path.size(); ++i) path[i] = onto_surface(surface, path[i]);
    if (Refusal no = on_surface(surface, path, s_.face(sf).surface, pe.polyline, r.virtual_id)) return no;
    t_.split_face(*f, *a, *b, std::vector<Vec3>(path.begin() + 1, path.end() - 1));
    return {};
  }

  /// imprint_loop: the ring of its parasite edges, broken at its parasite vertices.
  Refusal imprint(std::span<const VtRecord> rs) {
    const AFaceId sf(rs.front().host.id);
    const auto fc = F(sf);
    if (!fc || !t_.face(*fc).alive) return fmt::format("face {} is not on the variant", sf.value());
    const AFaceId f = *fc;
    std::vector<Vec3> was, ring;
    std::vector<std::size_t> breaks;
    for (const VtRecord& x : rs)
      if (x.virtual_dim == 1) {
        const auto& poly = s_.edge(AEdgeId(x.virtual_id)).polyline;
        breaks.push_back(was.size());
        was.insert(was.end(), poly.begin(), poly.end() - 1);
      }
    // Each ring point at a vertex, or across the face from one (a projected loop), follows it;
    // the points between blend the moves of the two nearest such, by arc length round the ring.
    std::vector<std::optional<Vec3>> move(was.size());
    const auto* plane = std::get_if<kernel::Plane>(&s_.face(sf).surface);
    for (std::size_t i = 0; i < was.size(); ++i)
      if (const auto v = vertex_at(was[i])) move[i] = moved(*v);
      else if (const auto u = plane ? vertex_across(was[i], *plane) : std::nullopt) move[i] = moved(*u);
    ring = blended(was, move, true);
    if (!(t_.face(f).surface == s_.face(sf).surface) || ring != was)
      for (Vec3& q : ring) q = onto_surface(t_.face(f).surface, q);
    if (Refusal no = on_surface(t_.face(f).surface, ring, s_.face(sf).surface, was, rs.front().virtual_id)) return no;
    t_.imprint_loop(f, ring, breaks);
    return {};
  }

  Refusal orphan_edge(const VtRecord& r) {
    const AEdge& oe = s_.edge(AEdgeId(r.virtual_id));
    const auto a = V(oe.start), b = V(oe.end);
    if (!a || !b) return fmt::format("an end of orphan edge {} is not on the variant", r.virtual_id);
    const std::vector<Vec3> path = followed(oe);
    t_.add_orphan_edge(*a, *b, std::vector<Vec3>(path.begin() + 1, path.end() - 1));
    return {};
  }

  /// split_body: each parasite face's loops as they were made (the edges later splits cut
  /// into subsets read back as the edge they came from) on its surface on the variant.
  Refusal split_body(std::span<const VtRecord> rs) {
    const ABodyId sb(rs.front().host.id);
    const auto b = B(sb);
    if (!b || !t_.body(*b).alive) return fmt::format("body {} is not on the variant", sb.value());
    std::vector<CutPiece> pieces;
    for (const VtRecord& x : rs) {
      if (x.virtual_dim != 2) continue;
      const AFaceId f(x.virtual_id);
      const AFace& pf = s_.face(f);
      if (!pf.alive) return fmt::format("parasite face {} was split later (not replayed)", x.virtual_id);
      CutPiece piece{{}, piece_surface(f)};
      std::vector<Vec3> points, was;
      for (const ALoop& l : pf.loops) {
        auto loop = as_made(l);
        if (!loop) return fmt::format("parasite face {}: an edge of its loops is not on the variant", x.virtual_id);
        for (const AOrientedEdge& oe : loop->edges) {
          const auto& now = t_.edge(oe.edge).polyline;
          points.insert(points.end(), now.begin(), now.end());
        }
        for (const AOrientedEdge& oe : l.edges) {
          const auto& then = s_.edge(oe.edge).polyline;
          was.insert(was.end(), then.begin(), then.end());
        }
        piece.loops.push_back(std::move(*loop));
      }
      if (Refusal no = on_surface(piece.surface, points, pf.surface, was, x.virtual_id)) return no;
      pieces.push_back(std::move(piece));
    }
    t_.split_body(*b, std::move(pieces));  // its precondition (the pieces separate b) is checked there
    return {};
  }

  /// A cutting piece's surface on the variant: its generator's (the first stored design face
  /// with the piece's surface, as the variant has it; a plane keeps the piece's normal side)
  /// where that moved, else the stored one.
  const kernel::Surface& piece_surface(AFaceId pf) {
    if (const auto it = surface_.find(pf); it != surface_.end()) return it->second;
    const kernel::Surface& was = s_.face(pf).surface;
    kernel::Surface now = was;
    // The design faces the piece meets along its edges first (the face a cut continues),
    // then every design face.
    std::vector<std::uint32_t> candidates;
    for (const ALoop& l : s_.face(pf).loops)
      for (const AOrientedEdge& oe : l.edges)
        for (AFaceId g : faces_at_[oe.edge])
          if (const Host h = s_.design_host(2, g.value()); h.design) candidates.push_back(h.id);
    for (std::uint32_t d = 0; d < s_.face_count(); ++d)
      if (s_.face(AFaceId(d)).host.design) candidates.push_back(d);
    for (std::uint32_t d : candidates) {
      const AFace& design = s_.face(AFaceId(d));
      const auto to = F(AFaceId(d));
      if (!to || !kernel::same_surface(design.surface, was, 1e-9, tol_)) continue;
      if (kernel::same_surface(t_.face(*to).surface, was, 1e-9, tol_)) break;
      now = t_.face(*to).surface;
      if (auto* pl = std::get_if<kernel::Plane>(&now); pl && kernel::dot(pl->normal, std::get<kernel::Plane>(was).normal) < 0)
        pl->normal = -1.0 * pl->normal;
      break;
    }
    return surface_.emplace(pf, now).first->second;
  }

  /// A stored edge's polyline on the variant. Its ends, and every point of it at a stored
  /// vertex the variant has already (a corner of a path where it turns at a design vertex),
  /// go where the variant has those vertices; every point between two of them moves by the
  /// blend of their moves, by arc length.
  std::vector<Vec3> followed(const AEdge& e, const kernel::Surface* on = nullptr) const {
    const std::vector<Vec3>& poly = e.polyline;
    std::vector<std::optional<Vec3>> move(poly.size());
    move.front() = moved(e.start);
    move.back() = moved(e.end);
    const auto* plane = on ? std::get_if<kernel::Plane>(on) : nullptr;
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
      if (const auto v = vertex_at(poly[i])) move[i] = moved(*v);
      else if (const auto u = plane ? vertex_across(poly[i], *plane) : std::nullopt)
        move[i] = moved(*u);  // a projected corner moves with its vertex, along the normal
    std::vector<Vec3> out = blended(poly, move, false);
    out.front() = t_.vertex(*V(e.start)).point, out.back() = t_.vertex(*V(e.end)).point;
    return out;
  }

  /// The points moved: those with a move by it, the others by the blend of the moves of the
  /// nearest before and after them that have one, by arc length (round a closed ring). No
  /// move at all, or only zero ones: the points as they are.
  static std::vector<Vec3> blended(const std::vector<Vec3>& pts, const std::vector<std::optional<Vec3>>& move, bool closed) {
    const std::size_t n = pts.size();
    if (std::all_of(move.begin(), move.end(), [](const auto& m) { return !m || *m == Vec3{}; })) return pts;
    std::vector<double> at(n + 1, 0);  // arc length to point i; at[n]: round the ring back to 0
    for (std::size_t i = 1; i <= n; ++i) at[i] = at[i - 1] + kernel::distance(pts[i - 1], pts[i % n]);
    std::vector<Vec3> out(pts);
    for (std::size_t i = 0; i < n; ++i) {
      if (move[i]) {
        out[i] = pts[i] + *move[i];
        continue;
      }
      // The nearest points with a move before and after i (an open polyline has both ends).
      std::size_t a = i, b = i;
      double da = 0, db = 0;
      do {
        da += at[a == 0 ? n : a] - at[a == 0 ? n - 1 : a - 1];
        a = a == 0 ? n - 1 : a - 1;
      } while (!move[a] && (closed || a > 0));
      do {
        db += at[b + 1] - at[b];
        b = (b + 1) % n;
      } while (!move[b] && (closed || b + 1 < n));
      const double w = da + db > 0 ? da / (da + db) : 0;
      out[i] = pts[i] + (1 - w) * move[a].value_or(Vec3{}) + w * move[b].value_or(Vec3{});
    }
    return out;
  }

  /// The stored vertex nearest p on the line through p along the plane's normal (a point a
  /// projection put on the plane: the sheet's far side seen through it), that the variant
  /// has already, if any. O(vertices).
  std::optional<AVertexId> vertex_across(Vec3 p, const kernel::Plane& pl) const {
    std::optional<AVertexId> best;
    double best_d = 0;
    for (const auto& [i, to] : ids_[0]) {
      const Vec3 d = s_.vertex(AVertexId(i)).point - p;
      const double along = kernel::dot(d, pl.normal);
      if (kernel::norm(d - along * pl.normal) > tol_ || std::abs(along) <= tol_) continue;
      if (!best || std::abs(along) < best_d) best = AVertexId(i), best_d = std::abs(along);
    }
    return best;
  }

  /// The stored vertex at p (within tol) that the variant has already, if any.
  std::optional<AVertexId> vertex_at(Vec3 p) const {
    const auto [i, j, k] = cell_of(p);
    for (long di = -1; di <= 1; ++di)
      for (long dj = -1; dj <= 1; ++dj)
        for (long dk = -1; dk <= 1; ++dk)
          if (const auto it = vertices_near_.find({i + di, j + dj, k + dk}); it != vertices_near_.end())
            for (AVertexId v : it->second)
              if (V(v) && kernel::distance(s_.vertex(v).point, p) <= tol_) return v;
    return std::nullopt;
  }
  std::array<long, 3> cell_of(Vec3 p) const {
    const double q = 10 * tol_;
    return {std::lround(p.x / q), std::lround(p.y / q), std::lround(p.z / q)};
  }

  /// A loop as the operation that made it saw it: edges the topology did not hold yet (made
  /// by later splits) become the edge they are subsets of, a run of them one edge.
  std::optional<ALoop> as_made(const ALoop& l) const {
    ALoop out;
    for (const AOrientedEdge& oe : l.edges) {
      AEdgeId e = oe.edge;
      while (e.value() >= stored_edges_) {
        const AEdge& x = s_.edge(e);
        if (x.kind != Kind::Subset || x.host.dim != 1 || x.host.design) return std::nullopt;
        e = AEdgeId(x.host.id);
      }
      const auto to = E(e);
      if (!to) return std::nullopt;
      if (out.edges.empty() || !(out.edges.back() == AOrientedEdge{*to, oe.sense})) out.edges.push_back({*to, oe.sense});
    }
    if (out.edges.size() > 1 && out.edges.front() == out.edges.back()) out.edges.pop_back();
    return out;
  }

  /// The points on `surface`, within tol more than twice as far as the stored points were off
  /// the stored surface; on a surface this cannot measure (a cone, a sphere, a torus, a free form) the
  /// surface must be the stored one and every point where it was.
  Refusal on_surface(const kernel::Surface& surface, const std::vector<Vec3>& points, const kernel::Surface& stored_surface,
                     const std::vector<Vec3>& stored_points, std::uint32_t entity) const {
    double slack = 0;  // twice the stored points' deviation: a faceted surface's fit is no closer
    for (const Vec3& q : stored_points) slack = std::max(slack, 2 * off_surface(stored_surface, q).value_or(0));
    const bool on_measured = measurable(surface);
    if (!on_measured && (!kernel::same_surface(surface, stored_surface, 1e-9, tol_) || points.size() != stored_points.size()))
      return fmt::format("virtual entity {} lies on a {} that moved", entity, kernel::surface_kind(surface));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = on_measured ? *off_surface(surface, points[i]) : kernel::distance(points[i], stored_points[i]);
      if (d > slack + tol_)
        return fmt::format("virtual entity {} is {:.3g} off its {} on the variant (at {})", entity, d, kernel::surface_kind(surface),
                           str(points[i]));
    }
    return {};
  }

  const AnalysisTopology& s_;
  AnalysisTopology& t_;
  const DesignMap& design_;
  double tol_;
  IdMaps ids_;
  std::size_t stored_edges_ = 0;
  std::map<AVertexId, std::vector<AFaceId>> pieces_at_;  // stored vertex -> the cutting pieces through it
  std::map<AEdgeId, std::vector<AFaceId>> faces_at_;     // stored edge -> the alive stored faces using it
  std::map<std::array<long, 3>, std::vector<AVertexId>> vertices_near_;  // grid cell (10 tol) -> stored vertices in it
  std::map<AFaceId, kernel::Surface> surface_;            // cutting piece -> its surface on the variant
};

Diagnostic refused(std::string why) { return {"not_carried", "decomposition not carried forward: " + std::move(why), {}}; }

}  // namespace

Expected<CarriedTopology> carry_forward(const AnalysisTopology& stored, const kernel::Model& variant, const DesignMap& design,
                                        double tol) {
  CarriedTopology out{AnalysisTopology::from_design(variant), {}, {}};
  AnalysisTopology& t = out.topology;
  const AnalysisTopology::Parts a = stored.parts();
  auto designed = [](const auto& v) { return std::count_if(v.begin(), v.end(), [](const auto& x) { return x.host.design; }); };
  if (design.identity()) {
    // The operations name their hosts by index: the variant's design topology must have the
    // stored design's entities, as many of each.
    const std::array<std::ptrdiff_t, 4> was{designed(a.vertices), designed(a.edges), designed(a.faces), designed(a.bodies)};
    const std::array<std::size_t, 4> is{t.vertex_count(), t.edge_count(), t.face_count(), t.body_count()};
    static constexpr std::array<const char*, 4> kinds{"vertices", "edges", "faces", "bodies"};
    for (int d = 0; d < 4; ++d)
      if (static_cast<std::size_t>(was[d]) != is[d])
        return refused(fmt::format("the stored design has {} {}, the variant {}", was[d], kinds[d], is[d]));
  }
  const auto& history = stored.history();
  Replay replay(stored, t, design, tol);
  std::size_t stored_edges = static_cast<std::size_t>(designed(a.edges));
  for (std::size_t i = 0; i < history.size();) {
    std::size_t j = i;
    while (j < history.size() && history[j].operation == history[i].operation) ++j;
    const std::span<const VtRecord> rs(history.data() + i, j - i);
    const VtRecord& r = rs.front();
    const std::size_t before = t.history().size();
    const std::array<std::size_t, 4> size{t.vertex_count(), t.edge_count(), t.face_count(), t.body_count()};
    Refusal no;
    try {
      no = replay.operation(rs, stored_edges);
    } catch (const ContractError& e) {  // the operator's own precondition, on the variant's geometry
      no = e.what();
      // An operator checks its preconditions before it changes anything; one that threw
      // half way would leave the topology unusable.
      if (size != std::array{t.vertex_count(), t.edge_count(), t.face_count(), t.body_count()} || t.history().size() != before)
        return refused(fmt::format("operation {} ({}) failed half way on the variant: {}", r.operation, to_string(r.kind), *no));
    }
    const std::string what = fmt::format("operation {} ({} of {} {})", r.operation, to_string(r.kind),
                                         r.host.dim < 0 ? "no" : "entity", r.host.dim < 0 ? 0 : r.host.id);
    if (no) out.skipped.push_back(what + ": " + *no);
    else if (!replay.made(rs, std::span(t.history()).subspan(before)))
      return refused(what + ": it made other entities on the variant than on the stored design");
    for (const VtRecord& x : rs)
      if (x.virtual_dim == 1) stored_edges = std::max<std::size_t>(stored_edges, x.virtual_id + 1);
    i = j;
  }
  out.ids = replay.ids();
  return out;
}

DesignMap design_map(const Cds& cds, const DesignClassification& dc) {
  DesignMap m;
  for (const Entity& e : cds.entities) {
    if (e.origin != Origin::Design) continue;
    const int dim = e.type == EntityType::Vertex ? 0 : e.type == EntityType::Edge ? 1 : e.type == EntityType::Face ? 2
                  : e.type == EntityType::Body   ? 3 : -1;
    if (dim < 0) continue;
    auto& to = m.to[static_cast<std::size_t>(dim)];
    if (to.size() <= e.design_index) to.resize(e.design_index + 1);
    const StoredEntityClass& c = stored_class(dc, e.id);
    if (c.change != DesignChange::Deprecated) to[e.design_index] = fresh_class(dc, c.fresh).design_index;
  }
  return m;
}

}  // namespace vtm::vt
