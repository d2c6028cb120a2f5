// SPDX-License-Identifier: AGPL-3.0-or-later
#include "kernel/mesh_cleanup.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>

#include "kernel/error.h"
#include "kernel/union_find.h"

namespace vtm::kernel {
namespace {

std::string point_text(Vec3 p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return s.str();
}

}  // namespace

TriangleSoup canonical_order(const TriangleSoup& soup) {
  const auto key = [](Vec3 p) { return std::array<double, 3>{p.x, p.y, p.z}; };
  std::vector<std::uint32_t> by_point(soup.points.size());
  std::iota(by_point.begin(), by_point.end(), 0u);
  std::stable_sort(by_point.begin(), by_point.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key(soup.points[a]) < key(soup.points[b]); });
  std::vector<std::uint32_t> new_index(soup.points.size());
  TriangleSoup out;
  for (std::uint32_t i = 0; i < by_point.size(); ++i) {
    new_index[by_point[i]] = i;
    out.points.push_back(soup.points[by_point[i]]);
  }
  struct Tri {
    std::array<std::uint32_t, 3> v;
    FaceSource source;
  };
  std::vector<Tri> tris;
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    std::array<std::uint32_t, 3> v{};
    for (int k = 0; k < 3; ++k) v[k] = new_index[soup.triangles[t][k]];
    std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());  // keeps the orientation
    tris.push_back({v, soup.source[t]});
  }
  std::stable_sort(tris.begin(), tris.end(), [](const Tri& a, const Tri& b) {
    return std::tie(a.v, a.source.leaf, a.source.face) < std::tie(b.v, b.source.leaf, b.source.face);
  });
  for (const Tri& t : tris) {
    out.triangles.push_back(t.v);
    out.source.push_back(t.source);
  }
  return out;
}

namespace {

/// Caps: triangles of three distinct points on one line (the booleans leave them where two
/// solids' faces meet flush along an edge, and they make a face of no area). A cap (a, b, c)
/// with c between a and b is dropped and the triangle across its long side (b, a, d) is
/// split at c into (b, c, d) and (c, a, d): the same surface, every side still in two
/// triangles with opposite directions. Repeated until no cap is left (a split may make one).
void split_caps(const std::vector<Vec3>& points, std::vector<std::array<std::uint32_t, 3>>& tris,
                std::vector<FaceSource>& src, std::vector<bool>& dropped) {
  auto is_cap = [&](const std::array<std::uint32_t, 3>& t, int& longest) {
    double best = -1;
    for (int k = 0; k < 3; ++k)
      if (const double l = distance(points[t[k]], points[t[(k + 1) % 3]]); l > best) best = l, longest = k;
    const Vec3 a = points[t[longest]], b = points[t[(longest + 1) % 3]], c = points[t[(longest + 2) % 3]];
    return norm(cross(b - a, c - a)) <= 1e-12 * best * best;
  };
  for (std::size_t guard = 0; guard <= tris.size(); ++guard) {
    std::size_t cap = tris.size();
    int k = 0;
    for (std::size_t i = 0; i < tris.size() && cap == tris.size(); ++i)
      if (!dropped[i] && is_cap(tris[i], k)) cap = i;
    if (cap == tris.size()) return;
    const std::uint32_t a = tris[cap][k], b = tris[cap][(k + 1) % 3], c = tris[cap][(k + 2) % 3];
    std::size_t across = tris.size();
    int at = 0;  // tris[across][at] == b, tris[across][at + 1] == a
    for (std::size_t j = 0; j < tris.size() && across == tris.size(); ++j)
      for (int m = 0; m < 3 && !dropped[j] && j != cap; ++m)
        if (tris[j][m] == b && tris[j][(m + 1) % 3] == a) across = j, at = m;
    if (across == tris.size()) return;  // an open or non-manifold soup: build_adjacency says so
    const std::uint32_t d = tris[across][(at + 2) % 3];
    dropped[cap] = true;
    tris[across] = {b, c, d};
    tris.push_back({c, a, d});
    src.push_back(src[across]);
    dropped.push_back(false);
  }
}

}  // namespace

TriangleSoup clean_soup(const TriangleSoup& soup, const CleanupOptions& options) {
  const std::size_t n = soup.points.size();
  UnionFind uf(n);

  // Equal coordinates first (rounding made them one point), then short edges.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return soup.points[a] < soup.points[b] || (soup.points[a] == soup.points[b] && a < b);
  });
  for (std::size_t i = 1; i < n; ++i)
    if (soup.points[order[i]] == soup.points[order[i - 1]]) uf.unite(order[i], order[i - 1]);
  const double tol = options.weld_tolerance * diagonal(soup.points);
  for (const auto& t : soup.triangles)
    for (int k = 0; k < 3; ++k)
      if (distance(soup.points[t[k]], soup.points[t[(k + 1) % 3]]) <= tol) uf.unite(t[k], t[(k + 1) % 3]);

  // Keep triangles with three distinct corners; drop pairs of opposite copies.
  std::vector<std::array<std::uint32_t, 3>> tris;
  std::vector<FaceSource> src;
  std::map<std::array<std::uint32_t, 3>, std::size_t> seen;  // sorted corners -> index in tris
  std::vector<bool> dropped;
  for (std::size_t i = 0; i < soup.triangles.size(); ++i) {
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) t[k] = uf.find(soup.triangles[i][k]);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    std::array<std::uint32_t, 3> key = t;
    std::sort(key.begin(), key.end());
    if (auto it = seen.find(key); it != seen.end() && !dropped[it->second]) {
      dropped[it->second] = true;  // a triangle and its opposite enclose nothing
      continue;
    }
    seen[key] = tris.size();
    tris.push_back(t);
    src.push_back(soup.source[i]);
    dropped.push_back(false);
  }

  split_caps(soup.points, tris, src, dropped);

  // Compact the points, keeping their order.
  TriangleSoup out;
  std::vector<std::uint32_t> new_index(n, 0xFFFFFFFF);
  std::vector<bool> used(n, false);
  for (std::size_t i = 0; i < tris.size(); ++i)
    if (!dropped[i])
      for (std::uint32_t v : tris[i]) used[v] = true;
  for (std::size_t v = 0; v < n; ++v)
    if (used[v]) {
      new_index[v] = static_cast<std::uint32_t>(out.points.size());
      out.points.push_back(soup.points[v]);
    }
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (dropped[i]) continue;
    out.triangles.push_back({new_index[tris[i][0]], new_index[tris[i][1]], new_index[tris[i][2]]});
    out.source.push_back(src[i]);
  }
  return out;
}

Adjacency build_adjacency(const TriangleSoup& soup) {
  const std::size_t nt = soup.triangles.size();
  // Directed sides sorted by (from, to) give, for each side, its opposite by binary search.
  struct Side {
    std::uint32_t from, to, tri, k;
  };
  std::vector<Side> sides;
  sides.reserve(3 * nt);
  for (std::uint32_t t = 0; t < nt; ++t)
    for (std::uint32_t k = 0; k < 3; ++k) sides.push_back({soup.triangles[t][k], soup.triangles[t][(k + 1) % 3], t, k});
  auto less = [](const Side& a, const Side& b) { return a.from < b.from || (a.from == b.from && a.to < b.to); };
  std::sort(sides.begin(), sides.end(), less);
  for (std::size_t i = 1; i < sides.size(); ++i)
    if (sides[i].from == sides[i - 1].from && sides[i].to == sides[i - 1].to)
      throw InputError("non-manifold result: the edge from " + point_text(soup.points[sides[i].from]) + " to " +
                       point_text(soup.points[sides[i].to]) + " bounds more than two faces of the solid");
  Adjacency adj;
  adj.neighbor.assign(3 * nt, 0xFFFFFFFF);
  for (const Side& s : sides) {
    const Side key{s.to, s.from, 0, 0};
    auto it = std::lower_bound(sides.begin(), sides.end(), key, less);
    if (it == sides.end() || it->from != s.to || it->to != s.from)
      throw InputError("non-manifold result: the edge from " + point_text(soup.points[s.from]) + " to " +
                       point_text(soup.points[s.to]) + " bounds only one face (the surface is open)");
    adj.neighbor[3 * s.tri + s.k] = it->tri;
  }

  // One fan per point: walking around a point through the neighbours must visit every
  // triangle that uses it.
  std::vector<std::uint32_t> uses(soup.points.size(), 0), first(soup.points.size(), 0xFFFFFFFF);
  for (std::uint32_t t = 0; t < nt; ++t)
    for (std::uint32_t v : soup.triangles[t]) {
      ++uses[v];
      if (first[v] == 0xFFFFFFFF) first[v] = t;
    }
  for (std::uint32_t v = 0; v < soup.points.size(); ++v) {
    if (!uses[v]) continue;
    std::uint32_t t = first[v], steps = 0;
    do {
      const auto& tri = soup.triangles[t];
      const int k = tri[0] == v ? 0 : (tri[1] == v ? 1 : 2);
      t = adj.neighbor[3 * t + k];  // across the side that leaves v
      ++steps;
    } while (t != first[v] && steps <= uses[v]);
    if (steps != uses[v])
      throw InputError("non-manifold result: the solid touches itself at the point " + point_text(soup.points[v]));
  }
  return adj;
}

}  // namespace vtm::kernel
