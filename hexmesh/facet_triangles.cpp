// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/facet_triangles.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

using kernel::Vec3;
using Side = std::pair<std::uint32_t, std::uint32_t>;  // facet corners, first < second

std::tuple<double, double, double> key(Vec3 p) { return {p.x, p.y, p.z}; }

Diagnostic error(std::string code, std::string message) {
  return Diagnostic{std::move(code), "facet_triangles: " + std::move(message), {}};
}

/// The nodes of a side from its first corner to its second, and which of them are nodes (a
/// corner of a boundary side may be a point the booleans left, no node).
struct SideNodes {
  std::vector<Vec3> points;
  std::vector<char> node;
};

class Builder {
 public:
  Builder(const FacetedFace& f, double size, double tol) : pts_(f.points), facets_(f.facets), size_(size), tol_(tol) {
    for (std::uint32_t i = 0; i < pts_.size(); ++i) corner_.emplace(key(pts_[i]), i);
  }

  /// Step 2 for the boundary: each polyline segment's nodes, from the edge's nodes.
  std::optional<Diagnostic> add_boundary(const BoundaryRun& given) {
    // Step 0a: a run that crosses facets (a cut along a cylinder at one height) becomes facet
    // sides: its points and its crossings of the facets' sides are inserted.
    BoundaryRun run = given;
    if (auto e = insert_run(run)) return *e;
    std::vector<std::uint32_t> ids;
    for (const Vec3& p : run.polyline) {
      const auto it = corner_.find(key(p));
      if (it == corner_.end()) return error("not_faceted", "a boundary point is no facet corner");
      ids.push_back(it->second);
    }
    // Each node on its segment: the walk only goes forward (nodes run from start to end).
    std::vector<std::vector<std::pair<double, Vec3>>> inside(ids.size());
    std::vector<char> corner_is_node(ids.size(), 0);
    std::size_t seg = 0;
    for (const Vec3& p : run.nodes) {
      for (;; ++seg) {
        if (seg + 1 >= ids.size()) return error("not_faceted", "a boundary node is off its edge's polyline");
        const Vec3 a = run.polyline[seg], b = run.polyline[seg + 1];
        const double len2 = kernel::dot(b - a, b - a);
        const double t = len2 > 0 ? kernel::dot(p - a, b - a) / len2 : 0;
        if (t > 1 + 1e-9 || kernel::norm(p - (a + std::clamp(t, 0.0, 1.0) * (b - a))) > tol_) continue;
        const double along = t * std::sqrt(len2);
        if (along <= tol_) corner_is_node[seg] = 1;
        else if (std::sqrt(len2) - along <= tol_) corner_is_node[seg + 1] = 1;
        else inside[seg].push_back({t, p});
        break;
      }
    }
    for (std::size_t s = 0; s + 1 < ids.size(); ++s) {
      SideNodes n;
      n.points.push_back(pts_[ids[s]]), n.node.push_back(corner_is_node[s]);
      for (const auto& [t, p] : inside[s]) n.points.push_back(p), n.node.push_back(1);
      n.points.push_back(pts_[ids[s + 1]]), n.node.push_back(corner_is_node[s + 1]);
      std::uint32_t a = ids[s], b = ids[s + 1];
      directed_.insert({a, b});
      if (a > b) std::swap(a, b), std::reverse(n.points.begin(), n.points.end()), std::reverse(n.node.begin(), n.node.end());
      sides_[{a, b}] = std::move(n);
    }
    return std::nullopt;
  }

  /// The id of point p: a facet corner, or a point inserted on the facets' side it lies on
  /// (every facet with that side split in two). nullopt if p is on no corner and no side.
  std::optional<std::uint32_t> point_on_facets(Vec3 p) {
    if (const auto it = corner_.find(key(p)); it != corner_.end()) return it->second;
    for (const auto& t : facets_)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        if (kernel::distance(pts_[a], p) <= tol_) return a;
        if (kernel::distance(pts_[b], p) <= tol_) return b;
        if (on_side(p, a, b)) return split_side(a, b, p);
      }
    // Inside a facet: the facet split in three at p.
    for (std::size_t i = 0; i < facets_.size(); ++i) {
      const auto [a, b, c] = facets_[i];
      const Vec3 n = kernel::cross(pts_[b] - pts_[a], pts_[c] - pts_[a]);
      const double area2 = kernel::norm(n);
      if (!(area2 > 0) || std::abs(kernel::dot(p - pts_[a], n / area2)) > tol_) continue;
      const double wa = kernel::dot(kernel::cross(pts_[b] - p, pts_[c] - p), n), wb = kernel::dot(kernel::cross(pts_[c] - p, pts_[a] - p), n),
                   wc = kernel::dot(kernel::cross(pts_[a] - p, pts_[b] - p), n);
      if (wa <= 0 || wb <= 0 || wc <= 0) continue;
      const auto id = static_cast<std::uint32_t>(pts_.size());
      pts_.push_back(p);
      corner_.emplace(key(p), id);
      facets_[i] = {a, b, id};
      facets_.push_back({b, c, id});
      facets_.push_back({c, a, id});
      return id;
    }
    return std::nullopt;
  }

  /// Whether p lies on side a-b, strictly between its ends.
  bool on_side(Vec3 p, std::uint32_t a, std::uint32_t b) const {
    const Vec3 u = pts_[b] - pts_[a];
    const double len2 = kernel::dot(u, u);
    if (!(len2 > 0)) return false;
    const double t = kernel::dot(p - pts_[a], u) / len2;
    return t > 0 && t < 1 && kernel::distance(pts_[a] + t * u, p) <= tol_ && kernel::distance(p, pts_[a]) > tol_ &&
           kernel::distance(p, pts_[b]) > tol_;
  }

  /// Inserts p on side a-b: each facet with that side becomes two.
  std::uint32_t split_side(std::uint32_t a, std::uint32_t b, Vec3 p) {
    const auto id = static_cast<std::uint32_t>(pts_.size());
    pts_.push_back(p);
    corner_.emplace(key(p), id);
    const std::size_t n = facets_.size();
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t x = facets_[i][k], y = facets_[i][(k + 1) % 3], z = facets_[i][(k + 2) % 3];
        if ((x == a && y == b) || (x == b && y == a)) {
          facets_[i] = {x, id, z};
          facets_.push_back({id, y, z});
          break;
        }
      }
    return id;
  }

  /// Step 0a: every point of the run made a facet corner, and every segment of it a chain of
  /// facet sides: walking from one point to the next through the facets it crosses, each
  /// crossing of a side is inserted there (the run's polyline gets those points too) and the
  /// facet crossed is split along the segment. A segment that leaves the facets is refused.
  std::optional<Diagnostic> insert_run(BoundaryRun& run) {
    std::vector<Vec3> poly;
    for (std::size_t i = 0; i < run.polyline.size(); ++i) {
      const auto a = point_on_facets(run.polyline[i]);
      if (!a) return error("not_faceted", "a boundary point lies on no facet side");
      if (i == 0) {
        poly.push_back(pts_[*a]);
        continue;
      }
      const auto b = *point_on_facets(run.polyline[i]);  // inserted above: a corner now
      std::uint32_t cur = *point_on_facets(poly.back());
      for (int guard = 0; cur != b && !has_side(cur, b); ++guard) {
        if (guard > 100000) return error("not_faceted", "a boundary segment does not cross the facets");
        const auto next = cross_from(cur, b);
        if (!next) return error("not_faceted", "a boundary segment leaves the facets");
        cur = *next;
        poly.push_back(pts_[cur]);
      }
      if (cur != b) poly.push_back(pts_[b]);
    }
    run.polyline = std::move(poly);
    return std::nullopt;
  }

  bool has_side(std::uint32_t a, std::uint32_t b) const {
    for (const auto& t : facets_)
      for (int k = 0; k < 3; ++k)
        if ((t[k] == a && t[(k + 1) % 3] == b) || (t[k] == b && t[(k + 1) % 3] == a)) return true;
    return false;
  }

  /// From corner cur towards b: the facet at cur whose plane holds the segment and whose angle
  /// at cur it enters; the corner it reaches (the far side's end) or the point where it leaves
  /// through the far side, inserted, with the facet split along the segment.
  std::optional<std::uint32_t> cross_from(std::uint32_t cur, std::uint32_t b) {
    const Vec3 dir = pts_[b] - pts_[cur];
    const double len = kernel::norm(dir);
    for (std::size_t i = 0; i < facets_.size(); ++i) {
      const auto& t = facets_[i];
      const int k = t[0] == cur ? 0 : t[1] == cur ? 1 : t[2] == cur ? 2 : -1;
      if (k < 0) continue;
      const std::uint32_t x = t[(k + 1) % 3], y = t[(k + 2) % 3];
      const Vec3 n = kernel::normalized(kernel::cross(pts_[x] - pts_[cur], pts_[y] - pts_[cur]));
      if (std::abs(kernel::dot(dir, n)) > tol_ * std::max(1.0, len / std::max(tol_, 1e-300)) * 1e-3 + tol_) continue;
      if (kernel::dot(kernel::cross(pts_[x] - pts_[cur], dir), n) < -tol_ * len ||
          kernel::dot(kernel::cross(dir, pts_[y] - pts_[cur]), n) < -tol_ * len)
        continue;
      // The segment cur + s dir meets side x-y at x + u (y - x).
      const Vec3 e = pts_[y] - pts_[x];
      const Vec3 m = kernel::cross(dir, e);
      const double mm = kernel::dot(m, m);
      if (!(mm > 0)) continue;
      const double u = kernel::dot(kernel::cross(dir, pts_[x] - pts_[cur]), m) / mm * -1;
      const double sp = kernel::dot(kernel::cross(pts_[x] - pts_[cur], e), m) / mm;
      if (sp > 1 + tol_ / std::max(len, 1e-300)) continue;  // b lies inside this facet: not a boundary through corners
      const Vec3 w = pts_[x] + std::clamp(u, 0.0, 1.0) * e;
      if (kernel::distance(w, pts_[x]) <= tol_) return x;
      if (kernel::distance(w, pts_[y]) <= tol_) return y;
      const std::uint32_t id = split_side(x, y, w);  // facet i is now (cur, x, id) and (id, y, cur)
      return id;
    }
    return std::nullopt;
  }

  /// Step 0: the facets inside the boundary (a piece of a design face has only some of its
  /// facets): those left of a boundary side as the runs go, and every facet reached from them
  /// without crossing a boundary side. A face with no boundary (a ball) keeps every facet.
  std::optional<Diagnostic> select_inside() {
    if (directed_.empty()) return std::nullopt;
    std::map<Side, std::vector<std::uint32_t>> facets_of;
    std::vector<std::uint32_t> todo;
    std::vector<char> in(facets_.size(), 0);
    for (std::uint32_t i = 0; i < facets_.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = facets_[i][k], b = facets_[i][(k + 1) % 3];
        facets_of[ordered(a, b)].push_back(i);
        if (directed_.count({a, b}) && !in[i]) in[i] = 1, todo.push_back(i);
      }
    if (todo.empty()) return error("not_faceted", "no facet lies left of the boundary as it runs");
    while (!todo.empty()) {
      const std::uint32_t i = todo.back();
      todo.pop_back();
      for (int k = 0; k < 3; ++k) {
        const Side s = ordered(facets_[i][k], facets_[i][(k + 1) % 3]);
        if (sides_.count(s)) continue;  // a boundary side: not crossed
        for (std::uint32_t j : facets_of.at(s))
          if (!in[j]) in[j] = 1, todo.push_back(j);
      }
    }
    std::vector<std::array<std::uint32_t, 3>> kept;
    for (std::uint32_t i = 0; i < facets_.size(); ++i)
      if (in[i]) kept.push_back(facets_[i]);
    facets_ = std::move(kept);
    return std::nullopt;
  }

  Expected<TriangleMesh> run() {
    if (auto e = select_inside()) return *e;
    // Step 1: pieces, by union-find over sides whose two facets are coplanar.
    const std::size_t n = facets_.size();
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::map<Side, std::vector<std::uint32_t>> facets_of;
    for (std::uint32_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) facets_of[ordered(facets_[i][k], facets_[i][(k + 1) % 3])].push_back(i);
    for (const auto& [s, fs] : facets_of)
      if (fs.size() == 2 && coplanar(fs[0], fs[1])) parent[find(fs[0])] = find(fs[1]);
    std::map<std::uint32_t, std::vector<std::uint32_t>> pieces;  // by root, facets ascending
    for (std::uint32_t i = 0; i < n; ++i) pieces[find(i)].push_back(i);
    // Step 2 for inner sides: the piece sides that are no boundary side, divided evenly.
    std::set<std::uint32_t> inner_ends;
    std::vector<std::vector<std::vector<std::uint32_t>>> loops;  // per piece, its loops of corners
    for (const auto& [root, fs] : pieces) {
      std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
      for (std::uint32_t i : fs)
        for (int k = 0; k < 3; ++k) directed.insert({facets_[i][k], facets_[i][(k + 1) % 3]});
      std::map<std::uint32_t, std::uint32_t> next;
      for (const auto& [a, b] : directed) {
        if (directed.count({b, a})) continue;  // inside the piece
        if (!next.emplace(a, b).second) return error("pinched_piece", "a planar piece of the face passes a corner twice");
        if (!sides_.count(ordered(a, b))) inner_ends.insert(a), inner_ends.insert(b);
      }
      std::vector<std::vector<std::uint32_t>> piece;
      while (!next.empty()) {
        std::vector<std::uint32_t> loop{next.begin()->first};
        for (std::uint32_t c = next.begin()->second; c != loop.front(); c = next.at(c)) loop.push_back(c);
        for (std::uint32_t c : loop) next.erase(c);
        piece.push_back(std::move(loop));
      }
      loops.push_back(std::move(piece));
    }
    for (const auto& [s, fs] : facets_of) {
      if (fs.size() > 2) return error("not_faceted", "a side of more than two facets");
      if (fs.size() == 1 && !sides_.count(s)) return error("not_faceted", "a side of one facet is on no boundary edge (corners " + std::to_string(s.first) + ", " + std::to_string(s.second) + ")");
      if (!sides_.count(s) && find(fs[0]) != find(fs[1])) sides_[s] = even(s);
    }
    // Step 3: each piece triangulated between the nodes on its sides.
    TriangleMesh out;
    std::map<std::tuple<double, double, double>, std::uint32_t> index;
    auto point = [&](Vec3 p) {
      const auto [it, added] = index.emplace(key(p), static_cast<std::uint32_t>(out.points.size()));
      if (added) out.points.push_back(p);
      return it->second;
    };
    std::size_t piece_index = 0;
    for (const auto& [root, fs] : pieces) {
      std::vector<std::vector<Vec3>> rings;
      for (const std::vector<std::uint32_t>& loop : loops[piece_index]) {
        std::vector<Vec3> ring;
        for (std::size_t k = 0; k < loop.size(); ++k) {
          const std::uint32_t a = loop[k], b = loop[(k + 1) % loop.size()];
          const SideNodes& s = sides_.at(ordered(a, b));
          std::vector<Vec3> pts = s.points;
          std::vector<char> node = s.node;
          if (a > b) std::reverse(pts.begin(), pts.end()), std::reverse(node.begin(), node.end());
          for (std::size_t j = 0; j + 1 < pts.size(); ++j) {
            if (!node[j] && inner_ends.count(a))
              return error("hanging_corner", "a piece's corner on the boundary is no boundary node where an inner side ends");
            if (node[j]) ring.push_back(pts[j]);
          }
        }
        rings.push_back(std::move(ring));
      }
      ++piece_index;
      // The outer ring first: the largest area in the piece's plane.
      const auto& t0 = facets_[fs[0]];
      const Vec3 normal = kernel::normalized(kernel::cross(pts_[t0[1]] - pts_[t0[0]], pts_[t0[2]] - pts_[t0[0]]));
      auto area = [&](const std::vector<Vec3>& r) {
        Vec3 sum;
        for (std::size_t k = 0; k < r.size(); ++k) sum = sum + kernel::cross(r[k], r[(k + 1) % r.size()]);
        return std::abs(kernel::dot(sum, normal));
      };
      std::stable_sort(rings.begin(), rings.end(), [&](const auto& x, const auto& y) { return area(x) > area(y); });
      auto m = triangle_face(rings, {pts_[t0[0]], normal}, size_);
      if (!m) return m.error();
      std::vector<std::uint32_t> id;
      for (const Vec3& p : m.value().points) id.push_back(point(p));
      for (const auto& t : m.value().triangles) out.triangles.push_back({id[t[0]], id[t[1]], id[t[2]]});
    }
    return out;
  }

 private:
  static Side ordered(std::uint32_t a, std::uint32_t b) { return a < b ? Side{a, b} : Side{b, a}; }

  bool coplanar(std::uint32_t i, std::uint32_t j) const {
    const auto &a = facets_[i], &b = facets_[j];
    const Vec3 n = kernel::normalized(kernel::cross(pts_[a[1]] - pts_[a[0]], pts_[a[2]] - pts_[a[0]]));
    const Vec3 m = kernel::normalized(kernel::cross(pts_[b[1]] - pts_[b[0]], pts_[b[2]] - pts_[b[0]]));
    if (kernel::dot(n, m) < 1 - 1e-9) return false;
    for (std::uint32_t v : b)
      if (std::abs(kernel::dot(pts_[v] - pts_[a[0]], n)) > tol_) return false;
    return true;
  }

  SideNodes even(Side s) const {
    const Vec3 a = pts_[s.first], b = pts_[s.second];
    const int n = std::max(1, static_cast<int>(std::lround(kernel::distance(a, b) / size_)));
    SideNodes out;
    for (int j = 0; j <= n; ++j) out.points.push_back(j == 0 ? a : j == n ? b : a + (static_cast<double>(j) / n) * (b - a));
    out.node.assign(out.points.size(), 1);
    return out;
  }

  std::vector<Vec3> pts_;                               // the facets' corners, then points inserted (insert_run)
  std::vector<std::array<std::uint32_t, 3>> facets_;  // the face's facets (select_inside keeps those inside the boundary)
  std::set<Side> directed_;                             // the boundary's sides, as its runs go
  double size_, tol_;
  std::map<std::tuple<double, double, double>, std::uint32_t> corner_;
  std::map<Side, SideNodes> sides_;
};

}  // namespace

Expected<TriangleMesh> facet_triangles(const FacetedFace& face, const std::vector<BoundaryRun>& boundary, double target_size,
                                       double tol) {
  VTM_REQUIRE(target_size > 0 && tol > 0, "facet_triangles: target size " + std::to_string(target_size) + ", tol " + std::to_string(tol));
  Builder b(face, target_size, tol);
  for (const BoundaryRun& run : boundary)
    if (auto e = b.add_boundary(run)) return *e;
  return b.run();
}

}  // namespace vtm::hexmesh
