// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/layers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <tuple>

#include "kernel/planar_geometry.h"
#include "reasoners/columns.h"
#include "reasoners/projection_imprint.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/sweepable.h"
#include "reasoners/thin_sheet.h"
#include "vt/translator.h"

namespace vtm::reasoners {
namespace {

using kernel::Point2;
using kernel::Vec3;
using vt::ABodyId;
using vt::AEdgeId;
using vt::AFaceId;
using vt::AnalysisTopology;
using vt::AOrientedEdge;
using vt::AVertexId;

/// The cell's faces, in the cell's order.
std::vector<AFaceId> faces_of_cell(const AnalysisTopology& t, ABodyId cell) {
  std::vector<AFaceId> out;
  for (const vt::AOrientedFace& of : t.body(cell).faces) out.push_back(of.face);
  return out;
}

/// A surface that contains d: a wall.
bool is_wall(const AnalysisTopology& t, AFaceId f, Vec3 d) { return contains_direction(t.face(f).surface, d); }

/// Whether every edge of wall f runs along d (a straight segment parallel to it) or at one
/// height: a wall the levels cut into strips that sweep along d. A plane containing d with a
/// hole's rim across it (a rib's foot over a hole, taken along the rib's thickness) is not.
bool edges_follow(const AnalysisTopology& t, AFaceId f, Vec3 d, double tol) {
  for (const vt::ALoop& l : t.face(f).loops)
    for (const AOrientedEdge& oe : l.edges)
      if (off_course(t.edge(oe.edge).polyline, d, tol) > tol) return false;
  return true;
}

/// The normal of planar face f as a direction of layers: d and -d give the same layers, so the
/// one with its largest component positive. nullopt for a face that is not planar.
std::optional<Vec3> plane_direction(const AnalysisTopology& t, AFaceId f) {
  const auto* p = std::get_if<kernel::Plane>(&t.face(f).surface);
  if (!p) return std::nullopt;
  return canonical_direction(p->normal);
}

/// A face's extent along d: its facets' for a design face (a cap's top is on no edge of it),
/// else its edges'.
std::pair<double, double> facet_extent(const AnalysisTopology& t, const vt::Translator& tr, AFaceId f, Vec3 d) {
  if (!tr.is_design_face(f)) return extent_along(t, f, d);
  const kernel::Model& m = tr.design();
  double lo = 1e300, hi = -1e300;
  for (std::uint32_t i : m.face(kernel::FaceId(t.face(f).host.id)).triangles)
    for (std::uint32_t v : m.triangles()[i].v) lo = std::min(lo, kernel::dot(m.points()[v], d)), hi = std::max(hi, kernel::dot(m.points()[v], d));
  return {lo, hi};
}

}  // namespace

std::optional<double> level_area(const AnalysisTopology& t, const vt::Translator& tr, ABodyId cell, Vec3 d) {
  const double tol = model_tolerance(tr.design());
  double area = 0;
  for (AFaceId x : faces_of_cell(t, cell)) {
    if (is_level(t, x, d)) area += tr.face_area(x);
    else if (!is_wall(t, x, d) || !edges_follow(t, x, d, tol)) return std::nullopt;
  }
  return area;
}

std::optional<Vec3> layer_direction(const AnalysisTopology& t, const vt::Translator& tr, ABodyId cell) {
  std::optional<Vec3> best;
  double best_area = 0;
  for (AFaceId f : faces_of_cell(t, cell)) {
    const auto pd = plane_direction(t, f);
    if (!pd) continue;
    const Vec3 d = *pd;
    if (best && std::abs(std::abs(kernel::dot(*best, d)) - 1) < 1e-9) continue;
    const auto area = level_area(t, tr, cell, d);
    if (area && *area > best_area * (1 + 1e-9)) best = d, best_area = *area;
  }
  return best;
}

namespace {

/// The heights of the cell's level faces strictly inside its height range, ascending.
std::vector<double> interior_levels(const AnalysisTopology& t, ABodyId cell, Vec3 d, double tol) {
  const auto [lo, hi] = cell_extent_along(t, cell, d);
  std::vector<double> levels;
  for (AFaceId f : faces_of_cell(t, cell))
    if (is_level(t, f, d)) levels.push_back(extent_along(t, f, d).first);
  std::sort(levels.begin(), levels.end());
  std::vector<double> out;
  for (double z : levels)
    if (z > lo + tol && z < hi - tol && (out.empty() || z > out.back() + tol)) out.push_back(z);
  return out;
}

/// Step 2a: an edge of the cell that crosses height z, and the point where it does.
std::optional<std::pair<AEdgeId, Vec3>> crossing_edge(const AnalysisTopology& t, ABodyId cell, Vec3 d, double z, double tol) {
  for (AFaceId f : faces_of_cell(t, cell))
    for (const vt::ALoop& l : t.face(f).loops)
      for (const AOrientedEdge& oe : l.edges) {
        const auto& poly = t.edge(oe.edge).polyline;
        for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
          const double h0 = kernel::dot(poly[i], d) - z, h1 = kernel::dot(poly[i + 1], d) - z;
          if ((h0 < -tol && h1 > tol) || (h0 > tol && h1 < -tol)) {
            const double s = h0 / (h0 - h1);
            return std::pair(oe.edge, poly[i] + s * (poly[i + 1] - poly[i]));
          }
          // A polyline point at the level, between points on both sides of it.
          if (i > 0 && std::abs(h0) <= tol) {
            const double hp = kernel::dot(poly[i - 1], d) - z;
            if ((hp < -tol && h1 > tol) || (hp > tol && h1 < -tol)) return std::pair(oe.edge, poly[i]);
          }
        }
      }
  return std::nullopt;
}

bool on_boundary(const AnalysisTopology& t, AFaceId f, Vec3 p, double tol) {
  for (const vt::ALoop& l : t.face(f).loops)
    for (const AOrientedEdge& oe : l.edges)
      if (dist_to_polyline(p, t.edge(oe.edge).polyline) <= tol) return true;
  return false;
}

/// The distinct vertices of face f at height z.
std::vector<AVertexId> vertices_at(const AnalysisTopology& t, AFaceId f, Vec3 d, double z, double tol) {
  std::vector<AVertexId> out;
  for (const vt::ALoop& l : t.face(f).loops)
    for (const AOrientedEdge& oe : l.edges) {
      const AVertexId v = oe.sense == kernel::Sense::Forward ? t.edge(oe.edge).start : t.edge(oe.edge).end;
      if (std::abs(kernel::dot(t.vertex(v).point, d) - z) <= tol && std::find(out.begin(), out.end(), v) == out.end())
        out.push_back(v);
    }
  return out;
}

/// A cylindrical wall's points at height z, by angle about its axis: its boundary points moved
/// along d to that height (the facets of a faceted cylinder stand on them).
struct CylinderSection {
  const kernel::Cylinder* cyl;
  Frame frame;
  std::vector<std::pair<double, Vec3>> points;  // (angle, point), ascending, distinct

  double angle(Vec3 p) const {
    const Point2 q = frame.to2(p);
    return std::atan2(q[1], q[0]);
  }
};

CylinderSection cylinder_section(const AnalysisTopology& t, AFaceId f, Vec3 d, double z, double tol) {
  CylinderSection s{std::get_if<kernel::Cylinder>(&t.face(f).surface), {}, {}};
  s.frame = frame_of(s.cyl->origin, d);
  for (const vt::ALoop& l : t.face(f).loops)
    for (const AOrientedEdge& oe : l.edges)
      for (const Vec3& p : t.edge(oe.edge).polyline) {
        const Vec3 q = p + (z - kernel::dot(p, d)) * d;
        s.points.emplace_back(s.angle(q), q);
      }
  std::sort(s.points.begin(), s.points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const double dtheta = tol / std::max(s.cyl->radius, tol);
  std::vector<std::pair<double, Vec3>> distinct;
  for (const auto& p : s.points)
    if (distinct.empty() || p.first > distinct.back().first + dtheta) distinct.push_back(p);
  if (distinct.size() > 1 && distinct.back().first - distinct.front().first > 2 * std::numbers::pi - dtheta) distinct.pop_back();
  s.points = std::move(distinct);
  return s;
}

/// Whether the point at `angle` about a cylindrical wall's axis and height z lies inside the
/// wall: a ray up from it in (angle, height) crosses the wall's boundary an odd number of times.
bool inside_unrolled(const AnalysisTopology& t, AFaceId x, const CylinderSection& s, Vec3 d, double angle, double z) {
  auto wrap = [](double a) {
    while (a > std::numbers::pi) a -= 2 * std::numbers::pi;
    while (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
    return a;
  };
  int crossings = 0;
  for (const vt::ALoop& l : t.face(x).loops)
    for (const AOrientedEdge& oe : l.edges) {
      const auto& poly = t.edge(oe.edge).polyline;
      for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
        // Each point's offset from the ray by the same expression for both segments it ends:
        // a polyline point on the ray (a facet's vertex at the probe's angle) then falls on
        // the same side for the segment before it and the one after, and the rim through it
        // counts once. (The end's offset as the start's plus the step rounded differently
        // from the next segment's start and counted that rim never, seed 101000460.) A
        // segment whose offsets differ by more than half a turn passes the opposite angle.
        const double a0 = wrap(s.angle(poly[i]) - angle), a1 = wrap(s.angle(poly[i + 1]) - angle);
        if ((a0 > 0) == (a1 > 0) || std::abs(a1 - a0) > std::numbers::pi) continue;
        const double u = a0 / (a0 - a1);
        const double h = (1 - u) * kernel::dot(poly[i], d) + u * kernel::dot(poly[i + 1], d);
        crossings += h > z;
      }
    }
  return crossings % 2 == 1;
}

/// Step 2b: gives one wall crossing height z one more section edge; false when it has all.
bool cut_wall(AnalysisTopology& t, const vt::Translator& tr, AFaceId x, Vec3 d, double z, double tol) {
  const auto [lo, hi] = extent_along(t, x, d);
  if (!(lo < z - tol && hi > z + tol)) return false;
  auto at = vertices_at(t, x, d, z, tol);
  if (const auto* pl = std::get_if<kernel::Plane>(&t.face(x).surface)) {
    const Vec3 along = kernel::cross(d, pl->normal);
    std::sort(at.begin(), at.end(), [&](AVertexId a, AVertexId b) {
      return kernel::dot(t.vertex(a).point, along) < kernel::dot(t.vertex(b).point, along);
    });
    for (std::size_t i = 0; i + 1 < at.size(); ++i) {
      const Vec3 mid = 0.5 * (t.vertex(at[i]).point + t.vertex(at[i + 1]).point);
      if (on_boundary(t, x, mid, tol) || !tr.face_contains(x, mid)) continue;
      split_or_refuse(t, x, at[i], at[i + 1]);
      return true;
    }
    return false;
  }
  const CylinderSection s = cylinder_section(t, x, d, z, tol);
  if (s.points.size() < 3) throw Refusal("wall " + std::to_string(x.value()) + " has too few facets to cut");
  if (at.empty()) {  // a ring round the cylinder that no edge crosses
    std::vector<Vec3> ring;
    for (const auto& p : s.points) ring.push_back(p.second);
    t.imprint_loop(x, ring, {0});
    return true;
  }
  if (at.size() == 1) throw Refusal("wall " + std::to_string(x.value()) + " meets the level at a single vertex");
  std::vector<std::pair<double, AVertexId>> by_angle;
  for (AVertexId v : at) by_angle.emplace_back(s.angle(t.vertex(v).point), v);
  std::sort(by_angle.begin(), by_angle.end());
  auto between = [](double a, double from, double to) {  // a strictly inside the ccw arc from -> to
    const double span = std::fmod(to - from + 4 * std::numbers::pi, 2 * std::numbers::pi);
    const double off = std::fmod(a - from + 4 * std::numbers::pi, 2 * std::numbers::pi);
    return off > 1e-12 && off < span - 1e-12;
  };
  for (std::size_t i = 0; i < by_angle.size(); ++i) {
    const auto [from, a] = by_angle[i];
    const auto [to, b] = by_angle[(i + 1) % by_angle.size()];
    // The arc is on the wall when the wall's boundary has points in its angle range (its
    // edges above and below the level run over the same angles).
    std::vector<Vec3> arc;
    for (const auto& p : s.points)
      if (between(p.first, from, to)) arc.push_back(p.second);
    std::sort(arc.begin(), arc.end(), [&](Vec3 p, Vec3 q) {
      return std::fmod(s.angle(p) - from + 4 * std::numbers::pi, 2 * std::numbers::pi) <
             std::fmod(s.angle(q) - from + 4 * std::numbers::pi, 2 * std::numbers::pi);
    });
    // The arc is on the wall when a point of it is: unrolled about the axis, the wall is a
    // region in (angle, height), and a ray up from the point crosses its boundary an odd
    // number of times (a notch's edges and the far rim both count).
    const double mid_angle = from + 0.5 * std::fmod(to - from + 4 * std::numbers::pi, 2 * std::numbers::pi);
    if (!inside_unrolled(t, x, s, d, mid_angle, z)) continue;
    const Vec3 mid = arc.empty() ? 0.5 * (t.vertex(a).point + t.vertex(b).point) : arc[arc.size() / 2];
    if (on_boundary(t, x, mid, tol)) continue;
    split_or_refuse(t, x, a, b, arc);
    return true;
  }
  return false;
}


/// Step 2c: the edges bounding the cross-section of the cell at height z.
std::vector<AEdgeId> section_edges(const AnalysisTopology& t, const vt::Translator& tr, ABodyId cell, Vec3 d, double z,
                                   double tol) {
  std::set<AEdgeId> seen;
  std::vector<AEdgeId> out;
  for (AFaceId f : faces_of_cell(t, cell))
    for (const vt::ALoop& l : t.face(f).loops)
      for (const AOrientedEdge& oe : l.edges) {
        if (!seen.insert(oe.edge).second) continue;
        const auto& poly = t.edge(oe.edge).polyline;
        if (std::any_of(poly.begin(), poly.end(), [&](Vec3 p) { return std::abs(kernel::dot(p, d) - z) > tol; })) continue;
        std::vector<AFaceId> fs;
        for (AFaceId x : t.faces_of(oe.edge))
          if (bounds(t, x, cell)) fs.push_back(x);
        if (fs.size() != 2) throw Refusal("edge " + std::to_string(oe.edge.value()) + " bounds " + std::to_string(fs.size()) + " faces of the cell");
        // A face that is not level is a wall, or a cap above or below the level (capped_level).
        const bool w0 = !is_level(t, fs[0], d), w1 = !is_level(t, fs[1], d);
        if (w0 && w1) {  // a wall's section: the cell is on both sides of the level there
          out.push_back(oe.edge);
          continue;
        }
        if (w0 == w1) continue;  // two level faces side by side
        const AFaceId level = w0 ? fs[1] : fs[0], wall = w0 ? fs[0] : fs[1];
        // The level face's outside is empty; the cross-section continues beside it only
        // where the wall rises on that side (a pocket's floor and its wall).
        const double up = kernel::dot(outward_normal(t, tr, level, cell, poly.front()), d);
        const auto [lo, hi] = facet_extent(t, tr, wall, d);
        if (up > 0 ? hi > z + tol : lo < z - tol) out.push_back(oe.edge);
      }
  return out;
}

/// A ring of section edges, with its points in the level's frame.
struct Ring {
  vt::ALoop loop;
  kernel::Loop2 flat;
  double area = 0;
};

/// The rings nested into pieces (see section_pieces).
std::vector<vt::CutPiece> pieces_of(std::vector<Ring> rings, const Frame& fr, Vec3 d) {
  // Nesting: a ring inside an even number of others is an outer loop.
  std::vector<int> depth(rings.size(), 0);
  std::vector<int> parent(rings.size(), -1);
  for (std::size_t i = 0; i < rings.size(); ++i)
    for (std::size_t j = 0; j < rings.size(); ++j) {
      if (i == j || std::abs(rings[j].area) <= std::abs(rings[i].area)) continue;
      // A probe off the ring's vertices: rings may touch at one.
      const Point2 a = rings[i].flat[0], b = rings[i].flat[1 % rings[i].flat.size()];
      if (!kernel::contains(kernel::Polygon2{rings[j].flat, {}}, {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])})) continue;
      ++depth[i];
      if (parent[i] < 0 || std::abs(rings[j].area) < std::abs(rings[static_cast<std::size_t>(parent[i])].area))
        parent[i] = static_cast<int>(j);
    }
  auto orient = [&](Ring& r, bool ccw) {
    if ((r.area > 0) == ccw) return;
    std::reverse(r.loop.edges.begin(), r.loop.edges.end());
    for (AOrientedEdge& oe : r.loop.edges)
      oe.sense = oe.sense == kernel::Sense::Forward ? kernel::Sense::Reversed : kernel::Sense::Forward;
  };
  std::vector<vt::CutPiece> pieces;
  std::map<std::size_t, std::size_t> piece_of;
  for (std::size_t i = 0; i < rings.size(); ++i)
    if (depth[i] % 2 == 0) {
      orient(rings[i], true);
      piece_of[i] = pieces.size();
      pieces.push_back({{rings[i].loop}, kernel::Plane{fr.o, d}});
    }
  for (std::size_t i = 0; i < rings.size(); ++i)
    if (depth[i] % 2 == 1) {
      // A ring crossing itself or another one (an edge of the section missing or doubled)
      // can put a hole's nearest enclosing ring among the holes.
      const auto holder = piece_of.find(static_cast<std::size_t>(parent[i]));
      if (holder == piece_of.end()) throw Refusal("the rings of the section do not nest (one crosses another)");
      orient(rings[i], false);
      pieces[holder->second].loops.push_back(rings[i].loop);
    }
  return pieces;
}

/// Step 2c: the section edges chained into pieces: outer loops counter-clockwise about d,
/// each with the holes it holds directly, clockwise. A vertex with other than two section
/// edges (a section pinched at a point, or an edge missing) is refused.
std::vector<vt::CutPiece> section_pieces(const AnalysisTopology& t, const std::vector<AEdgeId>& edges, Vec3 d, double z,
                                         double tol) {
  std::map<AVertexId, std::vector<AEdgeId>> at;
  for (AEdgeId e : edges) at[t.edge(e).start].push_back(e), at[t.edge(e).end].push_back(e);
  for (const auto& [v, es] : at)
    if (es.size() != 2)
      throw Refusal("the section has " + std::to_string(es.size()) + " edges at vertex " + std::to_string(v.value()));
  const Vec3 origin = t.vertex(t.edge(edges.front()).start).point;
  const Frame fr = frame_of(origin + (z - kernel::dot(origin, d)) * d, d);
  std::vector<Ring> rings;
  std::set<AEdgeId> used;
  for (AEdgeId first : edges) {
    if (used.count(first)) continue;
    Ring r;
    AVertexId v = t.edge(first).start;
    AEdgeId e = first;
    do {
      used.insert(e);
      const bool fwd = t.edge(e).start == v;
      r.loop.edges.push_back({e, fwd ? kernel::Sense::Forward : kernel::Sense::Reversed});
      auto poly = t.edge(e).polyline;
      if (!fwd) std::reverse(poly.begin(), poly.end());
      for (std::size_t i = 0; i + 1 < poly.size(); ++i) r.flat.push_back(fr.to2(poly[i]));
      v = fwd ? t.edge(e).end : t.edge(e).start;
      const auto& next = at.at(v);
      e = next[0] == e ? next[1] : next[0];
    } while (v != t.edge(first).start || !used.count(e));
    r.area = kernel::signed_area(r.flat);
    // A ring without area runs along itself: two faces of the cell coincide at this height
    // (a sliver an earlier cut left), and the piece would be a face of no area.
    double perimeter = 0;
    for (std::size_t i = 0; i < r.flat.size(); ++i)
      perimeter += std::hypot(r.flat[(i + 1) % r.flat.size()][0] - r.flat[i][0], r.flat[(i + 1) % r.flat.size()][1] - r.flat[i][1]);
    if (r.flat.size() < 3 || std::abs(r.area) <= tol * perimeter)
      throw Refusal("a ring of the section through vertex " + std::to_string(t.edge(first).start.value()) +
                    " has no area (two faces of the cell coincide there)");
    rings.push_back(std::move(r));
  }
  return pieces_of(std::move(rings), fr, d);
}

}  // namespace

std::optional<std::pair<Vec3, double>> capped_level(const AnalysisTopology& t, const vt::Translator& tr, ABodyId cell) {
  const double tol = model_tolerance(tr.design());
  std::optional<std::pair<Vec3, double>> best;
  double best_area = 0;
  for (AFaceId f : faces_of_cell(t, cell)) {
    const auto pd = plane_direction(t, f);
    if (!pd) continue;
    const Vec3 d = *pd;
    if (best && std::abs(std::abs(kernel::dot(best->first, d)) - 1) < 1e-9) continue;
    // Levels, walls (each spanning what it spans, edges along d or at one height) and caps.
    double lo = 1e300, hi = -1e300, cap_lo = 1e300, cap_hi = -1e300, area = 0;
    std::vector<double> levels;
    bool caps = false;
    for (AFaceId x : faces_of_cell(t, cell)) {
      const auto [a, b] = facet_extent(t, tr, x, d);
      lo = std::min(lo, a), hi = std::max(hi, b);
      if (is_level(t, x, d)) levels.push_back(a), area += tr.face_area(x);
      else if (!is_wall(t, x, d) || !edges_follow(t, x, d, tol)) caps = true, cap_lo = std::min(cap_lo, a), cap_hi = std::max(cap_hi, b);
    }
    if (!caps) continue;
    // The level nearest the caps that has them all on one side, strictly inside the cell.
    std::optional<double> z;
    for (double h : levels) {
      if (h <= lo + tol || h >= hi - tol) continue;
      if (h <= cap_lo + tol && (!z || h > *z)) z = h;  // caps above h
    }
    if (!z)
      for (double h : levels) {
        if (h <= lo + tol || h >= hi - tol) continue;
        if (h >= cap_hi - tol && (!z || h < *z)) z = h;  // caps below h
      }
    // No level there (a countersink's cone starts inside the plate, a pyramid stands on a
    // column of the plate): the height where the caps begin (or end).
    if (!z && cap_lo > lo + tol && cap_lo < hi - tol) z = cap_lo;
    if (!z && cap_hi > lo + tol && cap_hi < hi - tol) z = cap_hi;
    if (z && area > best_area * (1 + 1e-9)) best = std::pair(d, *z), best_area = area;
  }
  return best;
}

void cut_at_level(AnalysisTopology& t, const kernel::Model& design, ABodyId cell, Vec3 d, double z, double tol) {
  while (auto c = crossing_edge(t, cell, d, z, tol)) {
    const auto& poly = t.edge(c->first).polyline;
    if (kernel::distance(c->second, poly.front()) <= tol || kernel::distance(c->second, poly.back()) <= tol)
      throw Refusal("edge " + std::to_string(c->first.value()) + " crosses the level at its end");
    t.split_edge(c->first, c->second);
  }
  for (bool again = true; again;) {
    again = false;
    const vt::Translator tr(design, t);
    for (AFaceId x : faces_of_cell(t, cell))
      if (is_wall(t, x, d) && cut_wall(t, tr, x, d, z, tol)) {
        again = true;
        break;
      }
  }
  const vt::Translator tr(design, t);
  const auto edges = section_edges(t, tr, cell, d, z, tol);
  if (edges.empty()) throw Refusal("no section at height " + std::to_string(z));
  std::vector<std::vector<vt::CutPiece>> sheets;
  for (vt::CutPiece& piece : section_pieces(t, edges, d, z, tol)) sheets.push_back({std::move(piece)});
  const SheetCuts cuts = cut_sheets(t, sheets);
  if (cuts.homeless) throw Refusal("a level piece lies in no cell");
  if (cuts.leftover) throw Refusal("the level pieces do not separate the cell");
}

namespace {

/// Step 2 on every unclaimed layered cell, lowest level first, until none has an interior
/// level left; cells that refuse a cut are recorded in `refused` and left as they are.
/// Returns whether anything was cut. One pass in id order: the pieces of a cut come after the
/// cells already seen (a cut does not change another cell's levels or direction).
bool cut_levels(const kernel::Model& design, AnalysisTopology& t, Decomposition& out, std::set<ABodyId>& refused,
                double tol) {
  bool any = false;
  std::set<ABodyId> claimed;
  for (const SweepPlan& s : out.sweeps) claimed.insert(s.cell);
  std::vector<ABodyId> work = t.bodies();
  for (std::size_t i = 0; i < work.size(); ++i) {
    const ABodyId cell = work[i];
    if (!t.body(cell).alive || claimed.count(cell) || refused.count(cell)) continue;
    const vt::Translator tr(design, t);
    auto d = layer_direction(t, tr, cell);
    std::vector<double> levels;
    if (d) {
      levels = interior_levels(t, cell, *d, tol);
    } else if (const auto capped = capped_level(t, tr, cell)) {  // Step 2e: the caps cut off
      d = capped->first;
      levels = {capped->second};
    }
    if (!d || levels.empty()) continue;
    const AnalysisTopology backup = t;
    const std::size_t before = t.body_count();
    try {
      cut_at_level(t, design, cell, *d, levels.front(), tol);
      any = true;
      for (std::size_t b = before; b < t.body_count(); ++b) work.push_back(ABodyId(static_cast<std::uint32_t>(b)));
    } catch (const Refusal& e) {
      t = backup;
      refused.insert(cell);
      out.notes.push_back("layers: cell " + std::to_string(cell.value()) + " at height " + std::to_string(levels.front()) +
                          ": " + e.what() + "; left residual");
    }
  }
  return any;
}

/// Step 2d on every stack: the unclaimed slabs (layered cells without an interior level),
/// grouped by their direction, get the projection imprint (projection_imprint.h).
void imprint_stacks(const kernel::Model& design, AnalysisTopology& t, Decomposition& out, double tol) {
  std::vector<ABodyId> claimed;
  for (const SweepPlan& s : out.sweeps) claimed.push_back(s.cell);
  std::vector<std::pair<Vec3, std::vector<ABodyId>>> stacks;
  const vt::Translator tr(design, t);
  std::vector<std::pair<ABodyId, Vec3>> slabs;
  for (ABodyId cell : t.bodies()) {
    if (std::find(claimed.begin(), claimed.end(), cell) != claimed.end()) continue;
    if (const auto d = layer_direction(t, tr, cell)) slabs.emplace_back(cell, *d);
  }
  // A slab layered along several directions (a rib: across it, along it, up) joins the
  // stack of the direction most slabs have: its foot is a level of that stack, which
  // imprints it, and only a column along that direction keeps the imprint on its ends.
  std::map<std::tuple<double, double, double>, int> votes;
  for (const auto& [cell, d] : slabs) ++votes[{d.x, d.y, d.z}];
  std::optional<Vec3> primary;
  int most = 0;
  for (const auto& [cell, d] : slabs)
    if (votes[{d.x, d.y, d.z}] > most) most = votes[{d.x, d.y, d.z}], primary = d;
  for (auto [cell, d] : slabs) {
    if (primary && level_area(t, tr, cell, *primary)) d = *primary;
    if (!interior_levels(t, cell, d, tol).empty()) continue;
    auto same = [&](const auto& s) { return std::abs(kernel::dot(s.first, d) - 1) < 1e-9; };
    if (auto it = std::find_if(stacks.begin(), stacks.end(), same); it != stacks.end()) it->second.push_back(cell);
    else stacks.push_back({d, {cell}});
  }
  for (const auto& [d, cells] : stacks) {
    imprint_projections(t, design, cells, claimed, d, tol);
    // Step 3a: each slab into its columns; a slab that refuses is left to the prism pairs.
    for (ABodyId cell : cells) {
      if (!t.body(cell).alive) continue;
      try {
        cut_columns(t, design, cell, d, tol, "columns", out.sweeps);
      } catch (const Refusal& e) {
        out.notes.push_back("layers: columns of cell " + std::to_string(cell.value()) + ": " + e.what() + "; left to the prism pairs");
      }
    }
  }
}

}  // namespace

void run_layers(const kernel::Model& design, AnalysisTopology& t, Decomposition& out, const LayersOptions& options) {
  const double tol = model_tolerance(design);
  std::set<ABodyId> refused;
  ThinSheetOptions opt;
  opt.max_ratio = std::numeric_limits<double>::infinity();
  opt.along_layers = true;
  // Steps 2 and 3, repeated: a column cut out of a slab may itself be layered along another
  // direction with levels of its own (a rib's foot that a hole cuts into); and a slab's cut
  // imprints on the level piece it shares with a slab cut before, so that slab's column no
  // longer has one source and one target: it is released and cut again along the imprint
  // (a prism cut through a prism always goes through), until the columns of neighbouring
  // slabs meet face to face.
  // Each round cuts or releases something; bounded by the cells there are.
  for (std::size_t round = 0; round <= t.body_count() + 1; ++round) {
    const bool cut = cut_levels(design, t, out, refused, tol);
    if (options.columns) imprint_stacks(design, t, out, tol);
    run_pairs(design, t, out, opt, "layers");
    std::vector<SweepPlan> kept;
    bool released = false;
    for (const SweepPlan& s : out.sweeps) {
      if (!t.body(s.cell).alive) continue;
      if (refresh_plan(t, s)) kept.push_back(s);
      else released = true;
    }
    out.sweeps = std::move(kept);
    if (!cut && !released) break;
  }
}

}  // namespace vtm::reasoners
