// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/thin_sheet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <limits>
#include <set>
#include <string>

#include "kernel/error.h"
#include "kernel/planar_geometry.h"
#include "reasoners/layers.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/sweepable.h"
#include "vt/translator.h"

namespace vtm::reasoners {
namespace {

using kernel::Point2;
using kernel::Vec3;
using vt::AEdgeId;
using vt::AFaceId;
using vt::AnalysisTopology;
using vt::AOrientedEdge;
using vt::AVertexId;

/// A candidate pair (Step 1).
struct Pair {
  AFaceId f, g;
  vt::ABodyId cell;
  double d = 0;
  Frame frame;  // in f's plane, normal = f's outward normal
  kernel::Polygon2 overlap;
  double area = 0;
};

/// How the lateral boundary of the sheet runs along one segment of the overlap (Step 2).
struct Segment {
  Point2 a, b;
  AEdgeId on_f, on_g;   // the face's boundary edge holding the segment, if any
  bool cut = false;     // false: the model's side face S is the lateral boundary
  AFaceId neighbor;     // cut: the face whose surface the cutting piece extends; else S
  kernel::Surface surface = kernel::FreeForm{};  // cut: the cutting piece's surface
};

/// Whether two cut segments lie on one cutting surface (one piece of the sheet).
bool same_cut(const Segment& x, const Segment& y, double tol) {
  return x.cut && y.cut && kernel::same_surface(x.surface, y.surface, 1e-9, tol);
}

/// The unclaimed cell that face x bounds as its outside: x is on the model's boundary, or
/// an interface whose other cell is claimed already (a residual left beside extracted
/// sheets is decomposed further, §3.6 applied locally). Invalid if none.
vt::ABodyId open_side(const AnalysisTopology& t, AFaceId x, const std::set<vt::ABodyId>& claimed) {
  const auto& c = t.face(x).cells;
  auto settled = [&](vt::ABodyId b) { return !b.valid() || claimed.count(b) > 0; };
  if (!claimed.count(c[0]) && settled(c[1])) return c[0];
  if (c[1].valid() && !claimed.count(c[1]) && settled(c[0])) return c[1];
  return {};
}


/// The overlaps computed in earlier rounds of extract_pairs, by pair: what the pair's polygons
/// were made of (the faces' loops, the frame, the distance) and what came of them (nullopt: a
/// slit, or refused by cannot_pass; else the boolean's result). Within one extract_pairs an
/// edge id names one polyline for good (operators add edges, never edit one's polyline), but
/// for the ids that a refused cut's restored backup hands out again: the memo is cleared then.
/// A pair whose loops, frame and distance are the same as in an earlier round (the cuts
/// elsewhere left both faces as they were) reuses the outcome: no polygons, no exact boolean.
struct OverlapMemo {
  struct Entry {
    std::vector<vt::ALoop> loops_f, loops_g;
    Frame frame;
    double d = 0;
    std::optional<std::vector<kernel::Polygon2>> overlap;
  };
  std::map<std::pair<AFaceId, AFaceId>, Entry> entries;
};

/// Lower and upper corners of the bounding box of a polygon's outer ring.
std::pair<Point2, Point2> box_of(const kernel::Loop2& ring) {
  Point2 lo = ring[0], hi = ring[0];
  for (const Point2& q : ring)
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
  return {lo, hi};
}

/// Whether the thinness test must fail for any overlap of a and b, from their bounding boxes
/// alone: the boxes meet in no area (the booleans are regularized: no overlap), or the pair
/// is too far apart for the largest area the overlap could have. The overlap's vertices lie in
/// the boxes' intersection (rounding to double is monotone), and kernel::area of a ring in a
/// W x H box is at most W H (1 + 8 k eps) for k vertices: the margin 1e-6 covers any k that fits
/// in memory, so the test agrees with the exact one wherever it decides.
bool cannot_pass(const kernel::Polygon2& a, const kernel::Polygon2& b, double d, double max_ratio) {
  const auto [alo, ahi] = box_of(a.outer);
  const auto [blo, bhi] = box_of(b.outer);
  const double w = std::min(ahi[0], bhi[0]) - std::max(alo[0], blo[0]);
  const double h = std::min(ahi[1], bhi[1]) - std::max(alo[1], blo[1]);
  if (!(w > 0) || !(h > 0)) return true;
  return d > max_ratio * std::sqrt(w * h * (1 + 1e-6));
}


/// The overlap of faces f and g projected into `frame` at distance d (the boolean
/// intersection of their polygons), or nullopt where make_pair refuses the pair before it:
/// a face is a slit, or cannot_pass. From the memo when the pair is unchanged.
const std::optional<std::vector<kernel::Polygon2>>& overlap_of(OverlapMemo& memo, const AnalysisTopology& t,
                                                               const vt::Translator& tr, AFaceId f, AFaceId g,
                                                               const Frame& frame, double d, double max_ratio) {
  auto [it, fresh] = memo.entries.try_emplace({f, g});
  OverlapMemo::Entry& e = it->second;
  if (!fresh && e.loops_f == t.face(f).loops && e.loops_g == t.face(g).loops && e.frame == frame && e.d == d)
    return e.overlap;
  e = {t.face(f).loops, t.face(g).loops, frame, d, std::nullopt};
  const kernel::Polygon2 a = face_polygon(tr, f, frame), b = face_polygon(tr, g, frame);
  if (a.outer.size() < 3 || b.outer.size() < 3) return e.overlap;  // a slit: no area to pair
  if (cannot_pass(a, b, d, max_ratio)) return e.overlap;
  e.overlap = kernel::polygon_boolean({a}, {b}, kernel::BooleanOp::Intersection);
  return e.overlap;
}

/// What one round of extract_pairs knows of a planar face before it pairs it: the diagonal of
/// the bounding box of its boundary polylines, the largest magnitude of a coordinate in that
/// box, its open side (open_side) and its outward normal there (outward_normal at the plane's
/// origin, as make_pair takes it).
struct FaceInfo {
  const kernel::Plane* plane = nullptr;
  double diagonal = 0, magnitude = 0;
  vt::ABodyId open;
  Vec3 out;
};

/// FaceInfo of every planar face in `faces`, by face id (other entries are left default).
std::vector<FaceInfo> face_infos(const AnalysisTopology& t, const vt::Translator& tr, const std::vector<AFaceId>& faces,
                                 const std::set<vt::ABodyId>& claimed) {
  std::vector<FaceInfo> info(t.face_count());
  for (AFaceId f : faces) {
    const auto* pl = std::get_if<kernel::Plane>(&t.face(f).surface);
    if (!pl) continue;
    FaceInfo& x = info[f.value()];
    x.plane = pl;
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const vt::ALoop& l : t.face(f).loops)
      for (const AOrientedEdge& oe : l.edges)
        for (const Vec3& q : t.edge(oe.edge).polyline)
          for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
    if (lo[0] <= hi[0]) {
      x.diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
      for (int k = 0; k < 3; ++k) x.magnitude = std::max({x.magnitude, std::abs(lo[k]), std::abs(hi[k])});
    }
    x.open = open_side(t, f, claimed);
    if (x.open.valid()) x.out = outward_normal(t, tr, f, x.open, pl->origin);
  }
  return info;
}

/// An upper bound on sqrt(area) of the overlap of faces f and g projected into a frame at o:
/// a projected face's vertices are at most its 3D box's diagonal apart (plus rounding, at most
/// a few ulps of the coordinates' magnitude), so the overlap's box is no wider or taller than
/// the smaller diagonal, and kernel::area of a polygon in a W x H box is at most
/// W H (1 + 1e-6) (see cannot_pass).
double overlap_reach(const std::vector<FaceInfo>& info, AFaceId f, AFaceId g, Vec3 o) {
  const double m = kernel::norm(o);
  auto one = [&](AFaceId y) { return info[y.value()].diagonal * (1 + 1e-6) + 1e-12 * (info[y.value()].magnitude + m); };
  return std::min(one(f), one(g)) * (1 + 1e-6);
}

std::optional<Pair> make_pair(const AnalysisTopology& t, const vt::Translator& tr, AFaceId f, AFaceId g,
                              const std::set<vt::ABodyId>& claimed, const ThinSheetOptions& opt,
                              const std::vector<FaceInfo>& info, OverlapMemo& memo) {
  const auto* pf = std::get_if<kernel::Plane>(&t.face(f).surface);
  const auto* pg = std::get_if<kernel::Plane>(&t.face(g).surface);
  if (!pf || !pg) return std::nullopt;
  vt::ABodyId cell = info[f.value()].open;  // open_side(t, f, claimed)
  if (opt.along_layers) {
    // The layers' slabs meet at level pieces between unclaimed cells: any unclaimed cell
    // that both faces bound.
    cell = {};
    for (vt::ABodyId c : t.face(f).cells)
      if (c.valid() && !claimed.count(c) && bounds(t, g, c)) cell = c;
    if (!cell.valid()) return std::nullopt;
  } else if (!cell.valid() || info[g.value()].open != cell) {
    return std::nullopt;
  }
  const Vec3 nf = opt.along_layers ? outward_normal(t, tr, f, cell, pf->origin) : info[f.value()].out;
  const Vec3 ng = opt.along_layers ? outward_normal(t, tr, g, cell, pg->origin) : info[g.value()].out;
  if (kernel::dot(nf, ng) > -1 + opt.angle_tolerance) return std::nullopt;
  if (opt.along_layers) {
    const auto d = layer_direction(t, tr, cell);
    if (!d || std::abs(std::abs(kernel::dot(nf, *d)) - 1) > 1e-9) return std::nullopt;
  }
  const double d = kernel::dot(nf, pf->origin - pg->origin);
  if (d <= 0) return std::nullopt;
  // Far apart for any overlap the two faces could have: no polygons, no boolean.
  if (d > opt.max_ratio * overlap_reach(info, f, g, pf->origin)) return std::nullopt;
  Pair p{f, g, cell, d, frame_of(pf->origin, nf), {}, 0};
  const auto& overlap = overlap_of(memo, t, tr, f, g, p.frame, d, opt.max_ratio);
  if (!overlap) return std::nullopt;
  const std::vector<kernel::Polygon2>& r = *overlap;
  if (r.size() != 1) return std::nullopt;
  p.overlap = r[0];
  p.area = kernel::area(r[0]);
  if (!(p.area > 0) || d > opt.max_ratio * std::sqrt(p.area)) return std::nullopt;
  return p;
}

/// Whether make_pair refuses f and g on its first tests (outside the layers: the same cell,
/// opposite outward normals, the material between them, the thickness bound), computed as
/// make_pair computes them but from the round's FaceInfo alone.
bool refuses_early(const std::vector<FaceInfo>& info, AFaceId f, AFaceId g, const ThinSheetOptions& opt) {
  if (opt.along_layers) return false;
  const FaceInfo &x = info[f.value()], &y = info[g.value()];
  if (!x.open.valid() || y.open != x.open) return true;
  if (kernel::dot(x.out, y.out) > -1 + opt.angle_tolerance) return true;
  const double d = kernel::dot(x.out, x.plane->origin - y.plane->origin);
  return d <= 0 || d > opt.max_ratio * overlap_reach(info, f, g, x.plane->origin);
}

/// Step 1 for one round: every pair that make_pair accepts, f before g in t.faces() order,
/// but for the refused ones. Only faces that share an unclaimed cell are tried (make_pair
/// takes a cell both bound: outside the layers, the open side of both), and of those only
/// planes parallel within the angle tolerance (make_pair's outward normals are the planes'
/// normals up to sign): a cell's faces, not all the model's, are paired with each other.
std::vector<Pair> candidate_pairs(const AnalysisTopology& t, const vt::Translator& tr,
                                  const std::set<vt::ABodyId>& claimed,
                                  const std::set<std::pair<std::uint32_t, std::uint32_t>>& refused,
                                  const ThinSheetOptions& opt, OverlapMemo& memo) {
  const auto faces = t.faces();
  const std::vector<FaceInfo> info = face_infos(t, tr, faces, claimed);
  auto cells_of = [&](AFaceId x) {
    std::vector<vt::ABodyId> cs;
    if (!opt.along_layers) {
      if (info[x.value()].open.valid()) cs.push_back(info[x.value()].open);
      return cs;
    }
    for (vt::ABodyId c : t.face(x).cells)
      if (c.valid() && !claimed.count(c)) cs.push_back(c);
    return cs;
  };
  auto plane_of = [&](std::size_t i) { return std::get_if<kernel::Plane>(&t.face(faces[i]).surface); };
  std::map<vt::ABodyId, std::vector<std::size_t>> of_cell;  // planar faces by index in `faces`
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (plane_of(i))
      for (vt::ABodyId c : cells_of(faces[i])) of_cell[c].push_back(i);
  std::vector<Pair> candidates;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (!plane_of(i)) continue;
    const Vec3 ni = plane_of(i)->normal;
    auto parallel = [&](std::size_t j) {
      const Vec3 nj = plane_of(j)->normal;
      return !(kernel::norm(ni) > 0 && kernel::norm(nj) > 0) || std::abs(kernel::dot(ni, nj)) >= 1 - opt.angle_tolerance;
    };
    std::vector<std::size_t> partners;
    for (vt::ABodyId c : cells_of(faces[i]))
      for (std::size_t j : of_cell[c])
        if (j > i && parallel(j)) partners.push_back(j);
    std::sort(partners.begin(), partners.end());
    partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
    for (std::size_t j : partners)
      if (!refused.count({faces[i].value(), faces[j].value()}) && !refuses_early(info, faces[i], faces[j], opt))
        if (auto p = make_pair(t, tr, faces[i], faces[j], claimed, opt, info, memo)) candidates.push_back(std::move(*p));
  }
  return candidates;
}

/// Depth of q below the pair's first face, towards the second (0 on f, d on g).
double depth(const Pair& p, Vec3 q) { return -kernel::dot(q - p.frame.o, p.frame.n); }

/// Depth range [min, max] of a face's boundary points.
std::pair<double, double> depth_range(const AnalysisTopology& t, const Pair& p, AFaceId x) {
  double lo = 1e300, hi = -1e300;
  for (const vt::ALoop& l : t.face(x).loops)
    for (const AOrientedEdge& oe : l.edges)
      for (const Vec3& q : t.edge(oe.edge).polyline) lo = std::min(lo, depth(p, q)), hi = std::max(hi, depth(p, q));
  return {lo, hi};
}

/// The face of `cell` on the other side of e from f: in one cell an edge bounds two faces
/// (in the whole cellular model an interface edge bounds more).
AFaceId across_in_cell(const AnalysisTopology& t, AEdgeId e, AFaceId f, vt::ABodyId cell) {
  for (AFaceId x : t.faces_of(e))
    if (x != f && bounds(t, x, cell)) return x;
  return {};
}

/// The face across e that carries the model's boundary on beyond the slab (beyond f when
/// `beyond_first`, else beyond g): the surface a cutting piece through the slab extends.
AFaceId extension(const AnalysisTopology& t, const Pair& p, AEdgeId e, AFaceId f, bool beyond_first, double tol) {
  for (AFaceId x : t.faces_of(e)) {
    if (x == f) continue;
    const auto [lo, hi] = depth_range(t, p, x);
    if (beyond_first ? lo < -tol : hi > p.d + tol) return x;
  }
  return {};
}

Point2 mid(Point2 a, Point2 b) { return {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])}; }

std::vector<std::vector<Segment>> classify(const AnalysisTopology& t, const vt::Translator& tr, const Pair& p, double tol) {
  std::vector<kernel::Loop2> rings{p.overlap.outer};
  rings.insert(rings.end(), p.overlap.holes.begin(), p.overlap.holes.end());
  std::vector<std::vector<Segment>> out;
  auto within_slab = [&](AFaceId x) {
    const auto [lo, hi] = depth_range(t, p, x);
    return lo >= -tol && hi <= p.d + tol;
  };
  // The overlap's rings drop collinear points; put back every vertex of either face that
  // lies on a ring, so that each segment runs along a single edge of each face.
  std::vector<Point2> corners;
  for (AFaceId x : {p.f, p.g})
    for (const vt::ALoop& l : t.face(x).loops)
      for (const AOrientedEdge& oe : l.edges) corners.push_back(p.frame.to2(t.vertex(t.start_of(oe)).point));
  for (kernel::Loop2& ring : rings) {
    kernel::Loop2 refined;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2 a = ring[i], b = ring[(i + 1) % ring.size()];
      const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
      std::vector<std::pair<double, Point2>> inside;
      for (const Point2& q : corners) {
        if (!(len2 > 0)) break;
        const double s = ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / len2;
        const double ex = a[0] + s * dx - q[0], ey = a[1] + s * dy - q[1];
        const double along = s * std::sqrt(len2);
        if (along > tol && along < std::sqrt(len2) - tol && ex * ex + ey * ey <= tol * tol) inside.emplace_back(s, q);
      }
      std::sort(inside.begin(), inside.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      if (refined.empty() || std::hypot(a[0] - refined.back()[0], a[1] - refined.back()[1]) > tol) refined.push_back(a);
      for (const auto& [s, q] : inside)
        if (std::hypot(q[0] - refined.back()[0], q[1] - refined.back()[1]) > tol) refined.push_back(q);
    }
    // No segment shorter than the tolerance (the booleans may leave two points that close).
    while (refined.size() > 3 && std::hypot(refined.front()[0] - refined.back()[0], refined.front()[1] - refined.back()[1]) <= tol)
      refined.pop_back();
    ring = std::move(refined);
  }
  for (const kernel::Loop2& ring : rings) {
    std::vector<Segment> segs;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      Segment s{ring[i], ring[(i + 1) % ring.size()], {}, {}, false, {}};
      s.on_f = boundary_edge_holding(t, p.f, p.frame, 0, s.a, s.b, tol);
      s.on_g = boundary_edge_holding(t, p.g, p.frame, -p.d, s.a, s.b, tol);
      const AFaceId nf = s.on_f.valid() ? across_in_cell(t, s.on_f, p.f, p.cell) : AFaceId();
      const AFaceId ng = s.on_g.valid() ? across_in_cell(t, s.on_g, p.g, p.cell) : AFaceId();
      // The lateral boundary is there already when one side face of the cell runs from f to
      // g, or two faces of the cell on one plane meet between them (a stack of side faces).
      const bool stacked = nf.valid() && ng.valid() && nf != ng && within_slab(nf) && within_slab(ng) &&
                           kernel::same_surface(t.face(nf).surface, t.face(ng).surface, 1e-9, tol);
      // One face on both sides is the lateral boundary only where it covers the strip
      // between them: the face of a wall that a rib runs into touches both of the rib's
      // faces, but the strip between them is the rib's end, inside the material. (A curved
      // face, a hole's side or a fillet, is taken to span: the translator tests planes only.)
      const bool spans = nf.valid() && nf == ng &&
                         (!std::holds_alternative<kernel::Plane>(t.face(nf).surface) ||
                          tr.face_contains(nf, p.frame.to3(mid(s.a, s.b), -0.5 * p.d)));
      if (spans || stacked) {
        s.neighbor = nf;
      } else {
        s.cut = true;
        s.neighbor = s.on_f.valid() ? extension(t, p, s.on_f, p.f, true, tol) : AFaceId();
        if (!s.neighbor.valid() && s.on_g.valid()) s.neighbor = extension(t, p, s.on_g, p.g, false, tol);
        // No face carries the boundary on, but the face across lies in the pair's own plane
        // (a pocket's floor beside the face, a face left by a cut at another level): the
        // piece is the segment projected through the thickness.
        if (!s.neighbor.valid()) {
          auto coplanar = [&](AEdgeId e, AFaceId own) {
            const AFaceId x = e.valid() ? across_in_cell(t, e, own, p.cell) : AFaceId();
            return x.valid() && kernel::same_surface(t.face(x).surface, t.face(own).surface, 1e-9, tol) ? x : AFaceId();
          };
          s.neighbor = coplanar(s.on_f, p.f);
          if (!s.neighbor.valid()) s.neighbor = coplanar(s.on_g, p.g);
        }
        // The piece extends the neighbour's surface when that contains the sweep direction
        // (an upright wall over a plate, a hole's cylinder); else (a gusset's slanted face
        // meeting a leg) it is the segment projected through the thickness: the plane through
        // the segment along the pair's normal. No neighbour: no cut (runs_of refuses).
        if (s.neighbor.valid()) {
          if (contains_direction(t.face(s.neighbor).surface, p.frame.n)) {
            s.surface = t.face(s.neighbor).surface;
          } else {
            const Vec3 a3 = p.frame.to3(s.a, 0), b3 = p.frame.to3(s.b, 0);
            s.surface = kernel::Plane{a3, kernel::normalized(kernel::cross(b3 - a3, p.frame.n))};
          }
        }
      }
      segs.push_back(s);
    }
    out.push_back(std::move(segs));
  }
  return out;
}

/// Whether face x holds a point of the strip segment s x [0, d] just beside its corner q (on
/// the segment's line, inside the slab): above or below q, moved a little towards the
/// segment's middle. A face that only touches the strip along its lateral line holds none.
bool covers_strip(const vt::Translator& tr, const Pair& p, const Segment& s, AFaceId x, Vec3 q) {
  const double dx = s.b[0] - s.a[0], dy = s.b[1] - s.a[1], len = std::hypot(dx, dy);
  if (!(len > 0)) return false;
  const Point2 q2 = p.frame.to2(q);
  const double along = std::clamp(((q2[0] - s.a[0]) * dx + (q2[1] - s.a[1]) * dy) / len, 0.01 * len, 0.99 * len);
  const Point2 at{s.a[0] + along * dx / len, s.a[1] + along * dy / len};
  const double h = depth(p, q), step = 0.01 * std::min(h, p.d - h);
  return tr.face_contains(x, p.frame.to3(at, -(h + step))) || tr.face_contains(x, p.frame.to3(at, -(h - step)));
}

/// Whether a cut segment's neighbouring face reaches into the slab between the pair's planes
/// (a blind pocket's wall below its rim): the lateral there is partly the model's boundary, so
/// the pair cannot be cut as a whole yet. Only the neighbour's boundary over the segment
/// counts: a large face (a plate's top beside a gusset) may have corners inside the slab's
/// depth far away, at other features, that the cutting piece never meets.
bool reaches_into_slab(const AnalysisTopology& t, const vt::Translator& tr, const Pair& p,
                       const std::vector<std::vector<Segment>>& rings, double tol) {
  // Vertices, not polyline points: an edge that runs across the slab from one plane to the
  // other (a notch's edge where a rib meets a wall) is no reach into it.
  for (const auto& segs : rings)
    for (const Segment& s : segs) {
      if (!s.cut || !s.neighbor.valid()) continue;
      // The neighbour, and any face of the cell itself on the cutting surface that covers part
      // of the strip the piece would fill (the outer face of a wall above a gusset that stands
      // against it: the piece would lie over it).
      for (const vt::AOrientedFace& of : t.body(p.cell).faces) {
        const AFaceId x = of.face;
        const bool own = x != s.neighbor && kernel::same_surface(t.face(x).surface, s.surface, 1e-9, tol);
        if (x != s.neighbor && !own) continue;
        for (const vt::ALoop& l : t.face(x).loops)
          for (const AOrientedEdge& oe : l.edges) {
            const Vec3 q = t.vertex(t.edge(oe.edge).start).point;
            const double h = depth(p, q);
            if (!(h > tol && h < p.d - tol && kernel::distance_to_loop({s.a, s.b}, p.frame.to2(q)) <= tol)) continue;
            if (!own || covers_strip(tr, p, s, x, q)) return true;
          }
      }
    }
  return false;
}

/// A maximal chain of cut segments along one cutting surface (one cutting piece).
struct Run {
  bool closed = false;              // the whole ring, along one surface: a tube, no lateral edges
  std::vector<Point2> points;
  std::vector<Segment> segments;
  kernel::Surface surface = kernel::FreeForm{};  // the cutting piece's
  AFaceId side_before, side_after;  // the side faces at the run's ends (invalid: another run)
};

/// Splits each ring into runs. Returns nullopt for a ring that is one closed cut.
std::optional<std::vector<Run>> runs_of(const std::vector<std::vector<Segment>>& rings, double tol) {
  std::vector<Run> runs;
  for (std::vector<Segment> segs : rings) {
    if (std::none_of(segs.begin(), segs.end(), [](const Segment& s) { return s.cut; })) continue;
    for (const Segment& sg : segs)
      if (sg.cut && !sg.neighbor.valid()) return std::nullopt;  // no surface to cut along
    auto breaks = [&](std::size_t i) {  // a run starts at segment i
      const Segment& prev = segs[(i + segs.size() - 1) % segs.size()];
      return segs[i].cut && !same_cut(prev, segs[i], tol);
    };
    std::size_t start = segs.size();
    for (std::size_t i = 0; i < segs.size() && start == segs.size(); ++i)
      if (breaks(i)) start = i;
    if (start == segs.size()) {  // one closed ring of cuts along one surface
      Run run;
      run.closed = true;
      run.surface = segs[0].surface;
      for (const Segment& sg : segs) run.points.push_back(sg.a), run.segments.push_back(sg);
      runs.push_back(std::move(run));
      continue;
    }
    std::rotate(segs.begin(), segs.begin() + static_cast<std::ptrdiff_t>(start), segs.end());
    for (std::size_t i = 0; i < segs.size();) {
      if (!segs[i].cut) {
        ++i;
        continue;
      }
      Run run;
      const Segment& prev = segs[(i + segs.size() - 1) % segs.size()];
      run.side_before = prev.cut ? AFaceId() : prev.neighbor;
      run.surface = segs[i].surface;
      run.points.push_back(segs[i].a);
      std::size_t j = i;
      for (; j < segs.size() && same_cut(segs[i], segs[j], tol); ++j) {
        run.points.push_back(segs[j].b);
        run.segments.push_back(segs[j]);
      }
      const Segment& next = segs[j % segs.size()];
      run.side_after = next.cut ? AFaceId() : next.neighbor;
      runs.push_back(std::move(run));
      i = j;
    }
  }
  return runs;
}


/// Step 2: on one face of the pair, imprint every chain of cut segments that is not on that
/// face's boundary as one parasite edge (joints inside the face are split off later).
/// A ring that lies wholly inside one face: imprinted as a closed chain (imprint_loop) with a
/// vertex wherever the cut changes surface, so that lateral edges can start there.
void imprint_ring(AnalysisTopology& t, const kernel::Model& design, const std::vector<Segment>& segs, const Pair& p,
                  bool first_face, double tol) {
  const double offset = first_face ? 0 : -p.d;
  std::vector<Vec3> ring;
  std::vector<bool> is_break;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    ring.push_back(p.frame.to3(segs[i].a, offset));
    is_break.push_back(!same_cut(segs[(i + segs.size() - 1) % segs.size()], segs[i], tol));
  }
  // One surface all round: a single vertex, at a corner of the ring (a point the booleans
  // left on a facet would split a facet of the curve, and its facet count with it).
  if (std::none_of(is_break.begin(), is_break.end(), [](bool b) { return b; })) {
    std::vector<Vec3> closed{ring.back()};
    closed.insert(closed.end(), ring.begin(), ring.end());
    closed.push_back(ring.front());
    const auto corners = kernel::polyline_corners(closed);  // indices into `closed`: ring index + 1
    is_break[corners.empty() ? 0 : corners.front() - 1] = true;
  }
  const vt::Translator tr(design, t);
  const kernel::Surface plane = t.face(first_face ? p.f : p.g).surface;
  for (const vt::AOrientedFace& of : t.body(p.cell).faces) {
    const auto* q = std::get_if<kernel::Plane>(&t.face(of.face).surface);
    const auto* pl = std::get_if<kernel::Plane>(&plane);
    if (!q || std::abs(std::abs(kernel::dot(q->normal, pl->normal)) - 1) > 1e-9 ||
        std::abs(kernel::dot(q->origin - pl->origin, pl->normal)) > tol || !tr.face_contains(of.face, ring[0]))
      continue;
    // imprint_loop wants the ring counter-clockwise about the face's own loop normal, which
    // for a face between two cells may point into the pair's cell.
    Vec3 newell;
    for (std::size_t i = 0; i < ring.size(); ++i) newell = newell + kernel::cross(ring[i], ring[(i + 1) % ring.size()]);
    if (kernel::dot(newell, tr.face_normal(of.face, ring[0])) < 0) {
      std::reverse(ring.begin(), ring.end());
      std::reverse(is_break.begin(), is_break.end());  // a break is a property of its vertex
    }
    std::vector<std::size_t> breaks;
    for (std::size_t i = 0; i < is_break.size(); ++i)
      if (is_break[i]) breaks.push_back(i);
    t.imprint_loop(of.face, ring, breaks);
    return;
  }
  throw Refusal("no face holds a ring to imprint");
}

void imprint(AnalysisTopology& t, const kernel::Model& design, const std::vector<std::vector<Segment>>& rings,
             const Pair& p, bool first_face, double tol) {
  const double offset = first_face ? 0 : -p.d;
  const kernel::Surface plane = t.face(first_face ? p.f : p.g).surface;
  for (const std::vector<Segment>& segs : rings) {
    auto needs = [&](const Segment& s) { return s.cut && !(first_face ? s.on_f : s.on_g).valid(); };
    if (std::all_of(segs.begin(), segs.end(), needs)) {
      imprint_ring(t, design, segs, p, first_face, tol);
      continue;
    }
    std::size_t start = 0;
    while (start < segs.size() && (needs(segs[start]) || !needs(segs[(start + 1) % segs.size()]))) ++start;
    if (start == segs.size()) continue;  // nothing to imprint on this ring
    // segs[start] does not need imprinting; chains begin after it.
    for (std::size_t k = 1; k <= segs.size();) {
      const std::size_t i = (start + k) % segs.size();
      if (!needs(segs[i])) {
        ++k;
        continue;
      }
      std::vector<Vec3> interior;
      const Vec3 a = p.frame.to3(segs[i].a, offset);
      std::size_t j = k;
      for (; j <= segs.size() && needs(segs[(start + j) % segs.size()]); ++j)
        if (j > k) interior.push_back(p.frame.to3(segs[(start + j) % segs.size()].a, offset));
      const Vec3 b = p.frame.to3(segs[(start + j - 1) % segs.size()].b, offset);
      const AVertexId va = ensure_vertex(t, a, tol), vb = ensure_vertex(t, b, tol);
      const auto face = face_through(t, p.cell, plane, va, vb, tol);
      if (!face) throw Refusal("no face holds both ends of an imprint");
      split_or_refuse(t, *face, va, vb, interior);
      k = j;
    }
  }
}

/// The lateral edges at one end of a run, from the first face to the second (Step 3): the
/// edges already there, a new parasite edge on the side face, or an orphan edge inside.
std::vector<AOrientedEdge> lateral(AnalysisTopology& t, const Pair& p, Point2 at, AFaceId side,
                                   std::map<std::pair<double, double>, AEdgeId>& orphans, double tol) {
  const Vec3 pf = p.frame.to3(at, 0), pg = p.frame.to3(at, -p.d);
  const AVertexId vf = ensure_vertex(t, pf, tol), vg = ensure_vertex(t, pg, tol);
  if (vf == vg) throw Refusal("a lateral edge would join vertex " + std::to_string(vf.value()) + " to itself");
  if (auto existing = edge_path(t, vf, vg, {pf, pg}, tol); !existing.empty()) return existing;
  AEdgeId e;
  if (side.valid()) {
    const auto face = face_through(t, p.cell, t.face(side).surface, vf, vg, tol);
    if (!face) throw Refusal("no side face holds a lateral edge");
    e = split_or_refuse(t, *face, vf, vg).edge;
  } else {
    const auto key = std::pair(at[0], at[1]);
    if (!orphans.count(key)) orphans[key] = t.add_orphan_edge(vf, vg);
    e = orphans.at(key);
  }
  return {{e, t.edge(e).start == vf ? kernel::Sense::Forward : kernel::Sense::Reversed}};
}

/// Whether every vertex of the face lies inside the overlap or on its boundary.
bool face_within(const vt::Translator& tr, AFaceId f, const Frame& fr, const kernel::Polygon2& overlap, double tol) {
  for (const auto& ring : tr.face_rings(f))
    for (const Vec3& p3 : ring) {
      const Point2 q = fr.to2(p3);
      bool on = kernel::distance_to_loop(overlap.outer, q) <= tol;
      for (const auto& h : overlap.holes) on = on || kernel::distance_to_loop(h, q) <= tol;
      if (!on && !kernel::contains(overlap, q)) return false;
    }
  return true;
}

/// Whether every face of the cell lies on one plane: a cell of no volume, which a cutting piece
/// laid over a face of its own cell would cut off.
bool is_flat(const AnalysisTopology& t, vt::ABodyId cell, double tol) {
  const auto& faces = t.body(cell).faces;
  return std::all_of(faces.begin(), faces.end(), [&](const vt::AOrientedFace& of) {
    const kernel::Surface& s = t.face(of.face).surface;
    return std::holds_alternative<kernel::Plane>(s) && kernel::same_surface(s, t.face(faces.front().face).surface, 1e-9, tol);
  });
}

/// Step 4: the plan of the cell holding the overlap.
std::optional<SweepPlan> plan_for(const AnalysisTopology& t, const vt::Translator& tr, const Pair& p, vt::ABodyId cell,
                                  double tol, const std::string& reasoner) {
  SweepPlan plan{cell, {}, {}, {}, -p.frame.n, p.d, reasoner};
  for (const vt::AOrientedFace& of : t.body(cell).faces) {
    const AFaceId f = of.face;
    const auto* pl = std::get_if<kernel::Plane>(&t.face(f).surface);
    const double h = pl ? kernel::dot(pl->origin - p.frame.o, p.frame.n) : 1e300;
    const bool parallel = pl && std::abs(std::abs(kernel::dot(pl->normal, p.frame.n)) - 1) < 1e-9;
    // A second face on the source's or target's plane (the end of a rib that runs into a
    // wall, beside the wall's own face) makes the sweep many-to-one: not this plan. The
    // pair is cut again once that face has a cell of its own.
    if (parallel && std::abs(h) <= tol && face_within(tr, f, p.frame, p.overlap, tol)) {
      if (plan.source.valid()) return std::nullopt;
      plan.source = f;
    } else if (parallel && std::abs(h + p.d) <= tol && face_within(tr, f, p.frame, p.overlap, tol)) {
      if (plan.target.valid()) return std::nullopt;
      plan.target = f;
    } else {
      plan.walls.push_back(f);
    }
  }
  if (!plan.source.valid() || !plan.target.valid() || !walls_contain(t, plan)) return std::nullopt;
  return plan;
}

SweepPlan extract(AnalysisTopology& t, const kernel::Model& design, const Pair& p,
                  const std::vector<std::vector<Segment>>& rings, const std::vector<Run>& runs, double tol,
                  const std::string& reasoner) {
  imprint(t, design, rings, p, true, tol);
  imprint(t, design, rings, p, false, tol);
  std::map<std::pair<double, double>, AEdgeId> orphans;
  std::vector<vt::CutPiece> pieces;
  for (const Run& run : runs) {
    if (run.closed) {  // a tube: the ring on each face, no lateral edges
      std::vector<Vec3> on_f, on_g;
      for (Point2 q : run.points) on_f.push_back(p.frame.to3(q, 0)), on_g.push_back(p.frame.to3(q, -p.d));
      std::vector<Vec3> back(on_g.rbegin(), on_g.rend());
      const auto loop_f = ring_path(t, on_f, tol), loop_g = ring_path(t, back, tol);
      if (loop_f.empty() || loop_g.empty())
        throw Refusal(std::string("no closed edge path along a ring cut on the ") +
                            (loop_f.empty() ? "first" : "second") + " face");
      pieces.push_back({{vt::ALoop{loop_f}, vt::ALoop{loop_g}}, run.surface});
      continue;
    }
    const auto first = lateral(t, p, run.points.front(), run.side_before, orphans, tol);
    const auto last = lateral(t, p, run.points.back(), run.side_after, orphans, tol);
    std::vector<Vec3> on_f, on_g;
    for (Point2 q : run.points) on_f.push_back(p.frame.to3(q, 0)), on_g.push_back(p.frame.to3(q, -p.d));
    const AVertexId f0 = ensure_vertex(t, on_f.front(), tol), f1 = ensure_vertex(t, on_f.back(), tol);
    const AVertexId g0 = ensure_vertex(t, on_g.front(), tol), g1 = ensure_vertex(t, on_g.back(), tol);
    vt::ALoop loop;
    const auto path_f = edge_path(t, f0, f1, on_f, tol);
    std::reverse(on_g.begin(), on_g.end());
    const auto path_g = edge_path(t, g1, g0, on_g, tol);
    if (path_f.empty() || path_g.empty()) throw Refusal("no edge path along a cut");
    loop.edges = path_f;
    loop.edges.insert(loop.edges.end(), last.begin(), last.end());
    loop.edges.insert(loop.edges.end(), path_g.begin(), path_g.end());
    const auto back = reversed(first);
    loop.edges.insert(loop.edges.end(), back.begin(), back.end());
    pieces.push_back({{loop}, run.surface});
  }
  // Pieces that share an edge form one connected cutting sheet; each sheet splits the cell
  // holding it in two, one after the other (the overlap may be cut off on several sides).
  std::vector<std::size_t> group(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) group[i] = i;
  auto edges_of_piece = [&](std::size_t i) {
    std::set<AEdgeId> es;
    for (const vt::ALoop& l : pieces[i].loops)
      for (const AOrientedEdge& oe : l.edges) es.insert(oe.edge);
    return es;
  };
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (std::size_t j = i + 1; j < pieces.size(); ++j) {
      const auto a = edges_of_piece(i), b = edges_of_piece(j);
      if (std::any_of(a.begin(), a.end(), [&](AEdgeId e) { return b.count(e); })) {
        const std::size_t gi = group[i], gj = group[j];
        for (std::size_t& g : group)
          if (g == gj) g = gi;
      }
    }
  // A sheet that does not separate its cell alone (the cell is a ring, as the corner frame
  // of a box is once its walls are out) is cut together with the next one (cut_sheets).
  std::vector<std::vector<vt::CutPiece>> sheets;
  for (std::size_t g = 0; g < pieces.size(); ++g) {
    std::vector<vt::CutPiece> sheet;
    for (std::size_t i = 0; i < pieces.size(); ++i)
      if (group[i] == g) sheet.push_back(pieces[i]);
    if (!sheet.empty()) sheets.push_back(std::move(sheet));
  }
  const SheetCuts cuts = cut_sheets(t, sheets);
  if (cuts.homeless) throw Refusal("a cutting sheet lies in no cell");
  if (cuts.leftover) throw Refusal("the cutting sheets do not separate the overlap from its cell");
  const std::vector<vt::ABodyId>& touched = cuts.made;
  for (vt::ABodyId cell : touched)
    if (t.body(cell).alive && is_flat(t, cell, tol)) throw Refusal("a cutting piece lies on a face of its cell (a cell of no volume)");
  const vt::Translator tr(design, t);
  for (vt::ABodyId cell : touched)
    if (t.body(cell).alive)
      if (auto plan = plan_for(t, tr, p, cell, tol, reasoner)) return *plan;
  throw Refusal("no cell holds the overlap after the cut");
}

/// Steps 1-4 for every pair of faces that `opt` accepts, under the reasoner's name.
void extract_pairs(const kernel::Model& design, AnalysisTopology& t, Decomposition& out, const ThinSheetOptions& opt,
                   const std::string& reasoner) {
  const double tol = model_tolerance(design);
  std::set<std::pair<std::uint32_t, std::uint32_t>> refused;
  OverlapMemo memo;
  for (;;) {
    std::set<vt::ABodyId> claimed;
    for (const SweepPlan& s : out.sweeps) claimed.insert(s.cell);
    const vt::Translator tr(design, t);
    std::vector<Pair> candidates = candidate_pairs(t, tr, claimed, refused, opt, memo);
    // The pairs an earlier decomposition took first (ThinSheetOptions::preferred), then the
    // largest overlap. A pair whose slab a side face reaches into, or one with a cut
    // segment that has no surface to run along (a blind pocket's wall ends inside the slab),
    // waits until the cells around it have been cut: it is skipped in this round only.
    auto rank = [&](const Pair& c) {
      const vt::Host hf = t.design_host(2, c.f.value()), hg = t.design_host(2, c.g.value());
      if (!hf.design || !hg.design) return opt.preferred.size();
      const kernel::FaceId a(std::min(hf.id, hg.id)), b(std::max(hf.id, hg.id));
      const auto it = std::find(opt.preferred.begin(), opt.preferred.end(), std::pair(a, b));
      return static_cast<std::size_t>(it - opt.preferred.begin());
    };
    std::vector<std::size_t> ranks;
    for (const Pair& c : candidates) ranks.push_back(opt.preferred.empty() ? 0 : rank(c));
    // Largest overlap first, then by id (area_key: mirror faces go by id).
    double largest = 0;
    for (const Pair& c : candidates) largest = std::max(largest, c.area);
    std::vector<long long> keys;
    for (const Pair& c : candidates) keys.push_back(area_key(c.area, largest));
    std::vector<std::size_t> order(candidates.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
      const Pair &a = candidates[i], &b = candidates[j];
      if (ranks[i] != ranks[j]) return ranks[i] < ranks[j];
      return keys[i] > keys[j] || (keys[i] == keys[j] && std::pair(a.f, a.g) < std::pair(b.f, b.g));
    });
    std::vector<Pair> sorted_candidates;
    for (std::size_t i : order) sorted_candidates.push_back(std::move(candidates[i]));
    candidates = std::move(sorted_candidates);
    std::optional<Pair> chosen;
    std::vector<std::vector<Segment>> rings;
    std::optional<std::vector<Run>> runs;
    std::vector<std::string> waiting;
    for (const Pair& c : candidates) {
      rings = classify(t, tr, c, tol);
      const std::string who = reasoner + ": faces " + std::to_string(c.f.value()) + " and " + std::to_string(c.g.value());
      if (reaches_into_slab(t, tr, c, rings, tol)) {
        waiting.push_back(who + ": a side face reaches into the slab between them; left residual");
        continue;
      }
      runs = runs_of(rings, tol);
      if (!runs) {
        waiting.push_back(who + ": a cut has no surface to run along; left residual");
        continue;
      }
      chosen = c;
      break;
    }
    if (!chosen) {
      out.notes.insert(out.notes.end(), waiting.begin(), waiting.end());
      return;
    }
    const Pair p = *chosen;
    const std::string who = reasoner + ": faces " + std::to_string(p.f.value()) + " and " + std::to_string(p.g.value());
    const AnalysisTopology backup = t;
    try {
      if (runs->empty()) {  // nothing to cut: the cell itself is the sheet
        auto plan = plan_for(t, tr, p, p.cell, tol, reasoner);
        if (!plan) throw Refusal("the cell is not a prism between them");
        out.sweeps.push_back(*plan);
      } else {
        out.sweeps.push_back(extract(t, design, p, rings, *runs, tol, reasoner));
      }
    } catch (const Refusal& e) {
      t = backup;
      memo.entries.clear();  // the backup hands out the refused cut's ids again
      refused.insert({p.f.value(), p.g.value()});
      out.notes.push_back(who + ": " + e.what() + "; left residual");
    }
  }
}

}  // namespace

void run_pairs(const kernel::Model& design, AnalysisTopology& t, Decomposition& out, const ThinSheetOptions& opt,
               const std::string& reasoner) {
  extract_pairs(design, t, out, opt, reasoner);
}

void run_thin_sheet(const kernel::Model& design, AnalysisTopology& t, Decomposition& out,
                    const ThinSheetOptions& opt) {
  run_pairs(design, t, out, opt, "thin-sheet");
}

void run_prism(const kernel::Model& design, AnalysisTopology& t, Decomposition& out) {
  ThinSheetOptions opt;
  opt.max_ratio = std::numeric_limits<double>::infinity();
  run_pairs(design, t, out, opt, "prism");
}

}  // namespace vtm::reasoners
