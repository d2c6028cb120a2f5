// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/residual_fill.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "hexmesh/quality.h"
#include "hexmesh/tetgen_backend.h"
#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

using kernel::Vec3;
using Idx = std::uint32_t;
using Tri = std::array<Idx, 3>;

double det(Vec3 a, Vec3 b, Vec3 c) { return dot(a, cross(b, c)); }
double orient(Vec3 a, Vec3 b, Vec3 c, Vec3 d) { return det(b - a, c - a, d - a); }

// ---------------------------------------------------------------------------------------------
// Axis-aligned boxes and a static tree over them (median splits on the longest axis; ties by
// index, so the tree and every query's answer are deterministic).

struct Box {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
  void add(Vec3 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  void add(const Box& b) {
    add(b.lo);
    add(b.hi);
  }
  Box inflated(double e) const { return {lo - Vec3{e, e, e}, hi + Vec3{e, e, e}}; }
  bool overlaps(const Box& b) const {
    return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y && lo.z <= b.hi.z && b.lo.z <= hi.z;
  }
  Vec3 centre() const { return 0.5 * (lo + hi); }
};

class BoxTree {
 public:
  explicit BoxTree(std::vector<Box> boxes) : boxes_(std::move(boxes)), order_(boxes_.size()) {
    std::iota(order_.begin(), order_.end(), Idx{0});
    if (!boxes_.empty()) build(0, static_cast<Idx>(boxes_.size()));
  }
  /// The indices of the boxes overlapping q, ascending.
  std::vector<Idx> query(const Box& q) const {
    std::vector<Idx> out;
    if (!nodes_.empty()) visit(0, q, out);
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  struct TreeNode {
    Box box;
    Idx begin = 0, end = 0;
    int left = -1, right = -1;
  };
  int build(Idx begin, Idx end) {
    const int me = static_cast<int>(nodes_.size());
    nodes_.push_back({});
    Box box, centres;
    for (Idx k = begin; k < end; ++k) {
      box.add(boxes_[order_[k]]);
      centres.add(boxes_[order_[k]].centre());
    }
    nodes_[me].box = box;
    nodes_[me].begin = begin;
    nodes_[me].end = end;
    if (end - begin <= 8) return me;
    const Vec3 ext = centres.hi - centres.lo;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    std::sort(order_.begin() + begin, order_.begin() + end, [&](Idx a, Idx b) {
      const double ca = boxes_[a].centre()[axis], cb = boxes_[b].centre()[axis];
      return ca != cb ? ca < cb : a < b;
    });
    const Idx mid = begin + (end - begin) / 2;
    const int l = build(begin, mid);
    const int r = build(mid, end);
    nodes_[me].left = l;
    nodes_[me].right = r;
    return me;
  }
  void visit(int n, const Box& q, std::vector<Idx>& out) const {
    const TreeNode& t = nodes_[n];
    if (!t.box.overlaps(q)) return;
    if (t.left < 0) {
      for (Idx k = t.begin; k < t.end; ++k)
        if (boxes_[order_[k]].overlaps(q)) out.push_back(order_[k]);
      return;
    }
    visit(t.left, q, out);
    visit(t.right, q, out);
  }
  std::vector<Box> boxes_;
  std::vector<Idx> order_;
  std::vector<TreeNode> nodes_;
};

// ---------------------------------------------------------------------------------------------
// Intersection tests, closed (touching within eps counts as crossing: an apex must keep clear).

int dominant_axis(Vec3 n) {
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  return ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
}
struct P2 {
  double u, v;
};
P2 drop(Vec3 p, int axis) { return axis == 0 ? P2{p.y, p.z} : (axis == 1 ? P2{p.z, p.x} : P2{p.x, p.y}); }
double cross2(P2 o, P2 a, P2 b) { return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u); }

bool point_in_triangle_2d(P2 p, P2 a, P2 b, P2 c, double eps) {
  const double s = cross2(a, b, c) >= 0 ? 1 : -1;
  auto side = [&](P2 x, P2 y) {
    const double len = std::hypot(y.u - x.u, y.v - x.v);
    return s * cross2(x, y, p) >= -eps * len;
  };
  return side(a, b) && side(b, c) && side(c, a);
}

/// Do segments pq and ab meet (within eps)? Collinear ones meet only where their spans along
/// the line overlap (two edges of one straight grid line, a quad apart, do not).
bool segments_cross_2d(P2 p, P2 q, P2 a, P2 b, double eps) {
  const double l1 = std::hypot(q.u - p.u, q.v - p.v), l2 = std::hypot(b.u - a.u, b.v - a.v);
  const double d1 = cross2(a, b, p), d2 = cross2(a, b, q), d3 = cross2(p, q, a), d4 = cross2(p, q, b);
  const double t1 = eps * l2, t2 = eps * l1;
  if ((d1 > t1 && d2 > t1) || (d1 < -t1 && d2 < -t1) || (d3 > t2 && d4 > t2) || (d3 < -t2 && d4 < -t2)) return false;
  const bool collinear = std::abs(d1) <= t1 && std::abs(d2) <= t1 && std::abs(d3) <= t2 && std::abs(d4) <= t2;
  if (!collinear || l1 == 0) return true;
  const double du = (q.u - p.u) / l1, dv = (q.v - p.v) / l1;  // a and b along pq, from p
  const double sa = (a.u - p.u) * du + (a.v - p.v) * dv, sb = (b.u - p.u) * du + (b.v - p.v) * dv;
  return std::max(std::min(sa, sb), 0.0) <= std::min(std::max(sa, sb), l1) + eps;
}

/// Does segment pq meet triangle abc (within eps)?
bool segment_hits_triangle(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c, double eps) {
  const Vec3 n = cross(b - a, c - a);
  const double nn = norm(n);
  if (nn == 0) return false;
  const Vec3 u = n / nn;
  const double sp = dot(u, p - a), sq = dot(u, q - a);
  if ((sp > eps && sq > eps) || (sp < -eps && sq < -eps)) return false;
  const int axis = dominant_axis(n);
  const P2 a2 = drop(a, axis), b2 = drop(b, axis), c2 = drop(c, axis);
  if (std::abs(sp) <= eps && std::abs(sq) <= eps) {  // coplanar
    const P2 p2 = drop(p, axis), q2 = drop(q, axis);
    return point_in_triangle_2d(p2, a2, b2, c2, eps) || point_in_triangle_2d(q2, a2, b2, c2, eps) ||
           segments_cross_2d(p2, q2, a2, b2, eps) || segments_cross_2d(p2, q2, b2, c2, eps) ||
           segments_cross_2d(p2, q2, c2, a2, eps);
  }
  const double t = std::clamp(sp / (sp - sq), 0.0, 1.0);
  const Vec3 x = p + t * (q - p);
  auto inside = [&](Vec3 e0, Vec3 e1) { return dot(cross(e1 - e0, x - e0), u) >= -eps * norm(e1 - e0); };
  return inside(a, b) && inside(b, c) && inside(c, a);
}

/// Do two triangles meet anywhere but in the vertices and edge they share (ids: vertex
/// identity)? Sharing an edge, they clash only folded onto each other (coplanar, the third
/// vertices on the same side); sharing a vertex, where an edge opposite it meets the other.
bool triangles_clash(const Tri& ia, const std::array<Vec3, 3>& a, const Tri& ib, const std::array<Vec3, 3>& b,
                     double eps) {
  int shared = 0, sa[3] = {-1, -1, -1};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ia[i] == ib[j]) {
        sa[i] = j;
        ++shared;
      }
  if (shared == 0) {
    for (int i = 0; i < 3; ++i) {
      if (segment_hits_triangle(a[i], a[(i + 1) % 3], b[0], b[1], b[2], eps)) return true;
      if (segment_hits_triangle(b[i], b[(i + 1) % 3], a[0], a[1], a[2], eps)) return true;
    }
    return false;
  }
  if (shared == 1) {
    const int i = sa[0] >= 0 ? 0 : (sa[1] >= 0 ? 1 : 2), j = sa[i];
    return segment_hits_triangle(a[(i + 1) % 3], a[(i + 2) % 3], b[0], b[1], b[2], eps) ||
           segment_hits_triangle(b[(j + 1) % 3], b[(j + 2) % 3], a[0], a[1], a[2], eps);
  }
  if (shared == 2) {
    const int i = sa[0] < 0 ? 0 : (sa[1] < 0 ? 1 : 2);  // a's third vertex
    int j = 0;
    while (ia[0] == ib[j] || ia[1] == ib[j] || ia[2] == ib[j]) ++j;  // b's third vertex
    const Vec3 u = a[(i + 1) % 3], w = a[(i + 2) % 3], e = w - u;
    const Vec3 nc = cross(e, a[i] - u), nd = cross(e, b[j] - u);
    const double s = norm(nc) > 0 ? dot(nc / norm(nc), b[j] - u) : 0;
    return std::abs(s) <= std::max(eps, 1e-6 * norm(b[j] - u)) && dot(nc, nd) > 0;
  }
  return false;
}

/// The four corner tets of a pyramid (the tets of both diagonal splits): a point in any of
/// them (within eps of the faces) is in the pyramid.
bool point_in_pyramid(const std::array<Vec3, 5>& p, Vec3 x, double eps) {
  constexpr int kTets[4][4] = {{0, 1, 2, 4}, {0, 2, 3, 4}, {0, 1, 3, 4}, {1, 2, 3, 4}};
  for (const auto& t : kTets) {
    const Vec3 a = p[t[0]], b = p[t[1]], c = p[t[2]], d = p[t[3]];
    const double v = orient(a, b, c, d);
    if (v == 0) continue;
    const double s = v > 0 ? 1 : -1;
    auto face_ok = [&](Vec3 f0, Vec3 f1, Vec3 f2) {  // x on the tet's side of face f0 f1 f2
      const Vec3 n = cross(f1 - f0, f2 - f0);
      const double nn = norm(n);
      return nn > 0 && s * dot(n, x - f0) / nn >= -eps;
    };
    // Faces with normals towards the fourth node (for v > 0): (a,b,c)->d, (a,c,d)->b, (a,d,b)->c, (b,d,c)->a.
    if (face_ok(a, b, c) && face_ok(a, c, d) && face_ok(a, d, b) && face_ok(b, d, c)) return true;
  }
  return false;
}

std::string edge_name(std::uint32_t a, std::uint32_t b) {
  return std::to_string(std::min(a, b)) + "-" + std::to_string(std::max(a, b));
}

// ---------------------------------------------------------------------------------------------
// The pyramid layer.

struct Pyramids {
  const std::vector<Vec3>& pts;                        // boundary points, local index
  const std::vector<std::array<Idx, 4>>& quads;        // hex quads, local indices
  const std::vector<Tri>& boundary;                    // every boundary triangle, local indices
  const std::vector<int>& boundary_quad;               // its hex quad, or -1
  const BoxTree& boundary_tree;
  double eps;
  Idx n_pts;                                           // apex of quad i: id n_pts + i
  std::vector<Vec3> centre, normal;
  std::vector<double> h;
  std::vector<int> lowerings;

  std::array<Vec3, 5> points(std::size_t i) const {
    const auto& q = quads[i];
    return {pts[q[0]], pts[q[1]], pts[q[2]], pts[q[3]], centre[i] + h[i] * normal[i]};
  }
  Tri side_ids(std::size_t i, int k) const {
    return {quads[i][k], quads[i][(k + 1) % 4], static_cast<Idx>(n_pts + i)};
  }
  static std::array<Vec3, 3> side_pts(const std::array<Vec3, 5>& p, int k) { return {p[k], p[(k + 1) % 4], p[4]}; }
  Box box(std::size_t i) const {
    Box b;
    for (const Vec3& p : points(i)) b.add(p);
    return b.inflated(eps);
  }

  /// The pyramid of quad i against the boundary: positive, no side crossing a boundary
  /// triangle, no boundary node inside.
  bool fits_boundary(std::size_t i) const {
    const auto p = points(i);
    if (!(scaled_jacobian(ElementType::Pyramid5, p) > 0)) return false;
    const auto& q = quads[i];
    for (Idx t : boundary_tree.query(box(i))) {
      if (boundary_quad[t] == static_cast<int>(i)) continue;
      const Tri& ti = boundary[t];
      const std::array<Vec3, 3> tp{pts[ti[0]], pts[ti[1]], pts[ti[2]]};
      for (int k = 0; k < 4; ++k)
        if (triangles_clash(side_ids(i, k), side_pts(p, k), ti, tp, eps)) return false;
      for (Idx v : ti)
        if (std::find(q.begin(), q.end(), v) == q.end() && point_in_pyramid(p, pts[v], eps)) return false;
    }
    return true;
  }

  /// Do the pyramids of quads i and j overlap?
  bool clash(std::size_t i, std::size_t j) const {
    const auto pi = points(i), pj = points(j);
    for (int k = 0; k < 4; ++k)
      for (int l = 0; l < 4; ++l)
        if (triangles_clash(side_ids(i, k), side_pts(pi, k), side_ids(j, l), side_pts(pj, l), eps)) return true;
    return point_in_pyramid(pi, pj[4], eps) || point_in_pyramid(pj, pi[4], eps);
  }
};

Diagnostic pyramid_error(std::size_t i, const std::array<std::uint32_t, 4>& ids, const std::string& why) {
  Diagnostic d{"pyramid",
               "fill_residual: hex quad " + std::to_string(i) + " (nodes " + std::to_string(ids[0]) + " " +
                   std::to_string(ids[1]) + " " + std::to_string(ids[2]) + " " + std::to_string(ids[3]) +
                   ") gets no valid pyramid: " + why,
               {"quad " + std::to_string(i)}};
  for (std::uint32_t v : ids) d.entities.push_back(std::to_string(v));
  return d;
}

struct FaceKey {
  Tri key;   // sorted point indices
  Idx owner;  // 4 * tet + local face, or the surface triangle
  friend bool operator<(const FaceKey& a, const FaceKey& b) { return a.key != b.key ? a.key < b.key : a.owner < b.owner; }
};
constexpr Idx kNone = std::numeric_limits<Idx>::max();
Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}

/// Where the ray from o along d first meets triangle abc beyond o (t > 0), or infinity.
double ray_hit(Vec3 o, Vec3 d, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 e1 = b - a, e2 = c - a, pv = cross(d, e2);
  const double dt = dot(e1, pv);
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (dt == 0) return inf;
  const Vec3 tv = o - a;
  const double u = dot(tv, pv) / dt;
  if (u < 0 || u > 1) return inf;
  const Vec3 qv = cross(tv, e1);
  const double v = dot(d, qv) / dt;
  if (v < 0 || u + v > 1) return inf;
  const double t = dot(e2, qv) / dt;
  return t > 0 ? t : inf;
}

/// A point inside each void of a closed surface whose normals point into the region: the
/// shells (edge-connected triangles) enclosing a negative volume. The point is half way along
/// the ray from the centroid of the shell's largest triangle (the first on a tie) into the
/// void to the next triangle it meets. O(triangles) per void.
std::vector<Vec3> void_points(const std::vector<Vec3>& p, const std::vector<Tri>& tris) {
  // Shells: union-find over triangles sharing an edge (each edge in two triangles).
  std::vector<Idx> parent(tris.size());
  std::iota(parent.begin(), parent.end(), Idx{0});
  auto find = [&](Idx x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::pair<std::pair<Idx, Idx>, Idx>> edges;
  edges.reserve(3 * tris.size());
  for (Idx t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Idx a = tris[t][k], b = tris[t][(k + 1) % 3];
      edges.push_back({{std::min(a, b), std::max(a, b)}, t});
    }
  std::sort(edges.begin(), edges.end());
  for (std::size_t k = 1; k < edges.size(); ++k)
    if (edges[k].first == edges[k - 1].first) {
      const Idx a = find(edges[k].second), b = find(edges[k - 1].second);
      parent[std::max(a, b)] = std::min(a, b);  // the root is the shell's first triangle
    }
  std::vector<double> six_v(tris.size(), 0), largest(tris.size(), -1);
  std::vector<Idx> pick(tris.size(), 0);
  for (Idx t = 0; t < tris.size(); ++t) {
    const Idx r = find(t);
    const Vec3 o = p[tris[r][0]], a = p[tris[t][0]], b = p[tris[t][1]], c = p[tris[t][2]];
    six_v[r] -= det(a - o, b - o, c - o);
    const double area = norm(cross(b - a, c - a));
    if (area > largest[r]) {
      largest[r] = area;
      pick[r] = t;
    }
  }
  std::vector<Vec3> holes;
  for (Idx r = 0; r < tris.size(); ++r) {
    if (find(r) != r || !(six_v[r] < 0)) continue;
    const Tri& f = tris[pick[r]];
    const Vec3 c = (p[f[0]] + p[f[1]] + p[f[2]]) / 3.0;
    const Vec3 into_void = -normalized(cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]));
    double t = std::numeric_limits<double>::infinity();
    for (Idx u = 0; u < tris.size(); ++u)
      if (u != pick[r]) t = std::min(t, ray_hit(c, into_void, p[tris[u][0]], p[tris[u][1]], p[tris[u][2]]));
    if (std::isfinite(t)) holes.push_back(c + 0.5 * t * into_void);
  }
  return holes;
}

}  // namespace

Expected<ResidualMesh> fill_residual(const ResidualBoundary& bd, const ResidualOptions& opt,
                                     const ResidualNumbering& numbering) {
  VTM_REQUIRE(std::isfinite(opt.size) && opt.size > 0, "fill_residual: size must be > 0");
  VTM_REQUIRE(std::isfinite(opt.radius_edge) && opt.radius_edge >= 0, "fill_residual: radius_edge must be >= 0");
  VTM_REQUIRE(std::isfinite(opt.apex_height) && opt.apex_height > 0, "fill_residual: apex_height must be > 0");
  VTM_REQUIRE(opt.max_lowerings >= 0, "fill_residual: max_lowerings must be >= 0");
  VTM_REQUIRE(!bd.hex_quads.empty() || !bd.own_quads.empty() || !bd.own_triangles.empty(),
              "fill_residual: no boundary face");

  // Node ids -> local indices (the position in bd.nodes).
  std::vector<std::pair<std::uint32_t, Idx>> by_id;
  by_id.reserve(bd.nodes.size());
  for (Idx k = 0; k < bd.nodes.size(); ++k) {
    VTM_REQUIRE(bd.nodes[k].id >= 1, "fill_residual: node id 0");
    VTM_REQUIRE(bd.nodes[k].id < numbering.first_node, "fill_residual: first_node must exceed every boundary id");
    by_id.push_back({bd.nodes[k].id, k});
  }
  std::sort(by_id.begin(), by_id.end());
  for (std::size_t k = 1; k < by_id.size(); ++k)
    VTM_REQUIRE(by_id[k].first != by_id[k - 1].first, "fill_residual: node id " + std::to_string(by_id[k].first) + " twice");
  auto local = [&](std::uint32_t id) {
    const auto it = std::lower_bound(by_id.begin(), by_id.end(), std::pair<std::uint32_t, Idx>{id, 0});
    VTM_REQUIRE(it != by_id.end() && it->first == id, "fill_residual: face node " + std::to_string(id) + " is no node");
    return it->second;
  };
  auto distinct = [](const auto& f) {
    for (std::size_t a = 0; a < f.size(); ++a)
      for (std::size_t b = a + 1; b < f.size(); ++b)
        if (f[a] == f[b]) return false;
    return true;
  };

  // 1. Closed and consistently oriented: every edge in two faces, once each way.
  {
    struct Use {
      std::uint32_t lo, hi;
      int dir;
      bool operator<(const Use& o) const { return lo != o.lo ? lo < o.lo : (hi != o.hi ? hi < o.hi : dir < o.dir); }
    };
    std::vector<Use> uses;
    auto add_face = [&](const auto& f) {
      VTM_REQUIRE(distinct(f), "fill_residual: a face repeats a node");
      for (std::size_t k = 0; k < f.size(); ++k) {
        const std::uint32_t a = f[k], b = f[(k + 1) % f.size()];
        local(a);
        uses.push_back({std::min(a, b), std::max(a, b), a < b ? 1 : -1});
      }
    };
    for (const auto& f : bd.hex_quads) add_face(f);
    for (const auto& f : bd.own_quads) add_face(f);
    for (const auto& f : bd.own_triangles) add_face(f);
    std::sort(uses.begin(), uses.end());
    for (std::size_t k = 0; k < uses.size();) {
      std::size_t e = k;
      while (e < uses.size() && uses[e].lo == uses[k].lo && uses[e].hi == uses[k].hi) ++e;
      const std::string name = edge_name(uses[k].lo, uses[k].hi);
      if (e - k != 2)
        return Diagnostic{"not_closed",
                          "fill_residual: boundary edge " + name + " is in " + std::to_string(e - k) +
                              " faces (a closed boundary has every edge in two)",
                          {name}};
      if (uses[k].dir == uses[k + 1].dir)
        return Diagnostic{"not_closed",
                          "fill_residual: boundary edge " + name +
                              " runs the same way in both its faces (one of them is oriented against the other)",
                          {name}};
      k = e;
    }
  }

  // Local points and faces.
  std::vector<Vec3> pts(bd.nodes.size());
  for (Idx k = 0; k < bd.nodes.size(); ++k) pts[k] = bd.nodes[k].point;
  const double scale = kernel::diagonal(pts);
  const double eps = 1e-9 * scale;
  auto to_local4 = [&](const std::array<std::uint32_t, 4>& f) {
    return std::array<Idx, 4>{local(f[0]), local(f[1]), local(f[2]), local(f[3])};
  };
  auto split = [&](const std::array<Idx, 4>& q) {  // by the shorter diagonal, 0-2 on a tie
    if (distance(pts[q[0]], pts[q[2]]) <= distance(pts[q[1]], pts[q[3]]))
      return std::array<Tri, 2>{Tri{q[0], q[1], q[2]}, Tri{q[0], q[2], q[3]}};
    return std::array<Tri, 2>{Tri{q[0], q[1], q[3]}, Tri{q[1], q[2], q[3]}};
  };
  std::vector<std::array<Idx, 4>> hex(bd.hex_quads.size());
  for (std::size_t i = 0; i < hex.size(); ++i) hex[i] = to_local4(bd.hex_quads[i]);
  std::vector<Tri> own;  // own faces as triangles, normals into the residual
  for (const auto& f : bd.own_quads)
    for (const Tri& t : split(to_local4(f))) own.push_back(t);
  for (const auto& f : bd.own_triangles) own.push_back({local(f[0]), local(f[1]), local(f[2])});

  // Orientation: with inward normals the enclosed volume is minus the divergence sum.
  {
    const Vec3 o = pts[own.empty() ? hex[0][0] : own[0][0]];
    double six_v = 0;
    for (const Tri& t : own) six_v -= det(pts[t[0]] - o, pts[t[1]] - o, pts[t[2]] - o);
    for (const auto& q : hex) {
      const Vec3 a = pts[q[0]] - o, b = pts[q[1]] - o, c = pts[q[2]] - o, d = pts[q[3]] - o;
      six_v -= 0.5 * (det(a, b, c) + det(a, c, d) + det(a, b, d) + det(b, c, d));
    }
    if (!(six_v > 0))
      return Diagnostic{"orientation",
                        "fill_residual: the boundary faces enclose the volume " + std::to_string(six_v / 6) +
                            " <= 0: they must be given with their normals into the residual",
                        {}};
  }

  // 2. Pyramids, on a boundary that does not cross itself.
  std::vector<Tri> boundary = own;
  std::vector<int> boundary_quad(own.size(), -1);
  for (std::size_t i = 0; i < hex.size(); ++i)
    for (const Tri& t : split(hex[i])) {
      boundary.push_back(t);
      boundary_quad.push_back(static_cast<int>(i));
    }
  std::vector<Box> tri_boxes(boundary.size());
  for (std::size_t t = 0; t < boundary.size(); ++t) {
    for (Idx v : boundary[t]) tri_boxes[t].add(pts[v]);
    tri_boxes[t] = tri_boxes[t].inflated(eps);
  }
  const BoxTree boundary_tree(tri_boxes);
  for (Idx t = 0; t < boundary.size(); ++t) {
    const Tri& a = boundary[t];
    const std::array<Vec3, 3> ap{pts[a[0]], pts[a[1]], pts[a[2]]};
    for (Idx u : boundary_tree.query(tri_boxes[t])) {
      if (u <= t) continue;
      const Tri& c = boundary[u];
      if (!triangles_clash(a, ap, c, {pts[c[0]], pts[c[1]], pts[c[2]]}, eps)) continue;
      auto name = [&](const Tri& f) {
        return std::to_string(bd.nodes[f[0]].id) + " " + std::to_string(bd.nodes[f[1]].id) + " " +
               std::to_string(bd.nodes[f[2]].id);
      };
      return Diagnostic{"self_intersection",
                        "fill_residual: the boundary crosses itself: triangles (" + name(a) + ") and (" + name(c) +
                            ") meet beyond their shared nodes",
                        {name(a), name(c)}};
    }
  }
  Pyramids pyr{pts, hex, boundary, boundary_quad, boundary_tree, eps, static_cast<Idx>(pts.size()), {}, {}, {}, {}};
  const std::size_t nh = hex.size();
  pyr.centre.resize(nh);
  pyr.normal.resize(nh);
  pyr.h.resize(nh);
  pyr.lowerings.assign(nh, 0);
  for (std::size_t i = 0; i < nh; ++i) {
    const auto& q = hex[i];
    pyr.centre[i] = 0.25 * (pts[q[0]] + pts[q[1]] + pts[q[2]] + pts[q[3]]);
    pyr.normal[i] = normalized(cross(pts[q[2]] - pts[q[0]], pts[q[3]] - pts[q[1]]));
    double mean_edge = 0;
    for (int k = 0; k < 4; ++k) mean_edge += 0.25 * distance(pts[q[k]], pts[q[(k + 1) % 4]]);
    pyr.h[i] = opt.apex_height * mean_edge;
  }
  auto settle = [&](std::size_t i) -> bool {  // lowers quad i's apex until it fits the boundary
    while (!pyr.fits_boundary(i)) {
      if (pyr.lowerings[i] >= opt.max_lowerings) return false;
      pyr.h[i] *= 0.5;
      ++pyr.lowerings[i];
    }
    return true;
  };
  std::vector<Box> pyr_boxes(nh);
  for (std::size_t i = 0; i < nh; ++i) pyr_boxes[i] = pyr.box(i);  // the largest each pyramid gets
  for (std::size_t i = 0; i < nh; ++i)
    if (!settle(i))
      return pyramid_error(i, bd.hex_quads[i],
                           "its apex crosses the residual's boundary at every height down to " +
                               std::to_string(pyr.h[i]) + " (the residual is too thin or too sharp there)");
  // Pairs whose pyramids may meet (their first boxes overlap); pyramids only shrink.
  std::vector<std::pair<Idx, Idx>> pairs;
  {
    const BoxTree pyr_tree(pyr_boxes);
    for (Idx i = 0; i < nh; ++i)
      for (Idx j : pyr_tree.query(pyr_boxes[i]))
        if (j > i) pairs.push_back({i, j});
  }
  std::vector<std::pair<Idx, Idx>> active = pairs;
  while (!active.empty()) {
    std::vector<Idx> lower;
    std::vector<std::pair<Idx, Idx>> clashing;
    for (const auto& [i, j] : active)
      if (pyr.clash(i, j)) {
        lower.push_back(i);
        lower.push_back(j);
        clashing.push_back({i, j});
      }
    if (lower.empty()) break;
    std::sort(lower.begin(), lower.end());
    lower.erase(std::unique(lower.begin(), lower.end()), lower.end());
    for (Idx i : lower) {
      if (pyr.lowerings[i] >= opt.max_lowerings) {
        Idx other = 0;
        for (const auto& [a, b] : clashing)
          if (a == i || b == i) {
            other = a == i ? b : a;
            break;
          }
        return pyramid_error(i, bd.hex_quads[i],
                             "its pyramid overlaps that of hex quad " + std::to_string(other) +
                                 " at every height down to " + std::to_string(pyr.h[i]));
      }
      pyr.h[i] *= 0.5;
      ++pyr.lowerings[i];
      if (!settle(i))
        return pyramid_error(i, bd.hex_quads[i], "its apex crosses the residual's boundary after lowering");
    }
    std::vector<std::pair<Idx, Idx>> next;
    for (const auto& pr : pairs)
      if (std::binary_search(lower.begin(), lower.end(), pr.first) ||
          std::binary_search(lower.begin(), lower.end(), pr.second))
        next.push_back(pr);
    active = std::move(next);
  }

  // 3. The tet region's surface: pyramid sides, then own faces, normals into the region.
  const Idx n_pts = static_cast<Idx>(pts.size());
  TetgenInput in;
  in.points = pts;
  for (std::size_t i = 0; i < nh; ++i) in.points.push_back(pyr.points(i)[4]);
  for (std::size_t i = 0; i < nh; ++i)
    for (int k = 0; k < 4; ++k) in.triangles.push_back(pyr.side_ids(i, k));
  for (const Tri& t : own) in.triangles.push_back(t);
  in.radius_edge = opt.radius_edge;
  in.max_volume = opt.size * opt.size * opt.size / (6 * std::sqrt(2.0));
  // Nodes on no face would become interior points: TetGen gets only the used ones.
  std::vector<char> used(in.points.size(), 0);
  for (const Tri& t : in.triangles)
    for (Idx v : t) used[v] = 1;
  std::vector<Idx> to_tg(in.points.size()), from_tg;
  for (Idx k = 0; k < in.points.size(); ++k)
    if (used[k]) {
      to_tg[k] = static_cast<Idx>(from_tg.size());
      from_tg.push_back(k);
    }
  TetgenInput tg;
  tg.radius_edge = in.radius_edge;
  tg.max_volume = in.max_volume;
  for (Idx k : from_tg) tg.points.push_back(in.points[k]);
  for (const Tri& t : in.triangles) tg.triangles.push_back({to_tg[t[0]], to_tg[t[1]], to_tg[t[2]]});
  tg.holes = void_points(tg.points, tg.triangles);
  auto out = tetgen_tetrahedralize(tg);
  if (!out) return out.error();
  const TetgenOutput& mesh = out.value();
  const Idx n_in = static_cast<Idx>(tg.points.size());

  // Voids: tets on the back side of a surface triangle, and all reached from them, go.
  const std::size_t nt = mesh.tets.size();
  std::vector<FaceKey> tet_faces;
  tet_faces.reserve(4 * nt);
  for (Idx t = 0; t < nt; ++t) {
    const auto& v = mesh.tets[t];
    for (int k = 0; k < 4; ++k) {
      Tri f{};
      for (int m = 0, n = 0; m < 4; ++m)
        if (m != k) f[n++] = v[m];
      tet_faces.push_back({sorted(f), 4 * t + static_cast<Idx>(k)});  // owner: tet and local face
    }
  }
  std::sort(tet_faces.begin(), tet_faces.end());
  std::vector<FaceKey> surf;
  surf.reserve(tg.triangles.size());
  for (Idx s = 0; s < tg.triangles.size(); ++s) surf.push_back({sorted(tg.triangles[s]), s});
  std::sort(surf.begin(), surf.end());
  std::vector<Idx> adjacent(4 * nt, kNone);  // the tet across each local face, if inside
  std::vector<char> removed(nt, 0);
  std::vector<Idx> stack;
  std::vector<std::pair<Idx, Idx>> on_surface;  // (surface triangle, tet)
  for (std::size_t k = 0; k < tet_faces.size();) {
    std::size_t e = k;
    while (e < tet_faces.size() && tet_faces[e].key == tet_faces[k].key) ++e;
    const auto it = std::lower_bound(surf.begin(), surf.end(), FaceKey{tet_faces[k].key, 0});
    if (it != surf.end() && it->key == tet_faces[k].key) {
      for (std::size_t m = k; m < e; ++m) on_surface.push_back({it->owner, tet_faces[m].owner / 4});
    } else if (e - k == 2) {
      adjacent[tet_faces[k].owner] = tet_faces[k + 1].owner / 4;
      adjacent[tet_faces[k + 1].owner] = tet_faces[k].owner / 4;
    }
    k = e;
  }
  auto inner_side = [&](Idx s, Idx t) {
    const Tri& f = tg.triangles[s];
    const auto& v = mesh.tets[t];
    Idx d = v[0];
    for (Idx x : v)
      if (x != f[0] && x != f[1] && x != f[2]) d = x;
    return orient(mesh.points[f[0]], mesh.points[f[1]], mesh.points[f[2]], mesh.points[d]) > 0;
  };
  for (const auto& [s, t] : on_surface)
    if (!inner_side(s, t) && !removed[t]) {
      removed[t] = 1;
      stack.push_back(t);
    }
  while (!stack.empty()) {
    const Idx t = stack.back();
    stack.pop_back();
    for (Idx k = 4 * t; k < 4 * t + 4; ++k)
      if (const Idx u = adjacent[k]; u != kNone && !removed[u]) {
        removed[u] = 1;
        stack.push_back(u);
      }
  }
  {
    std::vector<int> inner(tg.triangles.size(), 0);
    for (const auto& [s, t] : on_surface)
      if (!removed[t]) inner[s] += inner_side(s, t) ? 1 : 100;
    for (Idx s = 0; s < inner.size(); ++s)
      if (inner[s] != 1) {
        const Tri& f = in.triangles[s];
        auto id = [&](Idx k) {
          return k < n_pts ? bd.nodes[k].id : numbering.first_node + (k - n_pts);
        };
        return Diagnostic{"boundary_lost",
                          "fill_residual: surface triangle " + std::to_string(id(f[0])) + " " +
                              std::to_string(id(f[1])) + " " + std::to_string(id(f[2])) +
                              " is not the face of exactly one tet inside the residual after TetGen",
                          {std::to_string(id(f[0])), std::to_string(id(f[1])), std::to_string(id(f[2]))}};
      }
  }

  // 4. Numbering and output.
  ResidualMesh r;
  r.lowerings = pyr.lowerings;
  std::vector<std::uint32_t> id_of(mesh.points.size(), 0);
  for (Idx k = 0; k < n_in; ++k) {
    const Idx l = from_tg[k];
    id_of[k] = l < n_pts ? bd.nodes[l].id : numbering.first_node + (l - n_pts);
  }
  for (std::size_t i = 0; i < nh; ++i)
    r.new_nodes.push_back({numbering.first_node + static_cast<std::uint32_t>(i), in.points[n_pts + i]});
  std::vector<char> steiner_used(mesh.points.size(), 0);
  for (Idx t = 0; t < nt; ++t)
    if (!removed[t])
      for (Idx v : mesh.tets[t]) steiner_used[v] = v >= n_in;
  std::uint32_t next_id = numbering.first_node + static_cast<std::uint32_t>(nh);
  for (Idx k = n_in; k < mesh.points.size(); ++k)
    if (steiner_used[k]) {
      id_of[k] = next_id++;
      r.new_nodes.push_back({id_of[k], mesh.points[k]});
    }
  std::uint32_t next_element = numbering.first_element;
  for (std::size_t i = 0; i < nh; ++i) {
    Element e{next_element++, ElementType::Pyramid5, opt.property, {}};
    for (int k = 0; k < 4; ++k) e.nodes[k] = bd.hex_quads[i][k];
    e.nodes[4] = numbering.first_node + static_cast<std::uint32_t>(i);
    r.pyramids.push_back(e);
  }
  for (Idx t = 0; t < nt; ++t) {
    if (removed[t]) continue;
    auto v = mesh.tets[t];
    if (orient(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]) < 0) std::swap(v[1], v[2]);
    Element e{next_element++, ElementType::Tet4, opt.property, {}};
    for (int k = 0; k < 4; ++k) e.nodes[k] = id_of[v[k]];
    r.tets.push_back(e);
  }
  return r;
}

}  // namespace vtm::hexmesh
