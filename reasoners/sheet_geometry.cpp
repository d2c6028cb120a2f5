// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/sheet_geometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

#include "kernel/error.h"

namespace vtm::reasoners {
namespace {

using kernel::Point2;
using kernel::Vec3;

double dist2d_to_segment(Point2 p, Point2 a, Point2 b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double s = len2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2 : 0;
  s = std::clamp(s, 0.0, 1.0);
  const double ex = a[0] + s * dx - p[0], ey = a[1] + s * dy - p[1];
  return std::sqrt(ex * ex + ey * ey);
}


bool near_polyline2(Point2 p, const std::vector<Point2>& poly, double tol) {
  for (std::size_t i = 0; i + 1 < poly.size(); ++i)
    if (dist2d_to_segment(p, poly[i], poly[i + 1]) <= tol) return true;
  return false;
}

}  // namespace

double model_tolerance(const kernel::Model& m) {
  const auto [lo, hi] = m.bounding_box();
  return 1e-6 * kernel::norm(hi - lo);
}

long long area_key(double area, double largest) { return largest > 0 ? std::llround(area / (1e-9 * largest)) : 0; }

Frame frame_of(Vec3 origin, Vec3 normal) {
  const Vec3 n = kernel::normalized(normal);
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  const Vec3 axis = ax <= ay && ax <= az ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  const Vec3 u = kernel::normalized(kernel::cross(n, axis));
  return {origin, n, u, kernel::cross(n, u)};
}

kernel::Polygon2 face_polygon(const vt::Translator& tr, vt::AFaceId f, const Frame& fr) {
  kernel::Polygon2 poly;
  const auto rings = tr.face_rings(f);
  for (std::size_t i = 0; i < rings.size(); ++i) {
    kernel::Loop2 ring;
    for (const Vec3& p : rings[i]) ring.push_back(fr.to2(p));
    if (i == 0) poly.outer = std::move(ring);
    else poly.holes.push_back(std::move(ring));
  }
  return poly;
}

vt::AEdgeId boundary_edge_holding(const vt::AnalysisTopology& t, vt::AFaceId f, const Frame& fr, double offset,
                                  Point2 a, Point2 b, double tol) {
  const Point2 mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])};
  for (const vt::ALoop& l : t.face(f).loops)
    for (const vt::AOrientedEdge& oe : l.edges) {
      std::vector<Point2> poly;
      bool in_plane = true;
      for (const Vec3& p : t.edge(oe.edge).polyline) {
        poly.push_back(fr.to2(p));
        in_plane = in_plane && std::abs(kernel::dot(p - fr.o, fr.n) - offset) <= tol;
      }
      if (in_plane && near_polyline2(a, poly, tol) && near_polyline2(b, poly, tol) && near_polyline2(mid, poly, tol))
        return oe.edge;
    }
  return {};
}

bool bounds(const vt::AnalysisTopology& t, vt::AFaceId f, vt::ABodyId c) {
  return t.face(f).cells[0] == c || t.face(f).cells[1] == c;
}

std::pair<double, double> extent_along(const vt::AnalysisTopology& t, vt::AFaceId f, Vec3 d) {
  double lo = 1e300, hi = -1e300;
  for (const vt::ALoop& l : t.face(f).loops)
    for (const vt::AOrientedEdge& oe : l.edges)
      for (const Vec3& q : t.edge(oe.edge).polyline) lo = std::min(lo, kernel::dot(q, d)), hi = std::max(hi, kernel::dot(q, d));
  return {lo, hi};
}

std::pair<double, double> cell_extent_along(const vt::AnalysisTopology& t, vt::ABodyId c, Vec3 d) {
  double lo = 1e300, hi = -1e300;
  for (const vt::AOrientedFace& of : t.body(c).faces) {
    const auto [a, b] = extent_along(t, of.face, d);
    lo = std::min(lo, a), hi = std::max(hi, b);
  }
  return {lo, hi};
}

Vec3 canonical_direction(Vec3 d) {
  const double big = std::abs(d.x) >= std::abs(d.y) && std::abs(d.x) >= std::abs(d.z) ? d.x
                     : std::abs(d.y) >= std::abs(d.z)                                  ? d.y
                                                                                       : d.z;
  return big < 0 ? -d : d;
}

vt::ABodyId cell_holding(const vt::AnalysisTopology& t, const std::vector<vt::CutPiece>& sheet) {
  auto holds = [&](vt::ABodyId c) {
    for (const vt::CutPiece& piece : sheet)
      for (const vt::ALoop& l : piece.loops)
        for (const vt::AOrientedEdge& oe : l.edges) {
          // An orphan edge runs through a cell's inside until a cut puts faces on it; from
          // then on it bounds those faces' cells like any other edge.
          const auto fs = t.faces_of(oe.edge);
          if (t.edge(oe.edge).kind == vt::Kind::Orphan && fs.empty()) continue;
          if (std::none_of(fs.begin(), fs.end(), [&](vt::AFaceId f) { return bounds(t, f, c); })) return false;
        }
    return true;
  };
  // A sheet on a face between two cells touches both (a level through a boss's foot runs
  // along the walls the plate's sheet cut round the boss's column): the one it separates.
  vt::ABodyId first;
  for (vt::ABodyId c : t.bodies())
    if (holds(c)) {
      if (t.separates(c, sheet)) return c;
      if (!first.valid()) first = c;
    }
  return first;
}

SheetCuts cut_sheets(vt::AnalysisTopology& t, const std::vector<std::vector<vt::CutPiece>>& groups) {
  SheetCuts out;
  std::vector<vt::CutPiece> sheet;
  auto split = [&](vt::ABodyId cell, std::vector<vt::CutPiece> pieces) {
    const auto r = t.split_body(cell, std::move(pieces));
    out.made.insert(out.made.end(), r.bodies.begin(), r.bodies.end());
  };
  for (const auto& group : groups) {
    if (group.empty()) continue;
    sheet.insert(sheet.end(), group.begin(), group.end());
    const vt::ABodyId holder = cell_holding(t, sheet);
    if (!holder.valid()) {
      out.homeless = true;
      return out;
    }
    if (t.separates(holder, sheet)) {
      split(holder, std::move(sheet));
      sheet.clear();
      continue;
    }
    // Pieces that cut alone, then what is left of the sheet, if it now separates its cell.
    for (std::size_t k = 0; sheet.size() > 1 && k < sheet.size();) {
      const vt::ABodyId c = cell_holding(t, {sheet[k]});
      if (c.valid() && t.separates(c, {sheet[k]})) {
        split(c, {sheet[k]});
        sheet.erase(sheet.begin() + static_cast<std::ptrdiff_t>(k));
        k = 0;
      } else {
        ++k;
      }
    }
    if (const vt::ABodyId c = cell_holding(t, sheet); c.valid() && t.separates(c, sheet)) {
      split(c, std::move(sheet));
      sheet.clear();
    }
  }
  out.leftover = !sheet.empty();
  return out;
}

double off_course(const std::vector<Vec3>& poly, Vec3 d, double tol) {
  const Vec3 a = poly.front();
  double off_level = 0, off_line = 0;
  for (const Vec3& p : poly) {
    const Vec3 v = p - a;
    off_level = std::max(off_level, std::abs(kernel::dot(v, d)));
    off_line = std::max(off_line, kernel::norm(v - kernel::dot(v, d) * d));
  }
  return off_level <= tol ? 0 : off_line;
}

Vec3 outward_normal(const vt::AnalysisTopology& t, const vt::Translator& tr, vt::AFaceId x, vt::ABodyId cell, Vec3 near) {
  const Vec3 n = tr.face_normal(x, near);
  return t.face(x).cells[0] == cell ? n : -n;
}

vt::SplitFaceResult split_or_refuse(vt::AnalysisTopology& t, vt::AFaceId f, vt::AVertexId a, vt::AVertexId b,
                                    std::vector<Vec3> path) {
  if (a == b) throw Refusal("a cut on face " + std::to_string(f.value()) + " would join vertex " + std::to_string(a.value()) + " to itself");
  const auto& loops = t.face(f).loops;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    int na = 0, nb = 0;
    for (const auto& oe : loops[l].edges) {
      const vt::AEdge& e = t.edge(oe.edge);
      const vt::AVertexId start = oe.sense == kernel::Sense::Forward ? e.start : e.end;
      na += start == a;
      nb += start == b;
    }
    if (na > 1 || nb > 1) throw Refusal("a cut end occurs twice on a loop of face " + std::to_string(f.value()));
  }
  const kernel::Surface& s = t.face(f).surface;
  if (loops.size() > 1 && !std::holds_alternative<kernel::Plane>(s) && !std::holds_alternative<kernel::Cylinder>(s))
    throw Refusal("face " + std::to_string(f.value()) + " is curved and has several loops");
  if (!t.cylinder_cut_closes_disk(f, a, b, path))
    throw Refusal("a cut on cylindrical face " + std::to_string(f.value()) + " closes off no disk");
  // The cut's middle on the boundary: the cut runs along boundary edges (which edge_path did
  // not follow), and one of the two faces would have no area (seed 91000284).
  std::vector<Vec3> course{t.vertex(a).point};
  course.insert(course.end(), path.begin(), path.end());
  course.push_back(t.vertex(b).point);
  const Vec3 middle = kernel::polyline_point_at(course, 0.5);
  const double slack = 1e-9 * kernel::polyline_length(course);
  for (const auto& l : loops)
    for (const auto& oe : l.edges)
      if (kernel::dist_to_polyline(middle, t.edge(oe.edge).polyline) <= slack)
        throw Refusal("a cut on face " + std::to_string(f.value()) + " runs along its boundary");
  // The cut through a vertex of the face's loops: it touches the boundary between its ends,
  // and one of the two faces would have a loop that runs out along a line and back (a cut
  // that goes on along a boundary edge past its corner, seed 101000517).
  for (const auto& l : loops)
    for (const auto& oe : l.edges)
      if (const vt::AVertexId v = t.start_of(oe);
          v != a && v != b && kernel::dist_to_polyline(t.vertex(v).point, course) <= 1000 * slack)
        throw Refusal("a cut on face " + std::to_string(f.value()) + " passes through its vertex " + std::to_string(v.value()));
  return t.split_face(f, a, b, std::move(path));
}

std::vector<vt::AOrientedEdge> straight_path(vt::AnalysisTopology& t, vt::ABodyId cell, const kernel::Surface& surface,
                                             vt::AVertexId a, vt::AVertexId b, double tol) {
  const Vec3 pa = t.vertex(a).point, pb = t.vertex(b).point;
  std::vector<std::pair<double, vt::AVertexId>> on;  // the faces' vertices strictly inside, by distance from a
  for (const vt::AOrientedFace& of : t.body(cell).faces) {
    if (!kernel::same_surface(t.face(of.face).surface, surface, 1e-9, tol)) continue;
    for (const vt::ALoop& l : t.face(of.face).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        const vt::AVertexId v = t.start_of(oe);
        const Vec3 q = t.vertex(v).point;
        const double s = kernel::distance(pa, q);
        if (s > tol && kernel::distance(q, pb) > tol && kernel::dist_to_polyline(q, {pa, pb}) <= tol &&
            std::none_of(on.begin(), on.end(), [&](const auto& x) { return x.second == v; }))
          on.emplace_back(s, v);
      }
  }
  std::sort(on.begin(), on.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<vt::AVertexId> stops{a};
  for (const auto& x : on) stops.push_back(x.second);
  stops.push_back(b);
  std::vector<vt::AOrientedEdge> out;
  for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
    const vt::AVertexId u = stops[k], w = stops[k + 1];
    auto piece = edge_path(t, u, w, {t.vertex(u).point, t.vertex(w).point}, tol);
    if (piece.empty()) {
      const auto face = face_through(t, cell, surface, u, w, tol);
      if (!face) throw Refusal("no face of cell " + std::to_string(cell.value()) + " holds a cut from vertex " +
                               std::to_string(u.value()) + " to vertex " + std::to_string(w.value()));
      const vt::AEdgeId e = split_or_refuse(t, *face, u, w).edge;
      piece = {{e, t.edge(e).start == u ? kernel::Sense::Forward : kernel::Sense::Reversed}};
    }
    out.insert(out.end(), piece.begin(), piece.end());
  }
  return out;
}

vt::AOrientedEdge reversed(vt::AOrientedEdge oe) {
  oe.sense = oe.sense == kernel::Sense::Forward ? kernel::Sense::Reversed : kernel::Sense::Forward;
  return oe;
}

std::vector<vt::AOrientedEdge> reversed(std::vector<vt::AOrientedEdge> path) {
  std::reverse(path.begin(), path.end());
  for (vt::AOrientedEdge& oe : path) oe = reversed(oe);
  return path;
}

bool is_level(const vt::AnalysisTopology& t, vt::AFaceId f, Vec3 d) {
  const auto* p = std::get_if<kernel::Plane>(&t.face(f).surface);
  return p && std::abs(std::abs(kernel::dot(p->normal, d)) - 1) < 1e-9;
}

std::optional<vt::AVertexId> vertex_on_face(vt::AnalysisTopology& t, vt::AFaceId f, Vec3 p, double tol) {
  for (const vt::ALoop& l : t.face(f).loops)
    for (const vt::AOrientedEdge& oe : l.edges)
      for (vt::AVertexId v : {t.edge(oe.edge).start, t.edge(oe.edge).end})
        if (kernel::distance(t.vertex(v).point, p) <= tol) return v;
  for (const vt::ALoop& l : t.face(f).loops)
    for (const vt::AOrientedEdge& oe : l.edges)
      if (dist_to_polyline(p, t.edge(oe.edge).polyline) <= tol) return t.split_edge(oe.edge, p).vertex;
  return std::nullopt;
}

vt::AVertexId ensure_vertex(vt::AnalysisTopology& t, Vec3 p, double tol) {
  for (vt::AVertexId v : t.vertices())
    if (kernel::distance(t.vertex(v).point, p) <= tol) return v;
  for (vt::AEdgeId e : t.edges())
    if (dist_to_polyline(p, t.edge(e).polyline) <= tol) return t.split_edge(e, p).vertex;
  throw ContractError("ensure_vertex: no vertex or edge at (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                      ", " + std::to_string(p.z) + ")");
}

std::optional<vt::AFaceId> face_through(const vt::AnalysisTopology& t, vt::ABodyId cell, const kernel::Surface& plane_of,
                                        vt::AVertexId a, vt::AVertexId b, double tol) {
  const auto* pl = std::get_if<kernel::Plane>(&plane_of);
  for (vt::AFaceId f : t.faces()) {
    if (t.face(f).cells[0] != cell && t.face(f).cells[1] != cell) continue;
    if (pl) {
      const auto* q = std::get_if<kernel::Plane>(&t.face(f).surface);
      if (!q || std::abs(std::abs(kernel::dot(q->normal, pl->normal)) - 1) > 1e-9 ||
          std::abs(kernel::dot(q->origin - pl->origin, pl->normal)) > tol)
        continue;
    } else if (!kernel::same_surface(t.face(f).surface, plane_of, 1e-9, tol)) {
      continue;
    }
    bool ha = false, hb = false;
    for (const vt::ALoop& l : t.face(f).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        const vt::AEdge& e = t.edge(oe.edge);
        ha = ha || e.start == a || e.end == a;
        hb = hb || e.start == b || e.end == b;
      }
    if (ha && hb) return f;
  }
  return std::nullopt;
}

std::vector<vt::AOrientedEdge> edge_path(const vt::AnalysisTopology& t, vt::AVertexId a, vt::AVertexId b,
                                         const std::vector<Vec3>& path, double tol) {
  std::map<vt::AVertexId, vt::AOrientedEdge> came_by;  // vertex -> the edge that reached it
  std::queue<vt::AVertexId> todo;
  todo.push(a);
  came_by[a] = {};
  while (!todo.empty() && !came_by.count(b)) {
    const vt::AVertexId v = todo.front();
    todo.pop();
    for (vt::AEdgeId e : t.edges_of(v)) {
      const vt::AEdge& ed = t.edge(e);
      const vt::AVertexId w = ed.start == v ? ed.end : ed.start;
      if (came_by.count(w)) continue;
      if (std::any_of(ed.polyline.begin(), ed.polyline.end(), [&](Vec3 p) { return dist_to_polyline(p, path) > tol; }))
        continue;
      came_by[w] = {e, ed.start == v ? kernel::Sense::Forward : kernel::Sense::Reversed};
      todo.push(w);
    }
  }
  if (!came_by.count(b) || a == b) return {};
  std::vector<vt::AOrientedEdge> out;
  for (vt::AVertexId v = b; v != a;) {
    const vt::AOrientedEdge oe = came_by.at(v);
    out.push_back(oe);
    const vt::AEdge& ed = t.edge(oe.edge);
    v = oe.sense == kernel::Sense::Forward ? ed.start : ed.end;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<vt::AOrientedEdge> ring_path(const vt::AnalysisTopology& t, const std::vector<Vec3>& ring, double tol) {
  std::vector<Vec3> closed = ring;
  closed.push_back(ring.front());
  std::vector<double> at{0};  // arc length at each ring point
  for (std::size_t i = 1; i < closed.size(); ++i) at.push_back(at.back() + kernel::distance(closed[i - 1], closed[i]));
  const double total = at.back();
  auto param = [&](Vec3 p) {
    double best = 1e300, s = 0;
    for (std::size_t i = 0; i + 1 < closed.size(); ++i) {
      const Vec3 a = closed[i], d = closed[i + 1] - a;
      const double len2 = kernel::dot(d, d);
      const double u = len2 > 0 ? std::clamp(kernel::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
      const double dist = kernel::distance(p, a + u * d);
      if (dist < best) best = dist, s = at[i] + u * std::sqrt(len2);
    }
    return s;
  };
  auto on_ring = [&](vt::AEdgeId e) {
    const auto& poly = t.edge(e).polyline;
    return std::all_of(poly.begin(), poly.end(), [&](Vec3 p) { return dist_to_polyline(p, closed) <= tol; });
  };
  vt::AVertexId start;
  for (vt::AVertexId v : t.vertices())
    if (dist_to_polyline(t.vertex(v).point, closed) <= tol) {
      bool used = false;
      for (vt::AEdgeId e : t.edges_of(v)) used = used || on_ring(e);
      if (used) {
        start = v;
        break;
      }
    }
  if (!start.valid()) return {};
  std::vector<vt::AOrientedEdge> out;
  vt::AVertexId cur = start;
  double s_cur = param(t.vertex(start).point);
  do {
    vt::AOrientedEdge best{};
    double best_delta = 1e300;
    for (vt::AEdgeId e : t.edges_of(cur)) {
      if (!on_ring(e) || (!out.empty() && out.back().edge == e && t.edge(e).start != t.edge(e).end)) continue;
      const auto& poly = t.edge(e).polyline;
      for (const bool fwd : {true, false}) {  // a closed edge can be taken either way
        if ((fwd ? t.edge(e).start : t.edge(e).end) != cur) continue;
        const Vec3 next = fwd ? poly[1] : poly[poly.size() - 2];
        const double delta = std::fmod(param(next) - s_cur + 2 * total, total);
        if (delta > tol && delta < best_delta)
          best_delta = delta, best = {e, fwd ? kernel::Sense::Forward : kernel::Sense::Reversed};
      }
    }
    if (!best.edge.valid() || out.size() > t.edge_count()) return {};
    out.push_back(best);
    const vt::AEdge& ed = t.edge(best.edge);
    cur = best.sense == kernel::Sense::Forward ? ed.end : ed.start;
    s_cur = param(t.vertex(cur).point);
  } while (cur != start);
  return out;
}

}  // namespace vtm::reasoners
