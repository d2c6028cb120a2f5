// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/quad_recombination.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/max_cardinality_matching.hpp>

#include "hexmesh/quad_smoothing.h"  // planar_quad_quality
#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

using kernel::Point2;
using Quad = std::array<std::uint32_t, 4>;
using Polygon = std::vector<std::uint32_t>;  // counter-clockwise node ids
using Edge = std::pair<std::uint32_t, std::uint32_t>;
constexpr std::uint32_t kNone = 0xffffffffu;
// A merged pair whose scaled Jacobian is above this is convex: matched first.
constexpr double kConvex = 1e-6;
// Without the split of every fixed-node triangle, the chords near a triangle left without a
// partner are split and the matching redone, at most this many times.
constexpr int kLazyRounds = 20;

Edge undirected(std::uint32_t a, std::uint32_t b) { return {std::min(a, b), std::max(a, b)}; }

/// Interior edges with two fixed nodes ("chords") of the triangles that pass `pick`.
template <class Pick>
std::set<Edge> chords_of(const kernel::Triangulation2& tri, std::size_t n_fixed, Pick pick) {
  std::map<Edge, int> uses;
  for (const auto& t : tri.triangles)
    for (int i = 0; i < 3; ++i) ++uses[undirected(t[i], t[(i + 1) % 3])];
  std::set<Edge> chords;
  for (const auto& t : tri.triangles)
    if (pick(t))
      for (int i = 0; i < 3; ++i) {
        const Edge e = undirected(t[i], t[(i + 1) % 3]);
        if (e.second < n_fixed && uses[e] == 2) chords.insert(e);
      }
  return chords;
}

/// Step 0: every chord in `chords` gets a free node at its midpoint (ids in the set's order),
/// and every triangle with split edges is split in two, three or four (the shorter diagonal
/// where two edges split); two area-weighted centroid passes then move the free nodes.
kernel::Triangulation2 split_chords(kernel::Triangulation2 tri, const std::set<Edge>& chords, std::size_t n_fixed) {
  if (chords.empty()) return tri;
  std::map<Edge, std::uint32_t> mid;
  for (const Edge& e : chords) {
    mid[e] = static_cast<std::uint32_t>(tri.points.size());
    const Point2 &a = tri.points[e.first], &b = tri.points[e.second];
    tri.points.push_back({0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])});
  }
  const auto length = [&](std::uint32_t a, std::uint32_t b) {
    return std::hypot(tri.points[a][0] - tri.points[b][0], tri.points[a][1] - tri.points[b][1]);
  };
  std::vector<std::array<std::uint32_t, 3>> out;
  for (const auto& t : tri.triangles) {
    std::array<std::uint32_t, 3> m;  // m[i]: node on edge (t[i], t[i+1]), or kNone
    int k = 0;
    for (int i = 0; i < 3; ++i) {
      const auto it = mid.find(undirected(t[i], t[(i + 1) % 3]));
      m[i] = it == mid.end() ? kNone : it->second;
      k += it != mid.end();
    }
    if (k == 0) out.push_back(t);
    if (k == 3) {
      out.insert(out.end(), {{t[0], m[0], m[2]}, {m[0], t[1], m[1]}, {m[2], m[1], t[2]}, {m[0], m[1], m[2]}});
      continue;
    }
    for (int i = 0; i < 3 && k > 0; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3], c = t[(i + 2) % 3];
      if (k == 1 && m[i] != kNone) out.insert(out.end(), {{a, m[i], c}, {m[i], b, c}});
      if (k == 2 && m[i] != kNone && m[(i + 1) % 3] != kNone) {  // edges (a, b) and (b, c) split
        const std::uint32_t p = m[i], q = m[(i + 1) % 3];
        out.push_back({p, b, q});
        if (length(a, q) <= length(p, c)) out.insert(out.end(), {{a, p, q}, {a, q, c}});
        else out.insert(out.end(), {{a, p, c}, {p, q, c}});
      }
    }
  }
  tri.triangles = std::move(out);
  for (int pass = 0; pass < 2; ++pass) tri.points = kernel::centroid_smoothing_pass(tri, n_fixed);
  return tri;
}

/// Two triangles t < u sharing an interior edge, and the quad they merge into.
struct Pair {
  std::uint32_t t, u;
  Quad quad;
  double quality;
  bool repairable;  // every corner with three fixed nodes (which no smoothing moves) is convex
};

/// Whether each corner of q whose node and two neighbours are all fixed is convex (its sine
/// above kConvex).
bool fixed_corners_convex(const Quad& q, const std::vector<Point2>& p, std::size_t n_fixed) {
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t a = q[(i + 3) % 4], b = q[i], c = q[(i + 1) % 4];
    if (a >= n_fixed || b >= n_fixed || c >= n_fixed) continue;
    const double ux = p[c][0] - p[b][0], uy = p[c][1] - p[b][1], vx = p[a][0] - p[b][0], vy = p[a][1] - p[b][1];
    const double lengths = std::hypot(ux, uy) * std::hypot(vx, vy);
    if (!(ux * vy - uy * vx > kConvex * lengths)) return false;
  }
  return true;
}

/// Step 1's candidates: t = (a, b, c) and u = (b, a, d) merge into (a, d, b, c).
std::vector<Pair> dual_pairs(const kernel::Triangulation2& tri, std::size_t n_fixed) {
  std::map<Edge, std::pair<std::uint32_t, int>> directed;  // (a, b) -> triangle, corner of a
  for (std::uint32_t t = 0; t < tri.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) directed[{tri.triangles[t][i], tri.triangles[t][(i + 1) % 3]}] = {t, i};
  std::vector<Pair> pairs;
  for (std::uint32_t t = 0; t < tri.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const auto& tt = tri.triangles[t];
      const std::uint32_t a = tt[i], b = tt[(i + 1) % 3], c = tt[(i + 2) % 3];
      const auto it = directed.find({b, a});
      if (it == directed.end() || it->second.first <= t) continue;
      const auto& tu = tri.triangles[it->second.first];
      const std::uint32_t d = tu[(it->second.second + 2) % 3];
      const Quad q{a, d, b, c};
      const auto& p = tri.points;
      pairs.push_back({t, it->second.first, q, planar_quad_quality({p[a], p[d], p[b], p[c]}),
                       fixed_corners_convex(q, p, n_fixed)});
    }
  return pairs;
}

/// Grows `mate` (triangle -> its partner or kNone) to a maximum matching of the pairs that
/// pass `use` (Edmonds' augmenting paths from the matching given).
template <class Use>
void augment(std::vector<std::uint32_t>& mate, const std::vector<Pair>& pairs, Use use) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
  Graph g(mate.size());
  for (const Pair& p : pairs)
    if (use(p)) boost::add_edge(p.t, p.u, g);
  std::vector<Vertex> mates(mate.size());
  for (std::size_t v = 0; v < mate.size(); ++v)
    mates[v] = mate[v] == kNone ? boost::graph_traits<Graph>::null_vertex() : mate[v];
  const auto index = boost::get(boost::vertex_index, g);
  auto map = boost::make_iterator_property_map(mates.begin(), index);
  boost::edmonds_augmenting_path_finder<Graph, decltype(map), decltype(index)> finder(g, map, index);
  while (finder.augment_matching()) {
  }
  finder.get_current_matching(map);
  for (std::size_t v = 0; v < mate.size(); ++v)
    mate[v] = mates[v] == boost::graph_traits<Graph>::null_vertex() ? kNone : static_cast<std::uint32_t>(mates[v]);
}

/// Step 1: triangle -> partner (kNone: unmatched).
std::vector<std::uint32_t> match(std::size_t n_triangles, const std::vector<Pair>& pairs, bool repairable) {
  std::vector<std::uint32_t> mate(n_triangles, kNone);
  std::vector<std::size_t> order(pairs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return pairs[x].quality > pairs[y].quality; });
  for (std::size_t k : order) {
    const Pair& p = pairs[k];
    if (p.quality > kConvex && mate[p.t] == kNone && mate[p.u] == kNone) mate[p.t] = p.u, mate[p.u] = p.t;
  }
  augment(mate, pairs, [](const Pair& p) { return p.quality > kConvex; });
  if (repairable) augment(mate, pairs, [](const Pair& p) { return p.quality > kConvex || p.repairable; });
  return mate;
}

/// Step 2's state: quads and unmatched triangles as polygons, and the points.
class PathJoiner {
 public:
  PathJoiner(std::vector<Point2> points, std::vector<Polygon> elements)
      : points_(std::move(points)), elements_(std::move(elements)) {}

  /// Joins unmatched triangles in pairs until none is left; else the first triangle that has
  /// no partner (a triangle of the triangulation: unmatched ones are never changed).
  std::optional<Polygon> run() {
    for (;;) {
      const auto first = std::find_if(elements_.begin(), elements_.end(), [](const Polygon& e) { return e.size() == 3; });
      if (first == elements_.end()) return std::nullopt;
      const auto path = path_from(static_cast<std::size_t>(first - elements_.begin()));
      if (path.empty()) return *first;
      join(path);
    }
  }

  std::vector<Point2> points() && { return std::move(points_); }
  const std::vector<Polygon>& elements() const { return elements_; }

 private:
  struct Step {
    std::size_t element;
    Edge crossed;  // the edge shared with the previous element of the path
  };

  std::map<Edge, std::vector<std::size_t>> edge_elements() const {
    std::map<Edge, std::vector<std::size_t>> uses;
    for (std::size_t e = 0; e < elements_.size(); ++e)
      for (std::size_t i = 0; i < elements_[e].size(); ++i)
        uses[undirected(elements_[e][i], elements_[e][(i + 1) % elements_[e].size()])].push_back(e);
    return uses;
  }

  /// Breadth-first search from triangle `start` through quads to the nearest other triangle
  /// at least two steps away (a direct neighbour would leave a node between two quads only).
  std::vector<Step> path_from(std::size_t start) const {
    const auto uses = edge_elements();
    std::vector<std::optional<Step>> pred(elements_.size());
    std::vector<int> depth(elements_.size(), -1);
    std::deque<std::size_t> queue{start};
    depth[start] = 0;
    while (!queue.empty()) {
      const std::size_t e = queue.front();
      queue.pop_front();
      const Polygon& poly = elements_[e];
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Edge edge = undirected(poly[i], poly[(i + 1) % poly.size()]);
        for (std::size_t n : uses.at(edge)) {
          if (n == e || depth[n] >= 0) continue;
          const bool triangle = elements_[n].size() == 3;
          if (triangle && depth[e] == 0) continue;
          depth[n] = depth[e] + 1;
          pred[n] = Step{e, edge};
          if (triangle) return trace(n, pred);
          queue.push_back(n);
        }
      }
    }
    return {};
  }

  /// path[i].crossed is the edge between path[i - 1] and path[i] (none for path[0]).
  static std::vector<Step> trace(std::size_t end, const std::vector<std::optional<Step>>& pred) {
    std::vector<Step> path;
    for (std::size_t e = end;; e = pred[e]->element) {
      path.push_back({e, pred[e] ? pred[e]->crossed : Edge{kNone, kNone}});
      if (!pred[e]) break;
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  Point2 centroid(const Polygon& poly) const {
    Point2 c{0, 0};
    for (std::uint32_t v : poly) c = {c[0] + points_[v][0] / poly.size(), c[1] + points_[v][1] / poly.size()};
    return c;
  }

  /// The node on a crossed edge: its midpoint, or, on the edge of an end triangle, moved a
  /// quarter of the way towards the centroid of the quad beyond it (`into`): the triangle's
  /// quad is then convex at the node from the start, and the node stays inside the quad
  /// split around it. All quads are positive before any smoothing if the merged pairs are.
  std::uint32_t edge_node(const Edge& e, const Polygon* into) {
    Point2 m{0.5 * (points_[e.first][0] + points_[e.second][0]), 0.5 * (points_[e.first][1] + points_[e.second][1])};
    if (into) {
      const Point2 g = centroid(*into);
      m = {m[0] + (g[0] - m[0]) / 4, m[1] + (g[1] - m[1]) / 4};
    }
    points_.push_back(m);
    return static_cast<std::uint32_t>(points_.size() - 1);
  }

  static void insert(Polygon& poly, const Edge& e, std::uint32_t node) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const std::uint32_t a = poly[i], b = poly[(i + 1) % poly.size()];
      if (undirected(a, b) == e) {
        poly.insert(poly.begin() + static_cast<std::ptrdiff_t>(i + 1), node);
        return;
      }
    }
    VTM_REQUIRE(false, "recombine_triangles: a path element lacks its crossed edge");
  }

  /// A quad with nodes inserted on two of its edges (six nodes, `fresh` among them) as quads.
  std::vector<Polygon> split_hexagon(const Polygon& h, std::uint32_t fresh0, std::uint32_t fresh1) {
    const auto pos = [&](std::uint32_t v) { return static_cast<std::size_t>(std::find(h.begin(), h.end(), v) - h.begin()); };
    const std::size_t p0 = pos(fresh0), p1 = pos(fresh1), d = (p1 + 6 - p0) % 6;
    const auto at = [&](std::size_t i) { return h[i % 6]; };
    if (d == 3) return {{at(p0), at(p0 + 1), at(p0 + 2), at(p0 + 3)}, {at(p0 + 3), at(p0 + 4), at(p0 + 5), at(p0)}};
    VTM_REQUIRE(d == 2 || d == 4, "recombine_triangles: nodes inserted on one edge of a quad");
    const std::size_t i = d == 2 ? p0 : p1;
    Polygon corners;
    for (std::uint32_t v : h)
      if (v != fresh0 && v != fresh1) corners.push_back(v);
    points_.push_back(centroid(corners));
    const auto g = static_cast<std::uint32_t>(points_.size() - 1);
    return {{at(i), at(i + 1), at(i + 2), g}, {g, at(i + 2), at(i + 3), at(i + 4)}, {at(i + 4), at(i + 5), at(i), g}};
  }

  /// Nodes on the crossed edges; the end triangles become quads, the quads between them split.
  void join(const std::vector<Step>& path) {
    const std::size_t k = path.size() - 1;
    std::vector<std::uint32_t> fresh(path.size(), kNone);  // fresh[i]: node on path[i].crossed
    for (std::size_t i = 1; i <= k; ++i) {
      const Polygon* into = i == 1 ? &elements_[path[1].element] : i == k ? &elements_[path[k - 1].element] : nullptr;
      fresh[i] = edge_node(path[i].crossed, into);
      insert(elements_[path[i - 1].element], path[i].crossed, fresh[i]);
      insert(elements_[path[i].element], path[i].crossed, fresh[i]);
    }
    for (std::size_t i = 1; i < k; ++i) {
      auto parts = split_hexagon(elements_[path[i].element], fresh[i], fresh[i + 1]);
      elements_[path[i].element] = std::move(parts[0]);
      for (std::size_t j = 1; j < parts.size(); ++j) elements_.push_back(std::move(parts[j]));
    }
  }

  std::vector<Point2> points_;
  std::vector<Polygon> elements_;
};

/// Step 3: a free node in two quads only (they share both its edges) makes one of them
/// non-convex whatever the smoothing; the two quads become one, without the node. Repeated
/// until none is left (a merge can leave a neighbour in two quads).
void merge_valence_two(PlanarQuadMesh& m) {
  for (bool merged = true; merged;) {
    merged = false;
    std::vector<std::vector<std::size_t>> quads_of(m.points.size());
    for (std::size_t f = 0; f < m.quads.size(); ++f)
      for (std::uint32_t v : m.quads[f]) quads_of[v].push_back(f);
    std::vector<bool> gone(m.quads.size(), false);
    for (std::size_t v = m.n_boundary; v < m.points.size(); ++v) {
      if (quads_of[v].size() != 2 || gone[quads_of[v][0]] || gone[quads_of[v][1]]) continue;
      const auto from_v = [&](const Quad& q) {  // q rotated to start at v
        const auto at = static_cast<std::size_t>(std::find(q.begin(), q.end(), v) - q.begin());
        return Quad{q[at], q[(at + 1) % 4], q[(at + 2) % 4], q[(at + 3) % 4]};
      };
      const Quad a = from_v(m.quads[quads_of[v][0]]), b = from_v(m.quads[quads_of[v][1]]);
      if (b[1] != a[3] || b[3] != a[1]) continue;  // not one fan around v (cannot be in a valid mesh)
      m.quads[quads_of[v][0]] = {a[1], a[2], a[3], b[2]};
      gone[quads_of[v][1]] = true;
      merged = true;
    }
    std::vector<Quad> kept;
    for (std::size_t f = 0; f < m.quads.size(); ++f)
      if (!gone[f]) kept.push_back(m.quads[f]);
    m.quads = std::move(kept);
  }
}

/// The mesh without the free points no quad uses, renumbered in order.
PlanarQuadMesh drop_unused(PlanarQuadMesh m) {
  std::vector<std::uint32_t> index(m.points.size(), kNone);
  for (const Quad& q : m.quads)
    for (std::uint32_t v : q) index[v] = 0;
  std::vector<Point2> points;
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (v < m.n_boundary || index[v] != kNone) {
      index[v] = static_cast<std::uint32_t>(points.size());
      points.push_back(m.points[v]);
    }
  for (Quad& q : m.quads)
    for (std::uint32_t& v : q) v = index[v];
  m.points = std::move(points);
  return m;
}

/// Steps 1 and 2 on a triangulation: the quads, or the triangle left without a partner.
std::variant<PlanarQuadMesh, Polygon> match_and_join(const kernel::Triangulation2& tri, std::size_t n_fixed,
                                                     bool repairable) {
  const auto pairs = dual_pairs(tri, n_fixed);
  const auto mate = match(tri.triangles.size(), pairs, repairable);
  std::map<Edge, Quad> merged;
  for (const Pair& p : pairs) merged.emplace(Edge{p.t, p.u}, p.quad);
  std::vector<Polygon> elements;
  for (std::uint32_t t = 0; t < tri.triangles.size(); ++t) {
    const auto& tt = tri.triangles[t];
    if (mate[t] == kNone) elements.push_back({tt[0], tt[1], tt[2]});
    if (mate[t] != kNone && t < mate[t]) {
      const Quad& q = merged.at({t, mate[t]});
      elements.push_back({q[0], q[1], q[2], q[3]});
    }
  }
  PathJoiner joiner(tri.points, std::move(elements));
  if (auto stuck = joiner.run()) return *stuck;
  PlanarQuadMesh m;
  for (const Polygon& e : joiner.elements()) m.quads.push_back({e[0], e[1], e[2], e[3]});
  m.points = std::move(joiner).points();
  m.n_boundary = n_fixed;
  return m;
}

}  // namespace

Expected<PlanarQuadMesh> recombine_triangles(const kernel::Triangulation2& triangulation, std::size_t n_fixed,
                                             const RecombineOptions& options) {
  VTM_REQUIRE(n_fixed <= triangulation.points.size(), "recombine_triangles: n_fixed > points");
  for (const auto& t : triangulation.triangles)
    for (std::uint32_t v : t) VTM_REQUIRE(v < triangulation.points.size(), "recombine_triangles: bad point index");
  const auto all_fixed = [&](const auto& t) { return t[0] < n_fixed && t[1] < n_fixed && t[2] < n_fixed; };
  const std::set<Edge> every = chords_of(triangulation, n_fixed, all_fixed);
  std::set<Edge> chords = options.split_fixed_triangles ? every : std::set<Edge>{};
  bool repairable = false;
  for (int round = 0;; ++round) {
    const kernel::Triangulation2 tri = split_chords(triangulation, chords, n_fixed);
    auto result = match_and_join(tri, n_fixed, repairable);
    if (auto* m = std::get_if<PlanarQuadMesh>(&result)) {
      merge_valence_two(*m);
      return drop_unused(std::move(*m));
    }
    // A triangle without a partner: split the chords of the triangles at its nodes (of all
    // fixed-node triangles once that adds none, or after kLazyRounds).
    const Polygon& stuck = std::get<Polygon>(result);
    const auto near = [&](const auto& t) {
      return std::any_of(t.begin(), t.end(), [&](std::uint32_t v) { return std::find(stuck.begin(), stuck.end(), v) != stuck.end(); });
    };
    const std::size_t before = chords.size();
    if (round < kLazyRounds)
      for (const Edge& e : chords_of(tri, n_fixed, near)) chords.insert(e);
    if (chords.size() == before) chords.insert(every.begin(), every.end());
    if (chords.size() == before && !repairable) {
      repairable = true;  // last resort: pairs that are not convex yet, for the smoother to open
      continue;
    }
    if (chords.size() == before)
      return Diagnostic{"odd_region",
                        "recombine_triangles: a connected part of the region has an odd number of triangles (an odd "
                        "number of boundary edges): it has no all-quad mesh",
                        {}};
  }
}

}  // namespace vtm::hexmesh
