// SPDX-License-Identifier: AGPL-3.0-or-later
// The CGAL-free part of planar_geometry.h: areas and the canonical polygon form.
#include "kernel/planar_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "kernel/error.h"

namespace vtm::kernel {
namespace {

/// Rotation of `ring` that starts at its lexicographically smallest vertex; among equal
/// smallest vertices (a pinched ring) the rotation that is smallest as a sequence.
Loop2 rotate_to_smallest(const Loop2& ring) {
  const std::size_t n = ring.size();
  const Point2 least = *std::min_element(ring.begin(), ring.end());
  auto rotated = [&](std::size_t start) {
    Loop2 r;
    r.reserve(n);
    for (std::size_t k = 0; k < n; ++k) r.push_back(ring[(start + k) % n]);
    return r;
  };
  Loop2 best;
  for (std::size_t s = 0; s < n; ++s) {
    if (ring[s] != least) continue;
    Loop2 candidate = rotated(s);
    if (best.empty() || candidate < best) best = std::move(candidate);
  }
  return best;
}

double twice_area(Point2 a, Point2 b, Point2 c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

Loop2 oriented(Loop2 ring, bool ccw) {
  if ((signed_area(ring) > 0) != ccw) std::reverse(ring.begin(), ring.end());
  return rotate_to_smallest(ring);
}

/// Whether the ring turns back at t (between p and q) along a spike: the far end of the shorter
/// edge lies within `height` of the longer edge's line.
bool is_spike(Point2 p, Point2 t, Point2 q, double height) {
  const double ux = t[0] - p[0], uy = t[1] - p[1], wx = q[0] - t[0], wy = q[1] - t[1];
  if (ux * wx + uy * wy >= 0) return false;
  const double longer = std::max(std::hypot(ux, uy), std::hypot(wx, wy));
  return std::abs(ux * wy - uy * wx) <= height * longer;
}

}  // namespace

Loop2 clean_ring(Loop2 ring) {
  if (ring.empty()) return ring;
  Point2 lo = ring[0], hi = ring[0];
  for (const Point2& q : ring)
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
  const double height = kSpikeTolerance * std::max(hi[0] - lo[0], hi[1] - lo[1]);
  // Passes in index order until nothing changes: removing a tip can expose the next one.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3;) {
      const std::size_t n = ring.size();
      const Point2 p = ring[(i + n - 1) % n], t = ring[i], q = ring[(i + 1) % n];
      if (t == p || is_spike(p, t, q, height)) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      } else {
        ++i;
      }
    }
  }
  while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
  return ring;
}

double signed_area(const Loop2& ring) {
  // Relative to the first vertex: fewer digits lost far from the origin.
  double twice = 0;
  const std::size_t n = ring.size();
  if (n < 3) return 0;
  const Point2 o = ring[0];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double ax = ring[i][0] - o[0], ay = ring[i][1] - o[1];
    const double bx = ring[i + 1][0] - o[0], by = ring[i + 1][1] - o[1];
    twice += ax * by - ay * bx;
  }
  return 0.5 * twice;
}

double area(const Polygon2& polygon) {
  double a = std::abs(signed_area(polygon.outer));
  for (const Loop2& h : polygon.holes) a -= std::abs(signed_area(h));
  return a;
}

double distance_to_loop(const Loop2& r, Point2 q) {
  double best = 1e300;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point2 a = r[i], b = r[(i + 1) % r.size()];
    const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
    const double s = len2 > 0 ? std::clamp(((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(a[0] + s * dx - q[0], a[1] + s * dy - q[1]));
  }
  return best;
}

std::array<Vec3, 2> plane_axes(Vec3 n) {
  const Vec3 u = normalized(std::abs(n.x) < 0.9 ? cross(n, {1, 0, 0}) : cross(n, {0, 1, 0}));
  return {u, cross(n, u)};
}

bool ring_contains(const std::vector<Vec3>& ring, Vec3 p, Vec3 n) {
  const auto [u, v] = plane_axes(n);
  Polygon2 poly;
  for (const Vec3& q : ring) poly.outer.push_back({dot(q, u), dot(q, v)});
  return contains(poly, {dot(p, u), dot(p, v)});
}

bool contains(const Polygon2& polygon, Point2 q) {
  auto in_ring = [&](const Loop2& r) {
    bool in = false;
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
      if ((r[i][1] > q[1]) != (r[j][1] > q[1]) &&
          q[0] < (r[j][0] - r[i][0]) * (q[1] - r[i][1]) / (r[j][1] - r[i][1]) + r[i][0])
        in = !in;
    return in;
  };
  return in_ring(polygon.outer) && std::none_of(polygon.holes.begin(), polygon.holes.end(), in_ring);
}

Polygon2 canonical(Polygon2 polygon) {
  VTM_REQUIRE(polygon.outer.size() >= 3 && signed_area(polygon.outer) != 0,
              "canonical: the outer ring needs >= 3 vertices and non-zero area");
  Polygon2 out;
  out.outer = oriented(std::move(polygon.outer), true);
  for (Loop2& h : polygon.holes) {
    VTM_REQUIRE(h.size() >= 3 && signed_area(h) != 0,
                "canonical: a hole needs >= 3 vertices and non-zero area");
    out.holes.push_back(oriented(std::move(h), false));
  }
  std::sort(out.holes.begin(), out.holes.end());
  return out;
}

std::vector<Point2> centroid_smoothing_pass(const Triangulation2& t, std::size_t n_fixed) {
  const std::size_t n = t.points.size();
  VTM_REQUIRE(n_fixed <= n, "centroid_smoothing_pass: n_fixed exceeds the point count");
  // Star of every point as a compressed row list of triangle indices.
  std::vector<std::size_t> first(n + 1, 0);
  for (const auto& tri : t.triangles)
    for (std::uint32_t v : tri) {
      VTM_REQUIRE(v < n, "centroid_smoothing_pass: triangle index out of range");
      ++first[v + 1];
    }
  for (std::size_t v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<std::size_t> star(first[n]), fill(first.begin(), first.end() - 1);
  for (std::size_t k = 0; k < t.triangles.size(); ++k)
    for (std::uint32_t v : t.triangles[k]) star[fill[v]++] = k;

  std::vector<Point2> p = t.points;
  auto corners = [&](std::size_t k, std::size_t v, Point2 at) {
    std::array<Point2, 3> c;
    for (int i = 0; i < 3; ++i) c[i] = t.triangles[k][i] == v ? at : p[t.triangles[k][i]];
    return c;
  };
  for (std::size_t v = n_fixed; v < n; ++v) {
    double sum_a = 0, sx = 0, sy = 0;
    for (std::size_t s = first[v]; s < first[v + 1]; ++s) {
      const auto c = corners(star[s], v, p[v]);
      const double a = twice_area(c[0], c[1], c[2]);
      sum_a += a;
      sx += a * (c[0][0] + c[1][0] + c[2][0]);
      sy += a * (c[0][1] + c[1][1] + c[2][1]);
    }
    if (!(sum_a > 0)) continue;
    const Point2 target{sx / (3 * sum_a), sy / (3 * sum_a)};
    bool valid = true;
    for (std::size_t s = first[v]; s < first[v + 1] && valid; ++s) {
      const auto c = corners(star[s], v, target);
      valid = twice_area(c[0], c[1], c[2]) > 0;
    }
    if (valid) p[v] = target;
  }
  return p;
}

}  // namespace vtm::kernel
