// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/columns.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>

#include "kernel/planar_geometry.h"
#include "kernel/union_find.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/sweepable.h"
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

double height(const AnalysisTopology& t, AFaceId f, Vec3 d) {
  return kernel::dot(t.vertex(t.edge(t.face(f).loops[0].edges[0].edge).start).point, d);
}

/// A slab's level faces: bottoms at z0, tops at z1 (z0 < z1), each sorted by id.
struct Levels {
  double z0 = 1e300, z1 = -1e300;
  std::vector<AFaceId> bottoms, tops;
};

Levels levels_of(const AnalysisTopology& t, ABodyId cell, Vec3 d, double tol) {
  Levels out;
  std::tie(out.z0, out.z1) = cell_extent_along(t, cell, d);
  for (const vt::AOrientedFace& of : t.body(cell).faces) {
    if (!is_level(t, of.face, d)) continue;
    const double z = height(t, of.face, d);
    if (std::abs(z - out.z0) <= tol) out.bottoms.push_back(of.face);
    else if (std::abs(z - out.z1) <= tol) out.tops.push_back(of.face);
    else throw Refusal("face " + std::to_string(of.face.value()) + " is a level inside the slab");
  }
  return out;
}

/// The top face with bottom f's outline: the same area and centroid across d.
AFaceId twin_of(const vt::Translator& tr, AFaceId f, const std::vector<AFaceId>& tops, Vec3 d, double tol) {
  const double area = tr.face_area(f);
  const Vec3 c = tr.face_centroid(f);
  AFaceId found;
  for (AFaceId g : tops) {
    const Vec3 off = tr.face_centroid(g) - c;
    const Vec3 across = off - kernel::dot(off, d) * d;
    if (std::abs(tr.face_area(g) - area) <= 1e-6 * area && kernel::norm(across) <= 100 * tol) {
      if (found.valid()) throw Refusal("two top faces match bottom face " + std::to_string(f.value()));
      found = g;
    }
  }
  if (!found.valid()) throw Refusal("bottom face " + std::to_string(f.value()) + " has no top face with its outline");
  return found;
}

bool on_loops(const AnalysisTopology& t, AFaceId f, AVertexId v) {
  for (const vt::ALoop& l : t.face(f).loops)
    for (const AOrientedEdge& oe : l.edges)
      if (t.edge(oe.edge).start == v || t.edge(oe.edge).end == v) return true;
  return false;
}

/// The run of face g's loop from vertex a to vertex b (either way round) whose points all lie
/// within tol of `along` and whose length is its length; empty if there is none.
std::vector<AOrientedEdge> run_on(const AnalysisTopology& t, AFaceId g, AVertexId a, AVertexId b,
                                  const std::vector<Vec3>& along, double tol) {
  const double length = kernel::polyline_length(along);
  for (const vt::ALoop& l : t.face(g).loops) {
    const std::size_t n = l.edges.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (t.start_of(l.edges[i]) != a) continue;
      for (int dir : {1, -1}) {
        std::vector<AOrientedEdge> run;
        double len = 0;
        bool fits = true;
        for (std::size_t k = 0; k < n && fits; ++k) {
          const AOrientedEdge oe = dir > 0 ? l.edges[(i + k) % n] : reversed(l.edges[(i + n - 1 - k) % n]);
          for (const Vec3& q : t.edge(oe.edge).polyline) fits = fits && dist_to_polyline(q, along) <= tol;
          len += kernel::polyline_length(t.edge(oe.edge).polyline);
          run.push_back(oe);
          if (t.end_of(oe) == b) break;
        }
        if (fits && t.end_of(run.back()) == b && std::abs(len - length) <= 10 * tol)
          return run;
      }
    }
  }
  return {};
}

/// The surface of the strip from polyline `poly` along d: a plane along a straight edge, a
/// cylinder about d along an arc (a faceted one: the circle through its ends and middle).
kernel::Surface strip_surface(const std::vector<Vec3>& poly, Vec3 d, double tol) {
  const Vec3 a = poly.front(), b = poly.back();
  const bool closed = kernel::distance(a, b) <= tol;
  if (!closed) {
    const Vec3 along = kernel::normalized(b - a);
    bool straight = true;
    for (const Vec3& q : poly) straight = straight && kernel::norm(kernel::cross(q - a, along)) <= tol;
    if (straight) return kernel::Plane{a, kernel::normalized(kernel::cross(b - a, d))};
  }
  if (poly.size() < (closed ? 4u : 3u)) throw Refusal("an edge of a column is neither straight nor an arc");
  const Frame fr = frame_of(a, d);
  const Point2 p = fr.to2(a), q = fr.to2(poly[closed ? poly.size() / 3 : poly.size() / 2]),
               r = fr.to2(closed ? poly[2 * poly.size() / 3] : b);
  const double det = 2 * ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
  if (std::abs(det) < 1e-300) throw Refusal("an edge of a column is neither straight nor an arc");
  const double qq = (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]);
  const double rr = (r[0] - p[0]) * (r[0] - p[0]) + (r[1] - p[1]) * (r[1] - p[1]);
  const Point2 c{p[0] + ((r[1] - p[1]) * qq - (q[1] - p[1]) * rr) / det, p[1] + ((q[0] - p[0]) * rr - (r[0] - p[0]) * qq) / det};
  const double radius = std::hypot(p[0] - c[0], p[1] - c[1]);
  for (const Vec3& x : poly) {
    const Point2 y = fr.to2(x);
    // Faceted: points between the facets' corners lie on chords, up to r (1 - cos(pi / n))
    // inside the circle (13 % for six facets).
    if (std::abs(std::hypot(y[0] - c[0], y[1] - c[1]) - radius) > std::max(10 * tol, 0.15 * radius))
      throw Refusal("an edge of a column is neither straight nor an arc");
  }
  return kernel::Cylinder{fr.to3(c), d, radius};
}

/// Cuts the column over bottom f (twin g) off `cell`; returns the column's cell and appends
/// what is left of the cell (one piece or several) to `rests`.
ABodyId cut_one(AnalysisTopology& t, ABodyId cell, AFaceId f, AFaceId g, Vec3 d, double h, double tol,
                std::vector<ABodyId>& rests) {
  std::map<AVertexId, std::vector<AOrientedEdge>> up;  // bottom vertex -> edges up to its top vertex
  auto vertical = [&](AVertexId v) -> std::vector<AOrientedEdge> {
    if (auto it = up.find(v); it != up.end()) return it->second;
    const Vec3 p = t.vertex(v).point, q = p + h * d;
    const auto top = vertex_on_face(t, g, q, tol);
    if (!top) throw Refusal("no vertex of top face " + std::to_string(g.value()) + " above vertex " + std::to_string(v.value()));
    std::vector<AOrientedEdge> path = edge_path(t, v, *top, {p, q}, tol);
    if (path.empty()) {
      AFaceId wall;
      for (const vt::AOrientedFace& of : t.body(cell).faces)
        if (!is_level(t, of.face, d) && on_loops(t, of.face, v) && on_loops(t, of.face, *top)) {
          wall = of.face;
          break;
        }
      if (wall.valid()) {
        path = straight_path(t, cell, t.face(wall).surface, v, *top, tol);
      } else {
        const AEdgeId e = t.add_orphan_edge(v, *top);
        path = {{e, t.edge(e).start == v ? kernel::Sense::Forward : kernel::Sense::Reversed}};
      }
    }
    return up[v] = path;
  };
  // The edges of f where it meets another bottom face of the cell: the strips' feet.
  std::vector<AOrientedEdge> feet;
  std::vector<AFaceId> beside;  // per foot, the bottom face across it
  for (const vt::ALoop& l : t.face(f).loops)
    for (const AOrientedEdge& oe : l.edges)
      for (AFaceId x : t.faces_of(oe.edge))
        if (x != f && bounds(t, x, cell) && is_level(t, x, d)) {
          feet.push_back(oe), beside.push_back(x);
          break;
        }
  std::vector<vt::CutPiece> pieces;
  for (const AOrientedEdge& oe : feet) {
    const AVertexId a = t.start_of(oe), b = t.end_of(oe);
    std::vector<Vec3> foot = t.edge(oe.edge).polyline;
    if (oe.sense == kernel::Sense::Reversed) std::reverse(foot.begin(), foot.end());
    const kernel::Surface surface = strip_surface(foot, d, tol);
    const auto up_a = vertical(a), up_b = vertical(b);
    std::vector<Vec3> head;
    for (auto it = foot.rbegin(); it != foot.rend(); ++it) head.push_back(*it + h * d);
    const AVertexId ta = t.end_of(up_a.back()), tb = t.end_of(up_b.back());
    const auto top = run_on(t, g, tb, ta, head, tol);
    if (top.empty()) throw Refusal("no edge path on top face " + std::to_string(g.value()) + " above edge " + std::to_string(oe.edge.value()));
    vt::ALoop loop;
    loop.edges.push_back(oe);
    loop.edges.insert(loop.edges.end(), up_b.begin(), up_b.end());
    loop.edges.insert(loop.edges.end(), top.begin(), top.end());
    const auto down_a = reversed(up_a);
    loop.edges.insert(loop.edges.end(), down_a.begin(), down_a.end());
    pieces.push_back({{loop}, surface});
  }
  // The strips leave the column and one or more rests (a column across the slab has one on
  // each side): the cell's faces fall into parts joined by edges no strip uses. The strips
  // beside one rest form the sheet that cuts it off, one rest after the other.
  std::set<AEdgeId> strip_edges;
  for (const vt::CutPiece& p : pieces)
    for (const vt::ALoop& l : p.loops)
      for (const AOrientedEdge& oe : l.edges) strip_edges.insert(oe.edge);
  const auto& faces = t.body(cell).faces;
  std::map<AFaceId, std::uint32_t> index;
  for (const vt::AOrientedFace& of : faces) index.emplace(of.face, static_cast<std::uint32_t>(index.size()));
  kernel::UnionFind part(faces.size());
  std::map<AEdgeId, std::uint32_t> first_user;
  for (const vt::AOrientedFace& of : faces)
    for (const vt::ALoop& l : t.face(of.face).loops)
      for (const AOrientedEdge& oe : l.edges) {
        if (strip_edges.count(oe.edge)) continue;
        const auto [it, fresh] = first_user.emplace(oe.edge, index.at(of.face));
        if (!fresh) part.unite(it->second, index.at(of.face));
      }
  std::vector<std::size_t> group(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    group[i] = i;
    for (std::size_t j = 0; j < i; ++j)
      if (part.find(index.at(beside[j])) == part.find(index.at(beside[i]))) {
        group[i] = group[j];
        break;
      }
  }
  std::vector<std::vector<vt::CutPiece>> sheets(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) sheets[group[i]].push_back(pieces[i]);
  const SheetCuts cuts = cut_sheets(t, sheets);
  if (cuts.homeless) throw Refusal("a strip round bottom face " + std::to_string(f.value()) + " lies in no cell");
  if (cuts.leftover) throw Refusal("the strips round bottom face " + std::to_string(f.value()) + " do not cut its column off");
  const std::vector<ABodyId>& made = cuts.made;
  ABodyId column;
  for (ABodyId b : made)
    if (t.body(b).alive && bounds(t, f, b)) column = b;
  if (!column.valid()) throw Refusal("no cell holds bottom face " + std::to_string(f.value()) + " after the cut");
  for (ABodyId b : made)
    if (t.body(b).alive && b != column && std::find(rests.begin(), rests.end(), b) == rests.end()) rests.push_back(b);
  return column;
}

/// The column's plan: swept along d from f to g, every other face a wall. Refused unless its
/// only level faces are the source and the target and its walls map along d.
SweepPlan column_plan(const AnalysisTopology& t, ABodyId column, AFaceId f, AFaceId g, Vec3 d, double h,
                      const std::string& reasoner) {
  SweepPlan plan{column, f, g, {}, d, h, reasoner};
  for (const vt::AOrientedFace& of : t.body(column).faces)
    if (of.face != f && of.face != g) plan.walls.push_back(of.face);
  std::sort(plan.walls.begin(), plan.walls.end());
  for (AFaceId w : plan.walls)
    if (is_level(t, w, d))
      throw Refusal("column " + std::to_string(plan.cell.value()) + " has a third level face " + std::to_string(w.value()));
  if (!walls_contain(t, plan)) throw Refusal("a wall of column " + std::to_string(plan.cell.value()) + " does not map along the sweep");
  return plan;
}

}  // namespace

void cut_columns(AnalysisTopology& t, const kernel::Model& design, ABodyId slab, Vec3 d, double tol,
                 const std::string& reasoner, std::vector<SweepPlan>& plans) {
  const AnalysisTopology backup = t;
  std::vector<SweepPlan> made;
  try {
    std::vector<ABodyId> work{slab};
    while (!work.empty()) {
      const ABodyId cell = work.back();
      work.pop_back();
      const Levels lv = levels_of(t, cell, d, tol);
      if (lv.bottoms.size() != lv.tops.size() || lv.bottoms.empty())
        throw Refusal("cell " + std::to_string(cell.value()) + " has " + std::to_string(lv.bottoms.size()) + " bottom and " +
                      std::to_string(lv.tops.size()) + " top faces");
      const vt::Translator tr(design, t);
      // Smallest first, then by id (area_key: mirror faces go by id).
      std::vector<std::pair<long long, AFaceId>> by_area;
      double largest = 0;
      for (AFaceId f : lv.bottoms) largest = std::max(largest, tr.face_area(f));
      for (AFaceId f : lv.bottoms) by_area.emplace_back(area_key(tr.face_area(f), largest), f);
      std::sort(by_area.begin(), by_area.end());
      const AFaceId f = by_area.front().second;
      const AFaceId g = twin_of(tr, f, lv.tops, d, tol);
      const double h = lv.z1 - lv.z0;
      std::vector<ABodyId> rests;
      const ABodyId column = lv.bottoms.size() == 1 ? cell : cut_one(t, cell, f, g, d, h, tol, rests);
      made.push_back(column_plan(t, column, f, g, d, h, reasoner));
      // Last in, first out, lowest id on top: the order does not depend on the stack's size.
      std::sort(rests.rbegin(), rests.rend());
      work.insert(work.end(), rests.begin(), rests.end());
    }
  } catch (const Refusal&) {
    t = backup;
    throw;
  }
  plans.insert(plans.end(), made.begin(), made.end());
}

}  // namespace vtm::reasoners
