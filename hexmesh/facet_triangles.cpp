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
  Builder(const FacetedFace& f, double size, double tol) : f_(f), facets_(f.facets), size_(size), tol_(tol) {
    for (std::uint32_t i = 0; i < f.points.size(); ++i) corner_.emplace(key(f.points[i]), i);
  }

  /// Step 2 for the boundary: each polyline segment's nodes, from the edge's nodes.
  std::optional<Diagnostic> add_boundary(const BoundaryRun& run) {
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
      n.points.push_back(f_.points[ids[s]]), n.node.push_back(corner_is_node[s]);
      for (const auto& [t, p] : inside[s]) n.points.push_back(p), n.node.push_back(1);
      n.points.push_back(f_.points[ids[s + 1]]), n.node.push_back(corner_is_node[s + 1]);
      std::uint32_t a = ids[s], b = ids[s + 1];
      directed_.insert({a, b});
      if (a > b) std::swap(a, b), std::reverse(n.points.begin(), n.points.end()), std::reverse(n.node.begin(), n.node.end());
      sides_[{a, b}] = std::move(n);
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
      const Vec3 normal = kernel::normalized(kernel::cross(f_.points[t0[1]] - f_.points[t0[0]], f_.points[t0[2]] - f_.points[t0[0]]));
      auto area = [&](const std::vector<Vec3>& r) {
        Vec3 sum;
        for (std::size_t k = 0; k < r.size(); ++k) sum = sum + kernel::cross(r[k], r[(k + 1) % r.size()]);
        return std::abs(kernel::dot(sum, normal));
      };
      std::stable_sort(rings.begin(), rings.end(), [&](const auto& x, const auto& y) { return area(x) > area(y); });
      auto m = triangle_face(rings, {f_.points[t0[0]], normal}, size_);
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
    const Vec3 n = kernel::normalized(kernel::cross(f_.points[a[1]] - f_.points[a[0]], f_.points[a[2]] - f_.points[a[0]]));
    const Vec3 m = kernel::normalized(kernel::cross(f_.points[b[1]] - f_.points[b[0]], f_.points[b[2]] - f_.points[b[0]]));
    if (kernel::dot(n, m) < 1 - 1e-9) return false;
    for (std::uint32_t v : b)
      if (std::abs(kernel::dot(f_.points[v] - f_.points[a[0]], n)) > tol_) return false;
    return true;
  }

  SideNodes even(Side s) const {
    const Vec3 a = f_.points[s.first], b = f_.points[s.second];
    const int n = std::max(1, static_cast<int>(std::lround(kernel::distance(a, b) / size_)));
    SideNodes out;
    for (int j = 0; j <= n; ++j) out.points.push_back(j == 0 ? a : j == n ? b : a + (static_cast<double>(j) / n) * (b - a));
    out.node.assign(out.points.size(), 1);
    return out;
  }

  const FacetedFace& f_;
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
