// SPDX-License-Identifier: AGPL-3.0-or-later
#include "kernel/polyline.h"

#include <algorithm>

#include "kernel/error.h"

namespace vtm::kernel {

double polyline_length(const std::vector<Vec3>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += distance(p[i - 1], p[i]);
  return l;
}

Vec3 polyline_point_at(const std::vector<Vec3>& poly, double s) {
  VTM_REQUIRE(!poly.empty(), "polyline_point_at: empty polyline");
  const double target = s * polyline_length(poly);
  double walked = 0;
  for (std::size_t i = 1; i < poly.size(); ++i) {
    const double d = distance(poly[i - 1], poly[i]);
    if (walked + d >= target && d > 0) return poly[i - 1] + ((target - walked) / d) * (poly[i] - poly[i - 1]);
    walked += d;
  }
  return poly.back();
}

std::vector<std::size_t> polyline_corners(const std::vector<Vec3>& poly) {
  const double tiny = 1e-9 * polyline_length(poly);
  std::vector<std::size_t> out;
  // Direction into each point from the last point not within `tiny` of it, and out of it to
  // the next such point.
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    std::size_t a = i - 1, b = i + 1;
    while (a > 0 && distance(poly[a], poly[i]) <= tiny) --a;
    while (b + 1 < poly.size() && distance(poly[b], poly[i]) <= tiny) ++b;
    if (distance(poly[a], poly[i]) <= tiny || distance(poly[b], poly[i]) <= tiny) continue;
    const Vec3 u = normalized(poly[i] - poly[a]), v = normalized(poly[b] - poly[i]);
    if (norm(cross(u, v)) > 1e-3 || dot(u, v) < 0) out.push_back(i);
  }
  return out;
}

std::vector<std::size_t> polygon_corners(const std::vector<Vec3>& poly) {
  const std::size_t n = poly.size();
  std::vector<std::size_t> out;
  if (n < 3) return out;
  double perimeter = 0;
  for (std::size_t i = 0; i < n; ++i) perimeter += distance(poly[i], poly[(i + 1) % n]);
  const double tiny = 1e-9 * perimeter;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t a = (i + n - 1) % n, b = (i + 1) % n;
    for (std::size_t k = 0; k < n && distance(poly[a], poly[i]) <= tiny; ++k) a = (a + n - 1) % n;
    for (std::size_t k = 0; k < n && distance(poly[b], poly[i]) <= tiny; ++k) b = (b + 1) % n;
    if (distance(poly[a], poly[i]) <= tiny || distance(poly[b], poly[i]) <= tiny) continue;
    const Vec3 u = normalized(poly[i] - poly[a]), v = normalized(poly[b] - poly[i]);
    if (norm(cross(u, v)) > 1e-3 || dot(u, v) < 0) out.push_back(i);
  }
  return out;
}

double dist_to_polyline(Vec3 p, const std::vector<Vec3>& poly) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const Vec3 a = poly[i], d = poly[i + 1] - a;
    const double len2 = dot(d, d);
    const double s = len2 > 0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, distance(p, a + s * d));
  }
  if (poly.size() == 1) best = distance(p, poly[0]);
  return best;
}

bool same_polyline(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double tol) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (distance(a[i], b[i]) > tol) return false;
  return true;
}

double arc_length_at(const std::vector<Vec3>& poly, Vec3 p) {
  double walked = 0, best = 1e300, at = 0;
  for (std::size_t i = 1; i < poly.size(); ++i) {
    const Vec3 d = poly[i] - poly[i - 1];
    const double l = norm(d);
    const double s = l > 0 ? std::clamp(dot(p - poly[i - 1], d) / (l * l), 0.0, 1.0) : 0.0;
    const double dist = distance(poly[i - 1] + s * d, p);
    if (dist < best) best = dist, at = walked + s * l;
    walked += l;
  }
  return at;
}

}  // namespace vtm::kernel
