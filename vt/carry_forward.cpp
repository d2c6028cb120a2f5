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

/// How far p lies off a plane or a cylinder; nullopt for the other surfaces (their points
/// are checked against the stored ones instead).
std::optional<double> off_surface(const kernel::Surface& s, Vec3 p) {
  if (const auto* pl = std::get_if<kernel::Plane>(&s)) return std::abs(kernel::dot(pl->normal, p - pl->origin));
  if (const auto* cy = std::get_if<kernel::Cylinder>(&s)) {
    const Vec3 d = p - cy->origin;
    return std::abs(kernel::norm(d - kernel::dot(d, cy->axis) * cy->axis) - cy->radius);
  }
  return std::nullopt;
}

/// The point of a plane or a cylinder nearest p (p itself on the other surfaces).
Vec3 onto_surface(const kernel::Surface& s, Vec3 p) {
  if (const auto* pl = std::get_if<kernel::Plane>(&s)) return p - kernel::dot(pl->normal, p - pl->origin) * pl->normal;
  if (const auto* cy = std::get_if<kernel::Cylinder>(&s)) {
    const Vec3 d = p - cy->origin, along = kernel::dot(d, cy->axis) * cy->axis, radial = d - along;
    const double r = kernel::norm(radial);
    if (r > 0) return cy->origin + along + (cy->radius / r) * radial;
  }
  return p;
}

/// Where the polyline crosses the plane, strictly between its ends: the crossing nearest `near`.
std::optional<Vec3> crossing(const std::vector<Vec3>& poly, const kernel::Plane& pl, Vec3 near) {
  std::optional<Vec3> best;
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const double a = kernel::dot(pl.normal, poly[i] - pl.origin), b = kernel::dot(pl.normal, poly[i + 1] - pl.origin);
    if ((a > 0 && b > 0) || (a < 0 && b < 0) || a == b) continue;
    const Vec3 q = poly[i] + (a / (a - b)) * (poly[i + 1] - poly[i]);
    if (!best || kernel::distance(q, near) < kernel::distance(*best, near)) best = q;
  }
  return best;
}

/// Why a replayed operation cannot stand on the variant, or nothing.
using Refusal = std::optional<std::string>;

/// One operation of the stored history, read back as the operator call that made it, and
/// replayed on the variant's topology `t` with its virtual geometry re-projected (§4.3.1):
///  - a cutting piece that lay on a design face's surface (a sheet cut along the face of the
///    wall beside it, a boss's cylinder carried through the plate) lies on that face's surface
///    in the variant: its "generator";
///  - a parasite vertex on an edge is where a cutting piece through it meets the edge: its
///    generator's surface crossed with the variant's edge (two-way, Figure 10(b)); without a
///    generator, its point, or where the edge moved, its place along it as a fraction of its
///    length (one-way, 10(a));
///  - a parasite edge's path follows its ends (each point moved by the blend of their moves,
///    by arc length) and is put back on its face's surface; an imprinted ring is put back on
///    its face's surface.
/// Each result is then checked: on its surface, within tol more than twice as far as the
/// stored one was (the fit of a faceted surface is no closer).
class Replay {
 public:
  Replay(const AnalysisTopology& stored, AnalysisTopology& t, double tol) : s_(stored), t_(t), tol_(tol) {
    for (AFaceId f : s_.faces())
      for (const ALoop& l : s_.face(f).loops)
        for (const AOrientedEdge& oe : l.edges) {
          faces_at_[oe.edge].push_back(f);
          if (s_.face(f).kind == Kind::Parasite && s_.face(f).host.dim == 3) pieces_at_[s_.start_of(oe)].push_back(f);
        }
  }

  /// Replays the records of one operation (all with one operation number).
  Refusal operation(std::span<const VtRecord> rs) {
    const VtRecord& r = rs.front();
    switch (r.kind) {
      case VtOperation::SplitEdge: return split_edge(r);
      case VtOperation::SplitFace: return r.virtual_dim == 0 ? imprint(rs) : split_face(r);
      case VtOperation::SplitBody: return r.virtual_dim == 1 ? orphan_edge(r) : split_body(rs);
      default: return fmt::format("{} is not replayed (only splits are)", to_string(r.kind));
    }
  }

 private:
  Refusal split_edge(const VtRecord& r) {
    const AEdgeId e(r.host.id);
    const AVertexId v(r.virtual_id);
    if (!t_.edge(e).alive) return fmt::format("edge {} is not there to split", e.value());
    const std::vector<Vec3>& poly = t_.edge(e).polyline;
    const Vec3 was = s_.vertex(v).point;
    // The stored point where it still lies on the edge and on the first planar piece through
    // it, else where that piece's plane crosses the edge, else its nearest point on the edge.
    const bool on_edge = kernel::dist_to_polyline(was, poly) <= tol_;
    std::optional<Vec3> p;
    for (AFaceId pf : pieces_at_[v]) {
      const auto* pl = std::get_if<kernel::Plane>(&piece_surface(pf));
      if (!pl) continue;
      p = on_edge && *off_surface(*pl, was) <= tol_ ? std::optional(was) : crossing(poly, *pl, was);
      if (p) break;
    }
    if (!p && on_edge) p = was;
    if (!p) {  // its place along its host, as a fraction of the host's length
      const std::vector<Vec3>& then = s_.edge(e).polyline;
      p = kernel::polyline_point_at(poly, kernel::arc_length_at(then, was) / kernel::polyline_length(then));
    }
    if (std::min(kernel::distance(*p, poly.front()), kernel::distance(*p, poly.back())) <= tol_)
      return fmt::format("parasite vertex {} falls on an end of its host edge {} on the variant", v.value(), e.value());
    t_.split_edge(e, *p);
    return {};
  }

  /// split_face: a chord (or a bridge between two loops) along the parasite edge's path.
  Refusal split_face(const VtRecord& r) {
    const AFaceId f(r.host.id);
    if (!t_.face(f).alive) return fmt::format("face {} is not there to split", f.value());
    const AEdge& pe = s_.edge(AEdgeId(r.virtual_id));
    std::vector<Vec3> path = followed(pe);
    if (!(t_.face(f).surface == s_.face(f).surface))
      for (Vec3& q : path) q = onto_surface(t_.face(f).surface, q);
    if (Refusal no = on_surface(t_.face(f).surface, path, s_.face(f).surface, pe.polyline, r.virtual_id)) return no;
    t_.split_face(f, pe.start, pe.end, std::vector<Vec3>(path.begin() + 1, path.end() - 1));
    return {};
  }

  /// imprint_loop: the ring of its parasite edges, broken at its parasite vertices.
  Refusal imprint(std::span<const VtRecord> rs) {
    const AFaceId f(rs.front().host.id);
    if (!t_.face(f).alive) return fmt::format("face {} is not there to split", f.value());
    std::vector<Vec3> was, ring;
    std::vector<std::size_t> breaks;
    for (const VtRecord& x : rs)
      if (x.virtual_dim == 1) {
        const auto& poly = s_.edge(AEdgeId(x.virtual_id)).polyline;
        breaks.push_back(was.size());
        was.insert(was.end(), poly.begin(), poly.end() - 1);
      }
    const bool same = t_.face(f).surface == s_.face(f).surface;
    for (const Vec3& q : was) ring.push_back(same ? q : onto_surface(t_.face(f).surface, q));
    if (Refusal no = on_surface(t_.face(f).surface, ring, s_.face(f).surface, was, rs.front().virtual_id)) return no;
    t_.imprint_loop(f, ring, breaks);
    return {};
  }

  Refusal orphan_edge(const VtRecord& r) {
    const AEdge& oe = s_.edge(AEdgeId(r.virtual_id));
    const std::vector<Vec3> path = followed(oe);
    t_.add_orphan_edge(oe.start, oe.end, std::vector<Vec3>(path.begin() + 1, path.end() - 1));
    return {};
  }

  /// split_body: each parasite face's loops as they were made (the edges later splits cut
  /// into subsets read back as the edge they came from) on its surface on the variant.
  Refusal split_body(std::span<const VtRecord> rs) {
    const ABodyId b(rs.front().host.id);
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
        if (!loop) return fmt::format("parasite face {}: an edge of its loops has no ancestor on the variant", x.virtual_id);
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
    if (!t_.body(b).alive) return fmt::format("body {} is not there to split", b.value());
    if (!t_.separates(b, pieces)) return fmt::format("the cutting pieces no longer separate body {}", b.value());
    t_.split_body(b, std::move(pieces));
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
      if (d >= t_.face_count() || !kernel::same_surface(design.surface, was, 1e-9, tol_)) continue;
      if (kernel::same_surface(t_.face(AFaceId(d)).surface, was, 1e-9, tol_)) break;
      now = t_.face(AFaceId(d)).surface;
      if (auto* pl = std::get_if<kernel::Plane>(&now); pl && kernel::dot(pl->normal, std::get<kernel::Plane>(was).normal) < 0)
        pl->normal = -1.0 * pl->normal;
      break;
    }
    return surface_.emplace(pf, now).first->second;
  }

  /// A stored edge's polyline on the variant: its ends where the variant has them, every point
  /// between moved by the blend of their moves (by arc length).
  std::vector<Vec3> followed(const AEdge& e) const {
    const Vec3 da = t_.vertex(e.start).point - s_.vertex(e.start).point, db = t_.vertex(e.end).point - s_.vertex(e.end).point;
    if (da == Vec3{} && db == Vec3{}) return e.polyline;
    const double length = kernel::polyline_length(e.polyline);
    std::vector<Vec3> out;
    double at = 0;
    for (std::size_t i = 0; i < e.polyline.size(); ++i) {
      if (i > 0) at += kernel::distance(e.polyline[i - 1], e.polyline[i]);
      const double w = length > 0 ? at / length : 0;
      out.push_back(e.polyline[i] + (1 - w) * da + w * db);
    }
    out.front() = t_.vertex(e.start).point, out.back() = t_.vertex(e.end).point;
    return out;
  }

  /// A loop as the operation that made it saw it: edges the topology did not hold yet (made
  /// by later splits) become the edge they are subsets of, a run of them one edge.
  std::optional<ALoop> as_made(const ALoop& l) const {
    const std::size_t existing = t_.edge_count();
    ALoop out;
    for (const AOrientedEdge& oe : l.edges) {
      AEdgeId e = oe.edge;
      while (e.value() >= existing) {
        const AEdge& x = s_.edge(e);
        if (x.kind != Kind::Subset || x.host.dim != 1 || x.host.design) return std::nullopt;
        e = AEdgeId(x.host.id);
      }
      if (out.edges.empty() || !(out.edges.back() == AOrientedEdge{e, oe.sense})) out.edges.push_back({e, oe.sense});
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
    const bool measurable = off_surface(surface, Vec3{}).has_value();
    if (!measurable && (!kernel::same_surface(surface, stored_surface, 1e-9, tol_) || points.size() != stored_points.size()))
      return fmt::format("virtual entity {} lies on a {} that moved", entity, kernel::surface_kind(surface));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = measurable ? *off_surface(surface, points[i]) : kernel::distance(points[i], stored_points[i]);
      if (d > slack + tol_)
        return fmt::format("virtual entity {} is {:.3g} off its {} on the variant", entity, d, kernel::surface_kind(surface));
    }
    return {};
  }

  const AnalysisTopology& s_;
  AnalysisTopology& t_;
  double tol_;
  std::map<AVertexId, std::vector<AFaceId>> pieces_at_;  // stored vertex -> the cutting pieces through it
  std::map<AEdgeId, std::vector<AFaceId>> faces_at_;     // stored edge -> the alive stored faces using it
  std::map<AFaceId, kernel::Surface> surface_;            // cutting piece -> its surface on the variant
};

Diagnostic refused(std::string why) { return {"not_carried", "decomposition not carried forward: " + std::move(why), {}}; }

}  // namespace

Expected<AnalysisTopology> carry_forward(const AnalysisTopology& stored, const kernel::Model& variant, double tol) {
  AnalysisTopology t = AnalysisTopology::from_design(variant);
  // The operations name their hosts by index: the variant's design topology must have the
  // stored design's entities, as many of each (their boundaries are compared at the end).
  const AnalysisTopology::Parts a = stored.parts();
  auto designed = [](const auto& v) { return std::count_if(v.begin(), v.end(), [](const auto& x) { return x.host.design; }); };
  const std::array<std::ptrdiff_t, 4> was{designed(a.vertices), designed(a.edges), designed(a.faces), designed(a.bodies)};
  const std::array<std::size_t, 4> is{t.vertex_count(), t.edge_count(), t.face_count(), t.body_count()};
  static constexpr std::array<const char*, 4> kinds{"vertices", "edges", "faces", "bodies"};
  for (int d = 0; d < 4; ++d)
    if (static_cast<std::size_t>(was[d]) != is[d])
      return refused(fmt::format("the stored design has {} {}, the variant {}", was[d], kinds[d], is[d]));
  const auto& history = stored.history();
  Replay replay(stored, t, tol);
  for (std::size_t i = 0; i < history.size();) {
    std::size_t j = i;
    while (j < history.size() && history[j].operation == history[i].operation) ++j;
    const std::span<const VtRecord> rs(history.data() + i, j - i);
    const std::size_t before = t.history().size();
    Refusal no;
    try {
      no = replay.operation(rs);
    } catch (const ContractError& e) {  // the operator's own precondition, on the variant's geometry
      no = e.what();
    }
    const VtRecord& r = rs.front();
    if (!no && !std::equal(rs.begin(), rs.end(), t.history().begin() + static_cast<std::ptrdiff_t>(before), t.history().end()))
      no = "it made other entities than the stored ones";
    if (no)
      return refused(fmt::format("operation {} ({} of {} {}): {}", r.operation, to_string(r.kind), r.host.dim < 0 ? "no" : "entity",
                                 r.host.dim < 0 ? 0 : r.host.id, *no));
    i = j;
  }
  if (std::string gap = structure_gap(stored, t); !gap.empty()) return refused(gap);
  return t;
}

}  // namespace vtm::vt
