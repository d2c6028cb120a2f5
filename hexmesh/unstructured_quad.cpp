// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/unstructured_quad.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "hexmesh/plane_frame.h"
#include "hexmesh/quad_recombination.h"
#include "hexmesh/quad_smoothing.h"
#include "kernel/error.h"
#include "kernel/planar_geometry.h"

namespace vtm::hexmesh {
namespace {

using kernel::Point2;
using kernel::Loop2;
using kernel::Vec3;
using Quad = std::array<std::uint32_t, 4>;
using detail::Frame;
using detail::make_frame;

// A quad whose shortest edge (input boundary edges apart) is below this fraction of its longest
// is refused ("collapsed_edge"): its scaled Jacobian may look fine, but the edge is a
// near-coincident node pair in the mesh.
// The smoother keeps the worst ratio >= min(start, edge_ratio_floor), so this fires only when
// the split itself leaves such a sliver.
constexpr double kMinEdgeRatio = 0.05;
// A quad corner whose sine (planar_quad_quality) is at most this is flat, not convex: a coarse
// vertex alone in its triangle on a straight boundary gives a corner of exactly 180 degrees,
// which rounding in the plane's frame may show as +1e-16, and the hex swept from it has a
// zero Jacobian at that corner.
constexpr double kMinCornerSine = 1e-6;
constexpr double kPi = 3.14159265358979323846;
// The recombination's compass-search resolution (hexmesh/quad_smoothing.h): its quads cross
// gaps of 1/100 of their edges (a hole nearly touching the rim), whose nodes need finer steps.
constexpr double kSliverResolution = 1e-4;
// A region angle above this (150 degrees) at a coarse vertex is too flat for one quad corner.
constexpr double kFlatCorner = 2.618;

Diagnostic quad_error(std::string code, std::string message) {
  return Diagnostic{std::move(code), "unstructured_quad: " + std::move(message), {}};
}

/// The loops in plane coordinates, after the count, parity and planarity checks.
Expected<std::vector<Loop2>> to_plane(const std::vector<std::vector<Vec3>>& loops, const Frame& frame,
                                      double plane_tolerance) {
  if (loops.empty()) return quad_error("bad_loop", "no loops");
  Vec3 lo = loops[0].empty() ? Vec3{} : loops[0][0], hi = lo;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const std::size_t n = loops[l].size();
    if (n < 4)
      return quad_error("bad_loop", "loop " + std::to_string(l) + " has " + std::to_string(n) + " nodes; a loop needs >= 4");
    if (n % 2 != 0) return quad_error("odd_loop", "loop " + std::to_string(l) + " has an odd node count " +
                                                      std::to_string(n));
    for (const Vec3& p : loops[l]) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  const double tol = plane_tolerance * distance(lo, hi);
  std::vector<Loop2> rings(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (std::size_t k = 0; k < loops[l].size(); ++k) {
      const double off = dot(loops[l][k] - frame.origin, frame.n);
      if (std::abs(off) > tol)
        return quad_error("not_planar", "node " + std::to_string(k) + " of loop " + std::to_string(l) +
                                            " is " + std::to_string(off) + " off the plane");
      rings[l].push_back(frame.to_2d(loops[l][k]));
    }
  return rings;
}

/// Parity (0 or 1) of the nodes kept on the coarse boundary. A skipped node becomes the
/// midpoint of a coarse edge: harmless at a convex corner, but at a reflex corner it lies
/// inside the coarse triangle and tangles the quads there, so reflex corners weigh 4 and
/// convex ones 1 (corner: turning angle > 30 degrees); ties keep parity 0.
/// `region_left`: whether the region lies to the left of the loop's direction.
int corner_parity(const Loop2& ring, bool region_left) {
  int kept[2] = {0, 0};
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point2 &a = ring[(k + n - 1) % n], &b = ring[k], &c = ring[(k + 1) % n];
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
    const double turn = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);  // > 0: left turn
    if (std::abs(turn) > 0.5236) kept[k % 2] += (turn > 0) == region_left ? 1 : 4;
  }
  return kept[1] > kept[0] ? 1 : 0;
}

/// Interior angle (radians) of the region at fine node k of a loop.
double interior_angle(const Loop2& ring, std::size_t k, bool region_left) {
  const std::size_t n = ring.size();
  const Point2 &a = ring[(k + n - 1) % n], &b = ring[k], &c = ring[(k + 1) % n];
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
  const double turn = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  return region_left ? kPi - turn : kPi + turn;
}

/// A coarse boundary vertex in one coarse triangle is the corner of one quad, whose angle
/// there is the region's angle at that node: where that is nearly flat or reflex (a node in
/// the middle of a side kept on the coarse boundary, at a coarse ear), the quad degenerates
/// whatever the smoothing does. Such a triangle is split in three at its centroid, so that
/// the vertex is in two triangles and its angle is shared by two quads.
void split_lone_corners(kernel::Triangulation2& coarse, const std::vector<Loop2>& fine, const std::vector<int>& parity,
                        const std::vector<bool>& region_left) {
  std::vector<std::pair<std::size_t, std::size_t>> where;  // coarse boundary vertex -> (loop, fine node)
  for (std::size_t l = 0; l < fine.size(); ++l)
    for (std::size_t k = parity[l]; k < fine[l].size(); k += 2) where.push_back({l, k});
  std::vector<int> count(coarse.points.size(), 0);
  for (const auto& t : coarse.triangles)
    for (std::uint32_t v : t) ++count[v];
  std::vector<std::array<std::uint32_t, 3>> out;
  for (const auto& t : coarse.triangles) {
    bool split = false;
    for (std::uint32_t v : t)
      split = split || (v < where.size() && count[v] == 1 &&
                        interior_angle(fine[where[v].first], where[v].second, region_left[where[v].first]) > kFlatCorner);
    if (!split) {
      out.push_back(t);
      continue;
    }
    const auto g = static_cast<std::uint32_t>(coarse.points.size());
    const Point2 &a = coarse.points[t[0]], &b = coarse.points[t[1]], &c = coarse.points[t[2]];
    coarse.points.push_back({(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3});
    out.push_back({t[0], t[1], g});
    out.push_back({t[1], t[2], g});
    out.push_back({t[2], t[0], g});
  }
  coarse.triangles = std::move(out);
}

using PlanarQuads = PlanarQuadMesh;

double quad_quality(const PlanarQuads& m, const Quad& q) {
  return planar_quad_quality({m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]});
}

/// Step 2: the quads of the coarse triangles. The midpoint of a coarse boundary edge is the
/// fine node skipped between its ends.
class TriangleSplitter {
 public:
  TriangleSplitter(const kernel::Triangulation2& coarse, const std::vector<Loop2>& fine, const std::vector<int>& parity)
      : coarse_(coarse), fine_(fine), parity_(parity) {
    for (std::size_t l = 0; l < fine.size(); ++l) {
      for (std::size_t k = 0; k < fine[l].size() / 2; ++k) {
        final_.push_back(static_cast<std::uint32_t>(m_.points.size() + parity[l] + 2 * k));
        loop_pos_.push_back({l, k, m_.points.size()});
      }
      m_.points.insert(m_.points.end(), fine[l].begin(), fine[l].end());
    }
    m_.n_boundary = m_.points.size();
    for (std::size_t c = final_.size(); c < coarse.points.size(); ++c) {
      final_.push_back(static_cast<std::uint32_t>(m_.points.size()));
      m_.points.push_back(coarse.points[c]);
    }
  }

  PlanarQuads run() && {
    std::vector<std::array<std::uint32_t, 3>> mids;
    for (const auto& t : coarse_.triangles) mids.push_back({midpoint(t[0], t[1]), midpoint(t[1], t[2]), midpoint(t[2], t[0])});
    for (std::size_t f = 0; f < coarse_.triangles.size(); ++f) split(coarse_.triangles[f], mids[f]);
    return std::move(m_);
  }

 private:
  struct LoopPos {
    std::size_t loop, k, first;  // coarse boundary vertex k of a loop whose fine nodes start at first
  };

  /// The skipped fine node if (a, b) is a coarse boundary edge, else a (shared) new midpoint.
  std::uint32_t midpoint(std::uint32_t a, std::uint32_t b) {
    const std::size_t nc = loop_pos_.size();
    if (a < nc && b < nc && loop_pos_[a].loop == loop_pos_[b].loop) {
      const LoopPos &pa = loop_pos_[a], &pb = loop_pos_[b];
      const std::size_t n = fine_[pa.loop].size(), half = n / 2, par = parity_[pa.loop];
      if (pb.k == (pa.k + 1) % half) return static_cast<std::uint32_t>(pa.first + (par + 2 * pa.k + 1) % n);
      if (pa.k == (pb.k + 1) % half) return static_cast<std::uint32_t>(pa.first + (par + 2 * pb.k + 1) % n);
    }
    const auto [it, inserted] = midpoints_.emplace(std::pair{std::min(a, b), std::max(a, b)},
                                                   static_cast<std::uint32_t>(m_.points.size()));
    if (inserted)
      m_.points.push_back({0.5 * (coarse_.points[a][0] + coarse_.points[b][0]),
                           0.5 * (coarse_.points[a][1] + coarse_.points[b][1])});
    return it->second;
  }

  /// Three quads around the centroid g. Where a skipped node S on edge (a, b) lies so far inside
  /// the triangle (a reflex corner) that one of them is not positive: two quads split by S-c.
  ///
  ///          c                     c
  ///        /   \                 / | \          left:  (a, S, g, mca), (b, mbc, g, S),
  ///     mca     mbc           mca  |  mbc                (c, mca, g, mbc)
  ///      /   g   \               /  S  \        right: (S, b, mbc, c), (c, mca, a, S)
  ///     a----S----b             a--/ \--b
  void split(const std::array<std::uint32_t, 3>& t, const std::array<std::uint32_t, 3>& mid) {
    const auto g = static_cast<std::uint32_t>(m_.points.size());
    Point2 c{0, 0};
    for (std::uint32_t v : t) c = {c[0] + coarse_.points[v][0] / 3, c[1] + coarse_.points[v][1] / 3};
    m_.points.push_back(c);
    std::array<Quad, 3> q;
    bool positive = true;
    for (int i = 0; i < 3; ++i) {
      q[i] = {final_[t[i]], mid[i], g, mid[(i + 2) % 3]};
      positive = positive && quad_quality(m_, q[i]) > 0;
    }
    const auto boundary = [&](int i) { return mid[i] < m_.n_boundary; };
    const int n_boundary_edges = boundary(0) + boundary(1) + boundary(2);
    if (positive || n_boundary_edges != 1) {
      m_.quads.insert(m_.quads.end(), q.begin(), q.end());
      return;
    }
    m_.points.pop_back();  // no centroid
    const int i = boundary(0) ? 0 : boundary(1) ? 1 : 2;
    const std::uint32_t a = final_[t[i]], b = final_[t[(i + 1) % 3]], cc = final_[t[(i + 2) % 3]];
    m_.quads.push_back({mid[i], b, mid[(i + 1) % 3], cc});
    m_.quads.push_back({cc, mid[(i + 2) % 3], a, mid[i]});
  }

  const kernel::Triangulation2& coarse_;
  const std::vector<Loop2>& fine_;
  const std::vector<int>& parity_;
  PlanarQuads m_;
  std::vector<std::uint32_t> final_;  // coarse vertex -> final point
  std::vector<LoopPos> loop_pos_;     // coarse boundary vertex -> its loop
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints_;
};

/// Whether points i and j (< n_boundary) are consecutive nodes of one input loop.
bool input_edge(std::uint32_t i, std::uint32_t j, const std::vector<Loop2>& fine) {
  std::size_t first = 0;
  for (const Loop2& l : fine) {
    const std::size_t n = l.size();
    if (i < first + n) {
      if (j < first || j >= first + n) return false;
      const std::size_t a = i - first, b = j - first;
      return (a + 1) % n == b || (b + 1) % n == a;
    }
    first += n;
  }
  return false;
}

/// A quad's shortest edge over its longest, edges of the input boundary left out of the
/// shortest: a short boundary edge (a small step of the part, 0.05 next to 5) is the
/// geometry's and is in the walls' meshes already; a short edge the mesher made is two nearly
/// coincident nodes. 1 if all four edges are input edges. With a finite `gap` (the
/// recombination), the shortest edge is measured against min(longest, gap) instead: across
/// a sliver the geometry imposes short edges too.
double made_edge_ratio(const PlanarQuads& m, const Quad& q, const std::vector<Loop2>& fine, double gap) {
  double shortest = std::numeric_limits<double>::infinity(), longest = 0;
  for (int i = 0; i < 4; ++i) {
    const std::uint32_t a = q[i], b = q[(i + 1) % 4];
    const double l = std::hypot(m.points[a][0] - m.points[b][0], m.points[a][1] - m.points[b][1]);
    longest = std::max(longest, l);
    if (!(a < m.n_boundary && b < m.n_boundary && input_edge(a, b, fine))) shortest = std::min(shortest, l);
  }
  if (!std::isfinite(shortest)) return 1;
  const double scale = std::min(longest, gap);
  return scale > 0 ? shortest / scale : 0.0;
}

/// The region's narrowest gap: the smallest distance from a boundary node to a boundary edge
/// not at it (infinite if that is 0, where loops touch). O(n^2) in the boundary nodes.
double narrowest_gap(const std::vector<Loop2>& fine) {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < fine.size(); ++l)
    for (std::size_t k = 0; k < fine[l].size(); ++k)
      for (std::size_t e = 0; e < fine.size(); ++e)
        for (std::size_t i = 0; i < fine[e].size(); ++i) {
          const std::size_t j = (i + 1) % fine[e].size();
          if (e == l && (i == k || j == k)) continue;
          const Point2 &p = fine[l][k], &a = fine[e][i], &b = fine[e][j];
          const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
          const double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
          gap = std::min(gap, std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy));
        }
  return gap > 0 ? gap : std::numeric_limits<double>::infinity();
}

/// Why a smoothed mesh is refused ("inverted", "collapsed_edge"), if it is; `gap` as for
/// made_edge_ratio.
std::optional<Diagnostic> refusal(const PlanarQuads& m, const std::vector<Loop2>& fine,
                                  double gap = std::numeric_limits<double>::infinity()) {
  for (std::size_t f = 0; f < m.quads.size(); ++f) {
    const Quad& q = m.quads[f];
    if (!(quad_quality(m, q) > kMinCornerSine))
      return quad_error("inverted", "quad " + std::to_string(f) + " stays non-positive after smoothing");
    const double ratio = made_edge_ratio(m, q, fine, gap);
    if (!(ratio >= kMinEdgeRatio))
      return quad_error("collapsed_edge", "quad " + std::to_string(f) + " has an edge " + std::to_string(ratio) +
                                              (std::isfinite(gap) ? " times its longest (or the narrowest gap)"
                                                                  : " times its longest") +
                                              " after smoothing");
  }
  return std::nullopt;
}

/// Steps 1-3 for one parity choice, with or without the split of lone flat corners.
Expected<PlanarQuads> mesh_with_parity(const std::vector<Loop2>& fine, const std::vector<int>& parity,
                                       const std::vector<bool>& region_left, bool split_corners, double target_size,
                                       const UnstructuredQuadOptions& options) {
  std::vector<Loop2> coarse(fine.size());
  for (std::size_t l = 0; l < fine.size(); ++l)
    for (std::size_t k = parity[l]; k < fine[l].size(); k += 2) coarse[l].push_back(fine[l][k]);
  auto tri = kernel::triangulate_region(coarse, options.coarse_factor * target_size,
                                        {.smoothing_iterations = options.triangle_smoothing});
  if (!tri) return quad_error("coarse_boundary", "every other boundary node does not bound a valid region (" +
                                                     tri.error().message + ")");
  kernel::Triangulation2 coarse_mesh = std::move(tri).value();
  if (split_corners) split_lone_corners(coarse_mesh, fine, parity, region_left);
  PlanarQuads m = TriangleSplitter(coarse_mesh, fine, parity).run();
  m.points = smooth_planar_quads(std::move(m.points), m.quads, m.n_boundary, options.smoothing);
  if (auto bad = refusal(m, fine)) return *bad;
  return m;
}

/// The general fallback: a triangulation with every boundary node, recombined into quads
/// (hexmesh/quad_recombination.h), then untangled and smoothed; at the target size, then at
/// finer ones (more interior nodes give the smoother room where a quad stays folded).
Expected<PlanarQuads> mesh_recombined(const std::vector<Loop2>& fine, double target_size,
                                      const UnstructuredQuadOptions& options) {
  std::size_t n_boundary = 0;
  for (const Loop2& l : fine) n_boundary += l.size();
  std::optional<Diagnostic> last;
  const double gap = narrowest_gap(fine);
  for (const double factor : {1.0, 0.5, 0.25}) {
    auto tri = kernel::triangulate_region(fine, factor * target_size, {.smoothing_iterations = options.triangle_smoothing});
    if (!tri) return quad_error(tri.error().code, tri.error().message);
    for (const bool split : {false, true}) {
      auto rec = recombine_triangles(tri.value(), n_boundary, {.split_fixed_triangles = split});
      if (!rec) return quad_error(rec.error().code, rec.error().message);  // an odd part: at no size
      PlanarQuads m = std::move(rec).value();
      QuadSmoothingOptions smoothing = options.smoothing;
      smoothing.iterations = 2 * smoothing.iterations;  // the flat corners of step 2 need untangling first
      smoothing.search_resolution = std::min(smoothing.search_resolution, kSliverResolution);
      m.points = smooth_planar_quads(std::move(m.points), m.quads, m.n_boundary, smoothing);
      last = refusal(m, fine, gap);
      if (!last) return m;
    }
  }
  return *last;
}

}  // namespace

Expected<QuadMesh> unstructured_quad(const std::vector<std::vector<Vec3>>& loops, const kernel::Plane& plane,
                                     double target_size, const UnstructuredQuadOptions& options) {
  VTM_REQUIRE(std::isfinite(target_size) && target_size > 0, "unstructured_quad: target_size must be > 0");
  VTM_REQUIRE(norm(plane.normal) > 0, "unstructured_quad: zero plane normal");
  const Frame frame = make_frame(plane);
  auto fine = to_plane(loops, frame, options.plane_tolerance);
  if (!fine) return fine.error();
  // The region itself must be valid: a plain constrained triangulation of the input loops.
  auto check = kernel::triangulate_region(fine.value(), 1, {.shape_bound = 0, .size_factor = 1e300,
                                                           .smoothing_iterations = 0});
  if (!check) return quad_error(check.error().code, check.error().message);
  QuadMesh mesh;
  for (const auto& loop : loops) mesh.points.insert(mesh.points.end(), loop.begin(), loop.end());
  mesh.n_boundary = mesh.points.size();
  if (loops.size() == 1 && loops[0].size() == 4) {  // the only loop: one quad
    const Loop2& r = fine.value()[0];
    const Quad q = kernel::signed_area(r) > 0 ? Quad{0, 1, 2, 3} : Quad{0, 3, 2, 1};
    if (!(planar_quad_quality({r[q[0]], r[q[1]], r[q[2]], r[q[3]]}) > kMinCornerSine))
      return quad_error("inverted", "the four-node loop is not a convex quad");
    mesh.quads.push_back(q);
    return mesh;
  }
  std::vector<int> parity;
  std::vector<bool> region_left;
  for (std::size_t l = 0; l < fine.value().size(); ++l) {
    const bool ccw = kernel::signed_area(fine.value()[l]) > 0;
    region_left.push_back((l == 0) == ccw);
    parity.push_back(corner_parity(fine.value()[l], region_left.back()));
  }
  // Both parities as they are, then both with the lone flat corners split (the split helps
  // where a quad's corner would be flat, and can hurt elsewhere: it is the second resort).
  Expected<PlanarQuads> planar = quad_error("inverted", "not tried");
  std::optional<Diagnostic> first;
  // The triangle splitting needs a coarse boundary of >= 3 nodes per loop.
  const bool splittable = std::all_of(loops.begin(), loops.end(), [](const auto& l) { return l.size() >= 6; });
  if (options.method != PaveMethod::recombine_only && splittable)
    for (const bool split : {false, true})
      for (int flip = 0; flip < 2 && !planar; ++flip) {
        std::vector<int> par = parity;
        if (flip)
          for (int& p : par) p = 1 - p;
        planar = mesh_with_parity(fine.value(), par, region_left, split, target_size, options);
        if (!planar && !split) first = planar.error();  // the reason given: as without the split
      }
  if (!planar && options.method == PaveMethod::split_only)
    return first ? *first
                 : quad_error("bad_loop", "a loop with 4 nodes has no coarse boundary: only the recombination meshes it");
  if (!planar) {
    planar = mesh_recombined(fine.value(), target_size, options);
    const std::string prefix = "unstructured_quad: ";
    if (!planar && first && planar.error().message.starts_with(prefix))
      return Diagnostic{planar.error().code, first->message + "; recombined: " + planar.error().message.substr(prefix.size()), {}};
  }
  if (!planar) return planar.error();
  const PlanarQuads& m = planar.value();
  for (std::size_t v = m.n_boundary; v < m.points.size(); ++v) mesh.points.push_back(frame.to_3d(m.points[v]));
  mesh.quads = m.quads;
  return mesh;
}

}  // namespace vtm::hexmesh
