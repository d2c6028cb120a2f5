// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/projection_imprint.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "kernel/planar_geometry.h"
#include "reasoners/sheet_geometry.h"
#include "vt/translator.h"

namespace vtm::reasoners {
namespace {

using kernel::Point2;
using kernel::Vec3;
using vt::ABodyId;
using vt::AEdgeId;
using vt::AFaceId;
using vt::AnalysisTopology;
using vt::AVertexId;

/// A projected segment of a level edge; a_vertex / b_vertex: that end is an edge's end (a
/// vertex of the stack), where an imprinted path gets a vertex and a ring its breaks.
struct Segment2 {
  Point2 a, b;
  bool a_vertex = false, b_vertex = false;
  double lo[2], hi[2];  // bounding box
};

double cross2(Point2 p, Point2 q) { return p[0] * q[1] - p[1] * q[0]; }
Point2 sub(Point2 p, Point2 q) { return {p[0] - q[0], p[1] - q[1]}; }
Point2 lerp(Point2 p, Point2 q, double s) { return {p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])}; }
double dist2(Point2 p, Point2 q) { return std::hypot(p[0] - q[0], p[1] - q[1]); }

/// The alive level faces of the stack that no claimed cell bounds, ascending.
std::vector<AFaceId> level_faces(const AnalysisTopology& t, const std::vector<ABodyId>& stack,
                                 const std::set<ABodyId>& claimed, Vec3 d) {
  std::set<AFaceId> out;
  for (ABodyId c : stack) {
    if (!t.body(c).alive) continue;
    for (const vt::AOrientedFace& of : t.body(c).faces) {
      const vt::AFace& f = t.face(of.face);
      if (!f.alive || !is_level(t, of.face, d)) continue;
      if (std::any_of(f.cells.begin(), f.cells.end(), [&](ABodyId b) { return b.valid() && claimed.count(b); })) continue;
      out.insert(of.face);
    }
  }
  return {out.begin(), out.end()};
}

/// Every segment of every edge of the stack's level faces, projected into the frame.
std::vector<Segment2> projected_segments(const AnalysisTopology& t, const std::vector<AFaceId>& faces, const Frame& fr) {
  std::set<AEdgeId> seen;
  std::vector<Segment2> out;
  for (AFaceId f : faces)
    for (const vt::ALoop& l : t.face(f).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        if (!seen.insert(oe.edge).second) continue;
        const auto& poly = t.edge(oe.edge).polyline;
        for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
          Segment2 s{fr.to2(poly[i]), fr.to2(poly[i + 1]), i == 0, i + 2 == poly.size(), {}, {}};
          for (int k = 0; k < 2; ++k) s.lo[k] = std::min(s.a[k], s.b[k]), s.hi[k] = std::max(s.a[k], s.b[k]);
          out.push_back(s);
        }
      }
  return out;
}

/// A face in the frame: its loops and their segments.
struct FlatFace {
  kernel::Polygon2 poly;
  std::vector<std::pair<Point2, Point2>> boundary;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};

  double distance(Point2 q) const {
    double best = kernel::distance_to_loop(poly.outer, q);
    for (const kernel::Loop2& h : poly.holes) best = std::min(best, kernel::distance_to_loop(h, q));
    return best;
  }
};

FlatFace flat_face(const vt::Translator& tr, AFaceId f, const Frame& fr) {
  FlatFace out{face_polygon(tr, f, fr), {}};
  auto add = [&](const kernel::Loop2& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      out.boundary.emplace_back(ring[i], ring[(i + 1) % ring.size()]);
      for (int k = 0; k < 2; ++k) out.lo[k] = std::min(out.lo[k], ring[i][k]), out.hi[k] = std::max(out.hi[k], ring[i][k]);
    }
  };
  add(out.poly.outer);
  for (const kernel::Loop2& h : out.poly.holes) add(h);
  return out;
}

/// A piece of a projected segment inside a face, with whether each end is on its boundary.
struct Piece {
  Point2 a, b;
  bool a_boundary, b_boundary, a_vertex, b_vertex;
};

/// The parts of s strictly inside the face (farther than tol from its boundary along their
/// middle), split wherever s meets the boundary.
void inside_pieces(const Segment2& s, const FlatFace& ff, double tol, std::vector<Piece>& out) {
  const Point2 r = sub(s.b, s.a);
  const double len = std::hypot(r[0], r[1]);
  if (len <= tol) return;
  std::vector<double> at{0, 1};
  auto param_of = [&](Point2 q) { return ((q[0] - s.a[0]) * r[0] + (q[1] - s.a[1]) * r[1]) / (len * len); };
  for (const auto& [p, q] : ff.boundary) {
    const Point2 e = sub(q, p);
    const double elen = std::hypot(e[0], e[1]);
    const double denom = cross2(r, e);
    if (std::abs(denom) > 1e-12 * len * elen) {
      const double ts = cross2(sub(p, s.a), e) / denom, tc = cross2(sub(p, s.a), r) / denom;
      if (tc >= -tol / elen && tc <= 1 + tol / elen && ts > 0 && ts < 1) at.push_back(ts);
    }
    // Boundary points on s (a touching vertex, a collinear run's ends).
    for (Point2 x : {p, q}) {
      const double u = param_of(x);
      if (u > 0 && u < 1 && dist2(lerp(s.a, s.b, u), x) <= tol) at.push_back(u);
    }
  }
  std::sort(at.begin(), at.end());
  std::vector<double> cuts;
  for (double u : at)
    if (cuts.empty() || (u - cuts.back()) * len > tol) cuts.push_back(u);
  if (cuts.back() < 1) cuts.back() = 1;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const Point2 mid = lerp(s.a, s.b, 0.5 * (cuts[i] + cuts[i + 1]));
    if (ff.distance(mid) <= tol || !kernel::contains(ff.poly, mid)) continue;
    const Point2 a = lerp(s.a, s.b, cuts[i]), b = lerp(s.a, s.b, cuts[i + 1]);
    out.push_back({a, b, ff.distance(a) <= tol, ff.distance(b) <= tol, i == 0 && s.a_vertex,
                   i + 2 == cuts.size() && s.b_vertex});
  }
}

/// A chain of pieces: from a boundary point to a boundary point, or a closed ring.
struct Path {
  std::vector<Point2> points;
  std::vector<bool> vertex;  // per point: a projected vertex of the stack
  bool ring = false;
};

/// The pieces chained: paths between boundary points first (in the order of their first
/// piece), then rings. A chain that ends inside the face is dropped.
std::vector<Path> chain(const std::vector<Piece>& pieces, double tol) {
  struct Node {
    Point2 p;
    bool boundary = false, vertex = false;
    std::vector<std::size_t> pieces;
  };
  std::vector<Node> nodes;
  std::vector<std::array<std::size_t, 2>> ends;
  auto node_at = [&](Point2 p, bool boundary, bool vertex) {
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (dist2(nodes[i].p, p) <= tol) {
        nodes[i].boundary = nodes[i].boundary || boundary, nodes[i].vertex = nodes[i].vertex || vertex;
        return i;
      }
    nodes.push_back({p, boundary, vertex, {}});
    return nodes.size() - 1;
  };
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const std::size_t a = node_at(pieces[i].a, pieces[i].a_boundary, pieces[i].a_vertex);
    const std::size_t b = node_at(pieces[i].b, pieces[i].b_boundary, pieces[i].b_vertex);
    if (a == b) continue;
    ends.push_back({a, b});
    nodes[a].pieces.push_back(ends.size() - 1), nodes[b].pieces.push_back(ends.size() - 1);
  }
  std::vector<bool> used(ends.size(), false);
  std::vector<Path> out;
  auto walk = [&](std::size_t start) {
    Path path;
    std::size_t at = start;
    std::set<std::size_t> visited{start};
    path.points.push_back(nodes[at].p), path.vertex.push_back(nodes[at].vertex);
    while (true) {
      // On through a node not on the path yet (or back to the start, closing a ring).
      std::optional<std::size_t> next;
      for (std::size_t k : nodes[at].pieces) {
        if (used[k]) continue;
        const std::size_t other = ends[k][0] == at ? ends[k][1] : ends[k][0];
        if (!visited.count(other) || other == start) {
          next = k;
          break;
        }
        if (!next) next = k;
      }
      if (!next) return std::optional<Path>();  // ends inside the face
      used[*next] = true;
      at = ends[*next][0] == at ? ends[*next][1] : ends[*next][0];
      if (at == start) {
        path.ring = true;
        return std::optional(path);
      }
      if (!visited.insert(at).second) return std::optional<Path>();  // it would cross itself
      path.points.push_back(nodes[at].p), path.vertex.push_back(nodes[at].vertex);
      if (nodes[at].boundary) return std::optional(path);
    }
  };
  for (bool rings : {false, true})
    for (std::size_t i = 0; i < nodes.size(); ++i)
      while ((rings || nodes[i].boundary) &&
             std::any_of(nodes[i].pieces.begin(), nodes[i].pieces.end(), [&](std::size_t k) { return !used[k]; }))
        if (auto p = walk(i)) out.push_back(std::move(*p));
  return out;
}

/// The loop of f whose vertices include v (its index), if any.
std::optional<std::size_t> loop_of(const AnalysisTopology& t, AFaceId f, AVertexId v) {
  const auto& loops = t.face(f).loops;
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (const vt::AOrientedEdge& oe : loops[l].edges)
      if (t.edge(oe.edge).start == v || t.edge(oe.edge).end == v) return l;
  return std::nullopt;
}

/// Imprints one path on face f at height z. Returns false (and changes nothing) when it joins
/// a loop to itself at one point or when `allow_bridge` is false and it joins two loops.
bool imprint_path(AnalysisTopology& t, const vt::Translator& tr, AFaceId f, const Path& path, const Frame& fr, double z,
                  bool allow_bridge, double tol) {
  std::vector<Vec3> pts;
  for (Point2 q : path.points) pts.push_back(fr.to3(q, z));
  if (path.ring) {
    if (pts.size() < 3) return false;
    Vec3 newell;
    for (std::size_t i = 0; i < pts.size(); ++i) newell = newell + kernel::cross(pts[i], pts[(i + 1) % pts.size()]);
    std::vector<bool> vertex = path.vertex;
    if (kernel::dot(newell, tr.face_normal(f, pts[0])) < 0) {
      std::reverse(pts.begin(), pts.end());
      std::reverse(vertex.begin(), vertex.end());
    }
    std::vector<std::size_t> breaks;
    for (std::size_t i = 0; i < vertex.size(); ++i)
      if (vertex[i]) breaks.push_back(i);
    if (breaks.empty()) breaks.push_back(0);
    t.imprint_loop(f, pts, breaks);
    return true;
  }
  // Both ends on the boundary: they must be distinct boundary points on f.
  if (kernel::distance(pts.front(), pts.back()) <= tol) return false;
  const AnalysisTopology before = t;
  const auto a = vertex_on_face(t, f, pts.front(), tol);
  const auto b = a ? vertex_on_face(t, f, pts.back(), tol) : std::nullopt;
  if (!a || !b || *a == *b || (!allow_bridge && loop_of(t, f, *a) != loop_of(t, f, *b))) {
    t = before;
    return false;
  }
  AEdgeId rest;
  try {
    rest = split_or_refuse(t, f, *a, *b, std::vector<Vec3>(pts.begin() + 1, pts.end() - 1)).edge;
  } catch (const Refusal&) {
    t = before;
    return false;
  }
  // A vertex of the stack projected onto the path is a vertex here too: every level then
  // has its vertices where the others do, and each edge runs along one straight line or arc.
  for (std::size_t i = 1; i + 1 < pts.size(); ++i)
    if (path.vertex[i]) rest = t.split_edge(rest, pts[i]).edges[1];
  return true;
}

/// One imprint on face f if any projected segment runs through its inside; whether it made one.
bool imprint_one(AnalysisTopology& t, const kernel::Model& design, AFaceId f, const std::vector<Segment2>& segments,
                 const Frame& fr, bool allow_bridge, double tol) {
  const vt::Translator tr(design, t);
  const FlatFace ff = flat_face(tr, f, fr);
  std::vector<Piece> pieces;
  for (const Segment2& s : segments) {
    if (s.hi[0] < ff.lo[0] - tol || s.lo[0] > ff.hi[0] + tol || s.hi[1] < ff.lo[1] - tol || s.lo[1] > ff.hi[1] + tol) continue;
    inside_pieces(s, ff, tol, pieces);
  }
  if (pieces.empty()) return false;
  const double z = kernel::dot(t.vertex(t.edge(t.face(f).loops[0].edges[0].edge).start).point, fr.n);
  for (const Path& p : chain(pieces, tol))
    if (imprint_path(t, tr, f, p, fr, z, allow_bridge, tol)) return true;
  return false;
}

/// Splits the boundary edges of face f where a vertex of the stack projects into them.
int imprint_vertices(AnalysisTopology& t, AFaceId f, const std::vector<Segment2>& segments, const Frame& fr, double tol) {
  int made = 0;
  const double z = kernel::dot(t.vertex(t.edge(t.face(f).loops[0].edges[0].edge).start).point, fr.n);
  for (const Segment2& s : segments)
    for (const auto& [q, is_vertex] : {std::pair(s.a, s.a_vertex), std::pair(s.b, s.b_vertex)}) {
      if (!is_vertex) continue;
      const Vec3 p = fr.to3(q, z);
      bool done = false;
      for (const vt::ALoop& l : t.face(f).loops) {
        for (const vt::AOrientedEdge& oe : l.edges) {
          const vt::AEdge& e = t.edge(oe.edge);
          if (kernel::distance(t.vertex(e.start).point, p) <= tol || kernel::distance(t.vertex(e.end).point, p) <= tol) {
            done = true;
            break;
          }
        }
        if (done) break;
      }
      if (done) continue;
      for (const vt::ALoop& l : t.face(f).loops) {
        for (const vt::AOrientedEdge& oe : l.edges)
          if (dist_to_polyline(p, t.edge(oe.edge).polyline) <= tol) {
            t.split_edge(oe.edge, p);
            ++made, done = true;
            break;
          }
        if (done) break;
      }
    }
  return made;
}

}  // namespace

int imprint_projections(AnalysisTopology& t, const kernel::Model& design, const std::vector<ABodyId>& stack,
                        const std::vector<ABodyId>& claimed_cells, Vec3 d, double tol) {
  const std::set<ABodyId> claimed(claimed_cells.begin(), claimed_cells.end());
  const Frame fr = frame_of({0, 0, 0}, d);
  const std::vector<Segment2> segments = projected_segments(t, level_faces(t, stack, claimed, d), fr);
  int made = 0;
  // Splits keep the cells (a face's subsets bound the same cells), so the stack's level faces
  // are read again after each round. Bridges only when nothing else is left: the path that
  // splits the joined loop usually comes later in the same face.
  for (bool allow_bridge = false;;) {
    bool any = false;
    for (AFaceId f : level_faces(t, stack, claimed, d))
      while (t.face(f).alive && imprint_one(t, design, f, segments, fr, allow_bridge, tol)) {
        ++made, any = true;
        if (!t.face(f).alive) break;
      }
    if (any) {
      allow_bridge = false;
      continue;
    }
    if (allow_bridge) break;
    allow_bridge = true;
  }
  for (AFaceId f : level_faces(t, stack, claimed, d)) made += imprint_vertices(t, f, segments, fr, tol);
  return made;
}

}  // namespace vtm::reasoners
