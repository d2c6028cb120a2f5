// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vt/analysis_topology.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <unordered_map>

#include "kernel/error.h"
#include "kernel/planar_geometry.h"
#include "kernel/union_find.h"

namespace vtm::vt {
namespace {

using kernel::Sense;
using kernel::Vec3;

Sense flip(Sense s) { return s == Sense::Forward ? Sense::Reversed : Sense::Forward; }

template <class T, class IdT>
const T& checked(const std::vector<T>& v, IdT id, const char* what) {
  VTM_REQUIRE(id.valid() && id.value() < v.size(), std::string("AnalysisTopology: invalid ") + what + " id");
  return v[id.value()];
}

/// Parameter of the closest point of the polyline to p: (segment index, point).
std::pair<std::size_t, Vec3> closest_on_polyline(const std::vector<Vec3>& poly, Vec3 p) {
  std::size_t best_i = 0;
  Vec3 best = poly.front();
  double best_d = 1e300;
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const Vec3 a = poly[i], d = poly[i + 1] - a;
    const double len2 = kernel::dot(d, d);
    const double t = len2 > 0 ? std::clamp(kernel::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    const Vec3 q = a + t * d;
    if (kernel::distance(p, q) < best_d) best_d = kernel::distance(p, q), best_i = i, best = q;
  }
  return {best_i, best};
}


}  // namespace

// --- construction ---------------------------------------------------------------------------

AVertexId AnalysisTopology::add_vertex(AVertex v) {
  vertices_.push_back(std::move(v));
  return AVertexId(static_cast<std::uint32_t>(vertices_.size() - 1));
}
AEdgeId AnalysisTopology::add_edge(AEdge e) {
  edges_.push_back(std::move(e));
  users_.emplace_back();
  return AEdgeId(static_cast<std::uint32_t>(edges_.size() - 1));
}
AFaceId AnalysisTopology::add_face(AFace f) {
  const AFaceId id(static_cast<std::uint32_t>(faces_.size()));
  for (const ALoop& l : f.loops)
    for (const AOrientedEdge& oe : l.edges) users_.at(oe.edge.value()).push_back(id);
  faces_.push_back(std::move(f));
  return id;
}
ABodyId AnalysisTopology::add_body(ABody b) {
  bodies_.push_back(std::move(b));
  return ABodyId(static_cast<std::uint32_t>(bodies_.size() - 1));
}
void AnalysisTopology::record(VtOperation kind, int dim, std::uint32_t id, Host host, int orientation) {
  history_.push_back({operations_, kind, dim, id, host, orientation});
}

AnalysisTopology AnalysisTopology::from_design(const kernel::Model& m) {
  AnalysisTopology t;
  for (kernel::VertexId v : m.vertices()) t.add_vertex({m.vertex(v).point, Kind::Original, {0, v.value(), true}, true});
  for (kernel::EdgeId e : m.edges()) {
    const kernel::Edge& ed = m.edge(e);
    t.add_edge({AVertexId(ed.start.value()), AVertexId(ed.end.value()), ed.polyline, Kind::Original, {1, e.value(), true}, true});
  }
  for (kernel::FaceId f : m.faces()) {
    const kernel::Face& fc = m.face(f);
    AFace af;
    for (kernel::LoopId l : fc.loops) {
      ALoop al;
      for (const kernel::OrientedEdge& oe : m.loop(l).edges) al.edges.push_back({AEdgeId(oe.edge.value()), oe.sense});
      af.loops.push_back(std::move(al));
    }
    af.cells = {ABodyId(m.shell(fc.shell).body.value()), ABodyId()};
    af.surface = fc.surface;
    af.sense = fc.sense;
    af.host = {2, f.value(), true};
    t.add_face(std::move(af));
  }
  for (kernel::BodyId b : m.bodies()) {
    ABody ab;
    ab.host = {3, b.value(), true};
    for (kernel::ShellId s : m.body(b).shells)
      for (const kernel::OrientedFace& of : m.shell(s).faces) ab.faces.push_back({AFaceId(of.face.value()), Sense::Forward});
    std::sort(ab.faces.begin(), ab.faces.end(), [](const AOrientedFace& x, const AOrientedFace& y) { return x.face < y.face; });
    t.add_body(std::move(ab));
  }
  return t;
}

AnalysisTopology AnalysisTopology::from_parts(Parts p) {
  AnalysisTopology t;
  t.vertices_ = std::move(p.vertices);
  t.edges_ = std::move(p.edges);
  t.faces_ = std::move(p.faces);
  t.bodies_ = std::move(p.bodies);
  t.history_ = std::move(p.history);
  for (const VtRecord& r : t.history_) t.operations_ = std::max(t.operations_, r.operation);
  t.users_.assign(t.edges_.size(), {});
  for (const AEdge& e : t.edges_)
    VTM_REQUIRE(e.start.value() < t.vertices_.size() && e.end.value() < t.vertices_.size(), "from_parts: bad vertex id");
  for (const AFace& f : t.faces_) {
    for (const ALoop& l : f.loops)
      for (const AOrientedEdge& oe : l.edges) VTM_REQUIRE(oe.edge.value() < t.edges_.size(), "from_parts: bad edge id");
    for (ABodyId c : f.cells) VTM_REQUIRE(!c.valid() || c.value() < t.bodies_.size(), "from_parts: bad body id");
  }
  for (const ABody& b : t.bodies_)
    for (const AOrientedFace& of : b.faces) VTM_REQUIRE(of.face.value() < t.faces_.size(), "from_parts: bad face id");
  for (std::uint32_t f = 0; f < t.faces_.size(); ++f)
    for (const ALoop& l : t.faces_[f].loops)
      for (const AOrientedEdge& oe : l.edges) t.users_[oe.edge.value()].push_back(AFaceId(f));
  return t;
}

void AnalysisTopology::after_operation(const char* op) const {
  if (!checking_) return;
  const auto violations = check_valid();
  if (violations.empty()) return;
  std::string msg = std::string(op) + " left the analysis topology invalid: " + violations.front();
  if (violations.size() > 1) msg += " (and " + std::to_string(violations.size() - 1) + " more)";
  throw InvalidTopology(msg);
}

// --- queries --------------------------------------------------------------------------------

const AVertex& AnalysisTopology::vertex(AVertexId id) const { return checked(vertices_, id, "vertex"); }
const AEdge& AnalysisTopology::edge(AEdgeId id) const { return checked(edges_, id, "edge"); }
const AFace& AnalysisTopology::face(AFaceId id) const { return checked(faces_, id, "face"); }
const ABody& AnalysisTopology::body(ABodyId id) const { return checked(bodies_, id, "body"); }

template <class IdT, class T>
static std::vector<IdT> alive_ids(const std::vector<T>& v) {
  std::vector<IdT> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].alive) out.emplace_back(static_cast<std::uint32_t>(i));
  return out;
}
std::vector<AVertexId> AnalysisTopology::vertices() const { return alive_ids<AVertexId>(vertices_); }
std::vector<AEdgeId> AnalysisTopology::edges() const { return alive_ids<AEdgeId>(edges_); }
std::vector<AFaceId> AnalysisTopology::faces() const { return alive_ids<AFaceId>(faces_); }
std::vector<ABodyId> AnalysisTopology::bodies() const { return alive_ids<ABodyId>(bodies_); }

bool AnalysisTopology::uses(AFaceId f, AEdgeId e) const {
  for (const ALoop& l : faces_[f.value()].loops)
    for (const AOrientedEdge& oe : l.edges)
      if (oe.edge == e) return true;
  return false;
}

std::vector<AFaceId> AnalysisTopology::faces_of(AEdgeId e) const {
  VTM_REQUIRE(e.valid() && e.value() < users_.size(), "faces_of: invalid edge id");
  std::vector<AFaceId> out;
  for (AFaceId f : users_[e.value()])
    if (faces_[f.value()].alive && uses(f, e)) out.push_back(f);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<AEdgeId> AnalysisTopology::edges_of(AVertexId v) const {
  std::vector<AEdgeId> out;
  for (AEdgeId e : edges())
    if (edges_[e.value()].start == v || edges_[e.value()].end == v) out.push_back(e);
  return out;
}

AVertexId AnalysisTopology::start_of(const AOrientedEdge& oe) const {
  const AEdge& e = edge(oe.edge);
  return oe.sense == Sense::Forward ? e.start : e.end;
}
AVertexId AnalysisTopology::end_of(const AOrientedEdge& oe) const {
  const AEdge& e = edge(oe.edge);
  return oe.sense == Sense::Forward ? e.end : e.start;
}

Host AnalysisTopology::design_host(int dim, std::uint32_t id) const {
  Host h{dim, id, false};
  for (int guard = 0; guard < 1 << 20 && !h.design && h.dim >= 0; ++guard) {
    switch (h.dim) {
      case 0: h = vertex(AVertexId(h.id)).host; break;
      case 1: h = edge(AEdgeId(h.id)).host; break;
      case 2: h = face(AFaceId(h.id)).host; break;
      default: h = body(ABodyId(h.id)).host; break;
    }
  }
  return h;
}

// --- split operators -------------------------------------------------------------------------

void AnalysisTopology::replace_edge_in_loops(AEdgeId old, const std::vector<AEdgeId>& by) {
  for (AFaceId id : faces_of(old)) {
    AFace& f = faces_[id.value()];
    for (AEdgeId e : by) users_[e.value()].push_back(id);
    for (ALoop& l : f.loops) {
      std::vector<AOrientedEdge> out;
      for (const AOrientedEdge& oe : l.edges) {
        if (oe.edge != old) {
          out.push_back(oe);
          continue;
        }
        if (oe.sense == Sense::Forward)
          for (AEdgeId e : by) out.push_back({e, Sense::Forward});
        else
          for (auto it = by.rbegin(); it != by.rend(); ++it) out.push_back({*it, Sense::Reversed});
      }
      l.edges = std::move(out);
    }
  }
}

void AnalysisTopology::replace_face_in_bodies(AFaceId old, const std::vector<AFaceId>& by) {
  for (ABody& b : bodies_) {
    if (!b.alive) continue;
    std::vector<AOrientedFace> out;
    for (const AOrientedFace& of : b.faces) {
      if (of.face != old) {
        out.push_back(of);
        continue;
      }
      for (AFaceId f : by) out.push_back({f, of.sense});
    }
    std::sort(out.begin(), out.end(), [](const AOrientedFace& x, const AOrientedFace& y) { return x.face < y.face; });
    b.faces = std::move(out);
  }
}

SplitEdgeResult AnalysisTopology::split_edge(AEdgeId e, Vec3 p) {
  VTM_REQUIRE(edge(e).alive, "split_edge: edge " + std::to_string(e.value()) + " is not alive");
  const AEdge old = edge(e);
  auto [seg, q] = closest_on_polyline(old.polyline, p);
  // At a corner of the polyline (within 1e-6 of its length) the split is at the corner
  // itself: a point beside it would leave a sliver segment, a spurious facet.
  double length = 0;
  for (std::size_t i = 1; i < old.polyline.size(); ++i) length += kernel::distance(old.polyline[i - 1], old.polyline[i]);
  for (std::size_t i = 1; i + 1 < old.polyline.size(); ++i)
    if (kernel::distance(old.polyline[i], q) <= 1e-6 * length) {
      q = old.polyline[i];
      seg = i;  // first = polyline[0..i], second = polyline[i..]
    }
  VTM_REQUIRE(q != old.polyline.front() && q != old.polyline.back(),
              "split_edge: the point is at an end of edge " + std::to_string(e.value()));
  ++operations_;
  const AVertexId v = add_vertex({q, Kind::Parasite, {1, e.value(), false}, true});
  std::vector<Vec3> first(old.polyline.begin(), old.polyline.begin() + static_cast<std::ptrdiff_t>(seg) + 1);
  std::vector<Vec3> second(old.polyline.begin() + static_cast<std::ptrdiff_t>(seg) + 1, old.polyline.end());
  if (first.back() != q) first.push_back(q);
  if (second.front() != q) second.insert(second.begin(), q);
  const AEdgeId e1 = add_edge({old.start, v, first, Kind::Subset, {1, e.value(), false}, true});
  const AEdgeId e2 = add_edge({v, old.end, second, Kind::Subset, {1, e.value(), false}, true});
  edges_[e.value()].alive = false;
  replace_edge_in_loops(e, {e1, e2});
  record(VtOperation::SplitEdge, 0, v.value(), {1, e.value(), false}, +1);
  record(VtOperation::SplitEdge, 1, e1.value(), {1, e.value(), false}, +1);
  record(VtOperation::SplitEdge, 1, e2.value(), {1, e.value(), false}, +1);
  after_operation("split_edge");
  return {v, {e1, e2}};
}

/// How many times a closed polyline winds round a cylinder's axis.
static long winding_about(const kernel::Cylinder& c, const std::vector<Vec3>& ring) {
  const auto [u, v] = kernel::plane_axes(c.axis);
  double turn = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec3 p0 = ring[i] - c.origin, p1 = ring[(i + 1) % ring.size()] - c.origin;
    double d = std::atan2(kernel::dot(p1, v), kernel::dot(p1, u)) - std::atan2(kernel::dot(p0, v), kernel::dot(p0, u));
    while (d > std::numbers::pi) d -= 2 * std::numbers::pi;
    while (d <= -std::numbers::pi) d += 2 * std::numbers::pi;
    turn += d;
  }
  return std::lround(turn / (2 * std::numbers::pi));
}

bool AnalysisTopology::cylinder_cut_closes_disk(AFaceId f, AVertexId a, AVertexId b, const std::vector<Vec3>& path) const {
  const AFace& old = face(f);
  const auto* cylinder = std::get_if<kernel::Cylinder>(&old.surface);
  if (!cylinder || old.loops.size() < 2) return true;
  for (const ALoop& l : old.loops) {
    std::size_t ia = l.edges.size(), ib = l.edges.size();
    for (std::size_t k = 0; k < l.edges.size(); ++k) {
      if (start_of(l.edges[k]) == a) ia = k;
      if (start_of(l.edges[k]) == b) ib = k;
    }
    if (ia == l.edges.size() || ib == l.edges.size()) continue;
    // The two loops split_face would make, as points: round l from one end to the other,
    // then back along the cut.
    auto ring = [&](std::size_t from, std::size_t to, bool cut_forward) {
      std::vector<Vec3> pts;
      for (std::size_t k = from; k != to; k = (k + 1) % l.edges.size()) {
        const auto& poly = edge(l.edges[k].edge).polyline;
        if (l.edges[k].sense == Sense::Forward) pts.insert(pts.end(), poly.begin(), poly.end() - 1);
        else pts.insert(pts.end(), poly.rbegin(), poly.rend() - 1);
      }
      std::vector<Vec3> cut{vertex(a).point};
      cut.insert(cut.end(), path.begin(), path.end());
      cut.push_back(vertex(b).point);
      if (!cut_forward) std::reverse(cut.begin(), cut.end());
      pts.insert(pts.end(), cut.begin(), cut.end() - 1);
      return pts;
    };
    const long wa = winding_about(*cylinder, ring(ia, ib, false)), wb = winding_about(*cylinder, ring(ib, ia, true));
    return (wa == 0) != (wb == 0);
  }
  return true;  // a bridge between loops: not a split
}

SplitFaceResult AnalysisTopology::split_face(AFaceId f, AVertexId a, AVertexId b, std::vector<Vec3> path) {
  VTM_REQUIRE(face(f).alive, "split_face: face " + std::to_string(f.value()) + " is not alive");
  VTM_REQUIRE(a != b, "split_face: the parasite edge must join two distinct vertices");
  const AFace old = face(f);
  // The loop holding both vertices, and where each starts an oriented edge.
  std::size_t li = old.loops.size(), ia = 0, ib = 0;
  for (std::size_t l = 0; l < old.loops.size() && li == old.loops.size(); ++l) {
    int na = 0, nb = 0;
    for (std::size_t k = 0; k < old.loops[l].edges.size(); ++k) {
      if (start_of(old.loops[l].edges[k]) == a) ia = k, ++na;
      if (start_of(old.loops[l].edges[k]) == b) ib = k, ++nb;
    }
    VTM_REQUIRE(na <= 1 && nb <= 1, "split_face: a vertex occurs twice on a loop of face " + std::to_string(f.value()));
    if (na == 1 && nb == 1) li = l;
  }
  if (li == old.loops.size()) return bridge_loops(f, a, b, std::move(path));
  const auto* plane = std::get_if<kernel::Plane>(&old.surface);
  const auto* cylinder = std::get_if<kernel::Cylinder>(&old.surface);
  VTM_REQUIRE(li == 0 || plane || cylinder, "split_face: the vertices lie on an inner loop of face " + std::to_string(f.value()) +
                                                 ", which is neither planar nor cylindrical");
  VTM_REQUIRE(old.loops.size() == 1 || plane || cylinder,
              "split_face: a face with several loops that is neither planar nor cylindrical cannot be split");
  ++operations_;
  path.insert(path.begin(), vertex(a).point);
  path.push_back(vertex(b).point);
  const AEdgeId p = add_edge({a, b, path, Kind::Parasite, {2, f.value(), false}, true});
  // Loop B: from b round to a, then the parasite edge a -> b (Forward).
  // Loop A: from a round to b, then the parasite edge back, b -> a (Reversed).
  const auto& L = old.loops[li].edges;
  ALoop loop_a, loop_b;
  for (std::size_t k = ia; k != ib; k = (k + 1) % L.size()) loop_a.edges.push_back(L[k]);
  loop_a.edges.push_back({p, Sense::Reversed});
  for (std::size_t k = ib; k != ia; k = (k + 1) % L.size()) loop_b.edges.push_back(L[k]);
  loop_b.edges.push_back({p, Sense::Forward});

  auto points_of = [&](const ALoop& loop) {
    std::vector<Vec3> ring;
    for (const AOrientedEdge& oe : loop.edges) {
      const auto& poly = edge(oe.edge).polyline;
      if (oe.sense == Sense::Forward) ring.insert(ring.end(), poly.begin(), poly.end() - 1);
      else ring.insert(ring.end(), poly.rbegin(), poly.rend() - 1);
    }
    return ring;
  };
  AFace fb{{loop_b}, old.cells, old.surface, old.sense, Kind::Subset, {2, f.value(), false}, true};
  AFace fa{{loop_a}, old.cells, old.surface, old.sense, Kind::Subset, {2, f.value(), false}, true};
  if (old.loops.size() > 1) {
    // Which of the two new loops closes off a disk, the other side keeping the rest of f:
    // on a plane the one turning the way f's outer loop turns (a chord of the outer loop
    // makes two, and the other loops go where they lie); on a cylinder the one that does not
    // wind round the axis (the other runs round it as the loop it came from did).
    std::optional<bool> disk_is_b;  // unset: a chord of a plane's outer loop
    if (plane) {
      const auto [u, v] = kernel::plane_axes(plane->normal);
      auto area = [&](const std::vector<Vec3>& ring) {
        kernel::Loop2 flat;
        for (const Vec3& q : ring) flat.push_back({kernel::dot(q, u), kernel::dot(q, v)});
        return kernel::signed_area(flat);
      };
      if (li != 0) disk_is_b = (area(points_of(loop_b)) > 0) == (area(points_of(old.loops[0])) > 0);
    } else {
      const long wa = winding_about(*cylinder, points_of(loop_a)), wb = winding_about(*cylinder, points_of(loop_b));
      VTM_REQUIRE((wa == 0) != (wb == 0), "split_face: the cut on cylindrical face " + std::to_string(f.value()) +
                                              " closes off no disk (or two)");
      disk_is_b = wb == 0;
    }
    if (!disk_is_b) {
      for (std::size_t l = 1; l < old.loops.size(); ++l) {
        const Vec3 probe = vertex(start_of(old.loops[l].edges[0])).point;
        (kernel::ring_contains(points_of(fb.loops[0]), probe, plane->normal) ? fb : fa).loops.push_back(old.loops[l]);
      }
    } else {
      AFace& disk = *disk_is_b ? fb : fa;
      AFace& rest = *disk_is_b ? fa : fb;
      // The rest keeps f's loops in their order, the new loop in place of the one cut.
      ALoop cut = rest.loops[0];
      rest.loops.clear();
      for (std::size_t l = 0; l < old.loops.size(); ++l) {
        if (l == li) {
          rest.loops.push_back(cut);
          continue;
        }
        const Vec3 probe = vertex(start_of(old.loops[l].edges[0])).point;
        const bool inside = plane && l != 0 && kernel::ring_contains(points_of(disk.loops[0]), probe, plane->normal);
        (inside ? disk : rest).loops.push_back(old.loops[l]);
      }
    }
  }
  const AFaceId f0 = add_face(std::move(fb));
  const AFaceId f1 = add_face(std::move(fa));
  faces_[f.value()].alive = false;
  replace_face_in_bodies(f, {f0, f1});
  record(VtOperation::SplitFace, 1, p.value(), {2, f.value(), false}, +1);
  record(VtOperation::SplitFace, 2, f0.value(), {2, f.value(), false}, +1);
  record(VtOperation::SplitFace, 2, f1.value(), {2, f.value(), false}, +1);
  after_operation("split_face");
  return {p, {f0, f1}};
}

SplitFaceResult AnalysisTopology::bridge_loops(AFaceId f, AVertexId a, AVertexId b, std::vector<Vec3> path) {
  const AFace old = face(f);
  auto locate = [&](AVertexId v) {
    for (std::size_t l = 0; l < old.loops.size(); ++l)
      for (std::size_t k = 0; k < old.loops[l].edges.size(); ++k)
        if (start_of(old.loops[l].edges[k]) == v) return std::pair(l, k);
    throw ContractError("split_face: vertex " + std::to_string(v.value()) + " is on no loop of face " + std::to_string(f.value()));
  };
  const auto [la, ka] = locate(a);
  const auto [lb, kb] = locate(b);
  VTM_REQUIRE(la != lb, "split_face: bridge_loops needs two loops");
  ++operations_;
  path.insert(path.begin(), vertex(a).point);
  path.push_back(vertex(b).point);
  const AEdgeId p = add_edge({a, b, path, Kind::Parasite, {2, f.value(), false}, true});
  // One loop: round loop A from a back to a, across to b, round loop B back to b, back to a.
  ALoop merged;
  const auto& A = old.loops[la].edges;
  const auto& B = old.loops[lb].edges;
  for (std::size_t i = 0; i < A.size(); ++i) merged.edges.push_back(A[(ka + i) % A.size()]);
  merged.edges.push_back({p, Sense::Forward});
  for (std::size_t i = 0; i < B.size(); ++i) merged.edges.push_back(B[(kb + i) % B.size()]);
  merged.edges.push_back({p, Sense::Reversed});
  AFace nf{{}, old.cells, old.surface, old.sense, Kind::Subset, {2, f.value(), false}, true};
  const std::size_t keep = std::min(la, lb);
  for (std::size_t l = 0; l < old.loops.size(); ++l) {
    if (l == keep) nf.loops.push_back(merged);
    else if (l != la && l != lb) nf.loops.push_back(old.loops[l]);
  }
  const AFaceId id = add_face(std::move(nf));
  faces_[f.value()].alive = false;
  replace_face_in_bodies(f, {id});
  record(VtOperation::SplitFace, 1, p.value(), {2, f.value(), false}, +1);
  record(VtOperation::SplitFace, 2, id.value(), {2, f.value(), false}, +1);
  after_operation("split_face (bridge)");
  return {p, {id, AFaceId()}};
}

SplitBodyResult AnalysisTopology::split_body(ABodyId b, std::vector<AOrientedEdge> loop, kernel::Surface surface) {
  return split_body(b, std::vector<CutPiece>{CutPiece{{ALoop{std::move(loop)}}, std::move(surface)}});
}

AnalysisTopology::ImprintResult AnalysisTopology::imprint_loop(AFaceId f, const std::vector<Vec3>& ring,
                                                              const std::vector<std::size_t>& breaks) {
  VTM_REQUIRE(face(f).alive, "imprint_loop: face " + std::to_string(f.value()) + " is not alive");
  const auto* plane = std::get_if<kernel::Plane>(&face(f).surface);
  const auto* cylinder = std::get_if<kernel::Cylinder>(&face(f).surface);
  VTM_REQUIRE(plane || cylinder, "imprint_loop: face " + std::to_string(f.value()) + " is neither planar nor cylindrical");
  VTM_REQUIRE(ring.size() >= 3 && !breaks.empty() && std::is_sorted(breaks.begin(), breaks.end()) &&
                  breaks.back() < ring.size(),
              "imprint_loop: needs a ring of 3 or more points and sorted break indices");
  const AFace old = face(f);
  ++operations_;
  ImprintResult r;
  for (std::size_t k : breaks) r.vertices.push_back(add_vertex({ring[k], Kind::Parasite, {2, f.value(), false}, true}));
  ALoop inner_side;  // the ring, counter-clockwise: the outer loop of the inside subset
  for (std::size_t k = 0; k < breaks.size(); ++k) {
    const std::size_t from = breaks[k], to = breaks[(k + 1) % breaks.size()];
    std::vector<Vec3> poly{ring[from]};
    for (std::size_t i = (from + 1) % ring.size(); i != to; i = (i + 1) % ring.size()) poly.push_back(ring[i]);
    poly.push_back(ring[to]);
    const AEdgeId e = add_edge({r.vertices[k], r.vertices[(k + 1) % breaks.size()], poly, Kind::Parasite, {2, f.value(), false}, true});
    r.edges.push_back(e);
    inner_side.edges.push_back({e, Sense::Forward});
  }
  ALoop outer_side;  // the same ring, clockwise: an inner loop of the outside subset
  for (auto it = inner_side.edges.rbegin(); it != inner_side.edges.rend(); ++it) outer_side.edges.push_back({it->edge, Sense::Reversed});
  AFace in{{inner_side}, old.cells, old.surface, old.sense, Kind::Subset, {2, f.value(), false}, true};
  AFace out{{old.loops[0]}, old.cells, old.surface, old.sense, Kind::Subset, {2, f.value(), false}, true};
  if (plane) {
    for (std::size_t l = 1; l < old.loops.size(); ++l) {
      const Vec3 probe = vertex(start_of(old.loops[l].edges[0])).point;
      (kernel::ring_contains(ring, probe, plane->normal) ? in : out).loops.push_back(old.loops[l]);
    }
  } else {
    // A ring round a cylinder separates its loops by their height along the axis: the inside
    // subset holds those on the ring's left (seen from the surface's outer side).
    // The face's outer side: the surface's normal, turned round on a face of reversed sense
    // (a hole's wall faces its axis).
    const Vec3 tangent = ring[1] - ring[0];
    const Vec3 outward = (old.sense == Sense::Reversed ? -1.0 : 1.0) * kernel::surface_normal(old.surface, ring[0]);
    const Vec3 left = kernel::cross(outward, tangent);
    const double side = kernel::dot(left, cylinder->axis) > 0 ? 1 : -1;
    out.loops.clear();
    for (const ALoop& l : old.loops) {
      const double h = kernel::dot(vertex(start_of(l.edges[0])).point - ring[0], cylinder->axis) * side;
      VTM_REQUIRE(std::abs(h) > 0, "imprint_loop: a loop of face " + std::to_string(f.value()) + " meets the ring");
      (h > 0 ? in : out).loops.push_back(l);
    }
  }
  out.loops.push_back(outer_side);
  r.faces = {add_face(std::move(in)), add_face(std::move(out))};
  faces_[f.value()].alive = false;
  replace_face_in_bodies(f, {r.faces[0], r.faces[1]});
  for (AVertexId v : r.vertices) record(VtOperation::SplitFace, 0, v.value(), {2, f.value(), false}, +1);
  for (AEdgeId e : r.edges) record(VtOperation::SplitFace, 1, e.value(), {2, f.value(), false}, +1);
  for (AFaceId x : r.faces) record(VtOperation::SplitFace, 2, x.value(), {2, f.value(), false}, +1);
  after_operation("imprint_loop");
  return r;
}

AEdgeId AnalysisTopology::add_orphan_edge(AVertexId a, AVertexId b, std::vector<Vec3> path) {
  VTM_REQUIRE(a != b && vertex(a).alive && vertex(b).alive, "add_orphan_edge: needs two distinct alive vertices");
  ++operations_;
  path.insert(path.begin(), vertex(a).point);
  path.push_back(vertex(b).point);
  const AEdgeId e = add_edge({a, b, std::move(path), Kind::Orphan, {}, true});
  record(VtOperation::SplitBody, 1, e.value(), {}, +1);
  after_operation("add_orphan_edge");
  return e;
}

/// The sense of a cut piece's surface against its outer loop's (Newell) normal.
static Sense piece_sense(const AnalysisTopology& t, const CutPiece& piece) {
  Vec3 newell;
  for (const AOrientedEdge& oe : piece.loops.front().edges) {
    auto poly = t.edge(oe.edge).polyline;
    if (oe.sense == Sense::Reversed) std::reverse(poly.begin(), poly.end());
    for (std::size_t i = 0; i + 1 < poly.size(); ++i) newell = newell + kernel::cross(poly[i], poly[i + 1]);
  }
  const AEdge& first = t.edge(piece.loops.front().edges.front().edge);
  const Vec3 own = kernel::surface_normal(piece.surface, first.polyline.front());
  return kernel::dot(own, newell) < 0 ? Sense::Reversed : Sense::Forward;
}

std::vector<int> AnalysisTopology::sides_of_cut(ABodyId b, const std::vector<CutPiece>& pieces) const {
  // After the split each side is a closed shell: every edge used once each way. So two faces
  // meeting at an uncut edge lie on one side, and at an edge a piece runs along once, each
  // face lies on the side that sees the piece's loop run the other way. Nodes 0..n-1 are the
  // body's faces, n + k is piece k: its side is the one its loops (as given) bound outwards.
  const ABody& old = body(b);
  const std::size_t n = old.faces.size();
  struct Use {
    std::size_t node;
    Sense sense;  // as the shell runs along the edge
  };
  // Keyed by edge id; hashed (the result does not depend on the order the edges are visited).
  std::unordered_map<std::uint32_t, std::vector<Use>> faces_at, pieces_at;
  faces_at.reserve(4 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (const ALoop& l : face(old.faces[i].face).loops)
      for (const AOrientedEdge& oe : l.edges)
        faces_at[oe.edge.value()].push_back({i, old.faces[i].sense == Sense::Forward ? oe.sense : flip(oe.sense)});
  for (std::size_t k = 0; k < pieces.size(); ++k)
    for (const ALoop& loop : pieces[k].loops)
      for (const AOrientedEdge& oe : loop.edges) pieces_at[oe.edge.value()].push_back({n + k, oe.sense});
  kernel::ParityUnionFind sides(n + pieces.size());
  bool consistent = true;
  auto link = [&](const Use& x, const Use& y, int parity) {
    consistent = sides.unite(static_cast<std::uint32_t>(x.node), static_cast<std::uint32_t>(y.node), parity) && consistent;
  };
  for (const auto& [e, fs] : faces_at) {
    const auto p = pieces_at.find(e);
    if (p == pieces_at.end()) {
      for (const Use& u : fs) link(fs[0], u, 0);
    } else if (p->second.size() == 1 && fs.size() == 2 && fs[0].node != fs[1].node) {
      for (const Use& u : fs) link(p->second[0], u, u.sense == p->second[0].sense ? 1 : 0);
    }
    // An edge two pieces run along, or a seam of one face: no constraint.
  }
  for (const auto& [e, ps] : pieces_at)  // two pieces meeting at an edge inside the body
    if (ps.size() == 2 && !faces_at.count(e) && ps[0].node != ps[1].node) link(ps[0], ps[1], ps[0].sense == ps[1].sense ? 1 : 0);
  if (!consistent) return std::vector<int>(n, 0);  // no two closed shells: nothing separated
  // Face 0 is on side 0; a group tied to it by no constraint goes to side 1 as a whole.
  std::vector<int> side(n + pieces.size(), -1);
  std::map<std::uint32_t, int> flip_of;  // representative -> the side of parity 0
  for (std::size_t i = 0; i < n + pieces.size(); ++i) {
    int parity = 0;
    const std::uint32_t root = sides.find(static_cast<std::uint32_t>(i), parity);
    // A piece tied to no face, directly or through other pieces, cuts nothing of b.
    if (i >= n && !flip_of.count(root)) return std::vector<int>(n, 0);
    const auto [it, fresh] = flip_of.try_emplace(root, i == 0 ? parity : 1 ^ parity);
    side[i] = it->second ^ parity;
  }
  // Each side with the pieces must be a closed shell, every edge used once each way: a sheet
  // whose pieces meet at an edge of the body's faces would leave one side pinched there (the
  // edge in four of its faces).
  std::unordered_map<std::uint64_t, std::pair<int, int>> uses;  // 2 x edge + side -> forward, reversed
  uses.reserve(2 * faces_at.size());
  for (const auto& [e, fs] : faces_at)
    for (const Use& u : fs) {
      auto& c = uses[2 * std::uint64_t{e} + static_cast<std::uint64_t>(side[u.node])];
      ++(u.sense == Sense::Forward ? c.first : c.second);
    }
  for (const auto& [e, ps] : pieces_at)
    for (const Use& u : ps)
      for (int s : {0, 1}) {  // a piece bounds both sides, outwards from side[piece]
        auto& c = uses[2 * std::uint64_t{e} + static_cast<std::uint64_t>(s)];
        ++((u.sense == Sense::Forward) == (s == side[u.node]) ? c.first : c.second);
      }
  for (const auto& [key, c] : uses)
    if (c.first != 1 || c.second != 1) return std::vector<int>(n, 0);
  side.resize(n);
  return side;
}

bool AnalysisTopology::separates(ABodyId b, const std::vector<CutPiece>& pieces) const {
  if (!body(b).alive || pieces.empty()) return false;
  const auto side = sides_of_cut(b, pieces);
  return std::count(side.begin(), side.end(), 1) > 0;
}

SplitBodyResult AnalysisTopology::split_body(ABodyId b, std::vector<CutPiece> pieces) {
  VTM_REQUIRE(body(b).alive, "split_body: body " + std::to_string(b.value()) + " is not alive");
  VTM_REQUIRE(!pieces.empty(), "split_body: no cutting piece");
  for (const CutPiece& piece : pieces) {
    VTM_REQUIRE(!piece.loops.empty(), "split_body: a cutting piece has no loop");
    for (const ALoop& loop : piece.loops) {
      const auto& L = loop.edges;
      VTM_REQUIRE(!L.empty(), "split_body: empty cutting loop");
      for (std::size_t k = 0; k < L.size(); ++k)
        VTM_REQUIRE(edge(L[k].edge).alive && end_of(L[k]) == start_of(L[(k + 1) % L.size()]),
                    "split_body: a cutting loop is not a closed chain of alive edges");
    }
  }
  const ABody old = body(b);
  std::map<AEdgeId, std::vector<std::size_t>> users;  // edge -> indices into old.faces
  for (std::size_t i = 0; i < old.faces.size(); ++i)
    for (const ALoop& l : face(old.faces[i].face).loops)
      for (const AOrientedEdge& oe : l.edges) users[oe.edge].push_back(i);
  const std::vector<int> side = sides_of_cut(b, pieces);
  VTM_REQUIRE(std::count(side.begin(), side.end(), 1) > 0,
              "split_body: the cutting sheet does not separate the faces of body " + std::to_string(b.value()));

  // Orientation of each piece: in the closed shell of side 0 plus the pieces, every edge is
  // used once each way. A side-0 face sharing an edge with the piece fixes its sense; so does
  // a side-1 face (which sees the piece the other way round), or a piece oriented already
  // (a piece between other pieces and side-1 faces only).
  std::vector<std::optional<bool>> fwd(pieces.size());
  auto sense_in = [&](std::size_t k, AEdgeId e) -> std::optional<Sense> {
    for (const ALoop& loop : pieces[k].loops)
      for (const AOrientedEdge& pe : loop.edges)
        if (pe.edge == e) return pe.sense;
    return std::nullopt;
  };
  for (std::size_t k = 0; k < pieces.size(); ++k)
    for (const ALoop& loop : pieces[k].loops)
      for (const AOrientedEdge& pe : loop.edges)
        for (std::size_t i : users[pe.edge])
          for (const ALoop& l : face(old.faces[i].face).loops)
            for (const AOrientedEdge& oe : l.edges)
              if (!fwd[k] && oe.edge == pe.edge) {
                const Sense used = old.faces[i].sense == Sense::Forward ? oe.sense : flip(oe.sense);
                fwd[k] = side[i] == 0 ? used != pe.sense : used == pe.sense;
              }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = 0; k < pieces.size(); ++k)
      for (std::size_t j = 0; j < pieces.size() && !fwd[k]; ++j) {
        if (j == k || !fwd[j]) continue;
        for (const ALoop& loop : pieces[k].loops)
          for (const AOrientedEdge& pe : loop.edges)
            if (const auto other = sense_in(j, pe.edge); other && !fwd[k]) {
              // In side 0, piece j runs along e as `other` (flipped if j is reversed there);
              // piece k must run the other way.
              const Sense j_in_side0 = *fwd[j] ? *other : flip(*other);
              fwd[k] = pe.sense != j_in_side0;
              changed = true;
            }
      }
  }
  std::vector<bool> forward_in_side0;
  for (const auto& f : fwd) {
    VTM_REQUIRE(f.has_value(), "split_body: a cutting piece touches no face of body " + std::to_string(b.value()) +
                                   " and no other piece");
    forward_in_side0.push_back(*f);
  }

  ++operations_;
  std::vector<AFaceId> pfs;
  for (const CutPiece& piece : pieces) {
    const Sense sense = piece_sense(*this, piece);
    pfs.push_back(add_face({piece.loops, {}, piece.surface, sense, Kind::Parasite, {3, b.value(), false}, true}));
  }
  ABody b0{{}, Kind::Subset, {3, b.value(), false}, true}, b1 = b0;
  for (std::size_t i = 0; i < old.faces.size(); ++i) (side[i] == 0 ? b0 : b1).faces.push_back(old.faces[i]);
  const ABodyId id0(static_cast<std::uint32_t>(bodies_.size())), id1(static_cast<std::uint32_t>(bodies_.size() + 1));
  for (std::size_t k = 0; k < pfs.size(); ++k) {
    b0.faces.push_back({pfs[k], forward_in_side0[k] ? Sense::Forward : Sense::Reversed});
    b1.faces.push_back({pfs[k], forward_in_side0[k] ? Sense::Reversed : Sense::Forward});
    faces_[pfs[k].value()].cells = forward_in_side0[k] ? std::array{id0, id1} : std::array{id1, id0};
  }
  add_body(std::move(b0));
  add_body(std::move(b1));
  bodies_[b.value()].alive = false;
  for (std::size_t i = 0; i < old.faces.size(); ++i)
    for (ABodyId& c : faces_[old.faces[i].face.value()].cells)
      if (c == b) c = side[i] == 0 ? id0 : id1;
  for (AFaceId pf : pfs) record(VtOperation::SplitBody, 2, pf.value(), {3, b.value(), false}, +1);
  record(VtOperation::SplitBody, 3, id0.value(), {3, b.value(), false}, +1);
  record(VtOperation::SplitBody, 3, id1.value(), {3, b.value(), false}, +1);
  const ABodyId first = faces_[pfs[0].value()].cells[0];
  after_operation("split_body");
  return {pfs[0], pfs, {first, first == id0 ? id1 : id0}};
}

}  // namespace vtm::vt

namespace vtm::vt {
namespace {

/// An entity's structure: everything but its geometry; a dead entity (a tombstone) by kind,
/// host and liveness only.
template <class E>
bool same_identity(const E& a, const E& b) {
  return a.kind == b.kind && a.host == b.host && a.alive == b.alive;
}
bool same_structure(const AVertex& a, const AVertex& b) { return same_identity(a, b); }
bool same_structure(const AEdge& a, const AEdge& b) {
  return same_identity(a, b) && (!a.alive || (a.start == b.start && a.end == b.end));
}
bool same_structure(const AFace& a, const AFace& b) {
  return same_identity(a, b) &&
         (!a.alive || (a.loops == b.loops && a.cells == b.cells && a.sense == b.sense && a.surface.index() == b.surface.index()));
}
bool same_structure(const ABody& a, const ABody& b) { return same_identity(a, b) && (!a.alive || a.faces == b.faces); }

template <class T>
std::string first_difference(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  if (a.size() != b.size())
    return "the first topology has " + std::to_string(a.size()) + " " + what + ", the second " + std::to_string(b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_structure(a[i], b[i])) return std::string("analysis ") + what + " " + std::to_string(i) + " differs in kind, host or boundary";
  return {};
}

}  // namespace

std::string structure_gap(const AnalysisTopology& x, const AnalysisTopology& y) {
  const AnalysisTopology::Parts a = x.parts(), b = y.parts();
  for (std::string gap : {first_difference(a.vertices, b.vertices, "vertices"), first_difference(a.edges, b.edges, "edges"),
                          first_difference(a.faces, b.faces, "faces"), first_difference(a.bodies, b.bodies, "bodies")})
    if (!gap.empty()) return gap;
  return {};
}

}  // namespace vtm::vt
