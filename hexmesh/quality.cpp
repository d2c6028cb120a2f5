// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>

#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

using kernel::Vec3;

struct Corner {
  int at, e1, e2, e3;
};

// The corner tables (hexmesh/quality.h): (corner, i, j, k) with det[p_i - p_c, p_j - p_c, p_k - p_c].
constexpr Corner kHexCorners[] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                  {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
constexpr Corner kWedgeCorners[] = {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                    {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
constexpr Corner kPyramidCorners[] = {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}};
constexpr Corner kTetCorners[] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}};

// Outward faces (hexmesh/quality.h), for the volume and the face matching of the checker.
using Face = std::array<int, 4>;  // -1: a triangle
constexpr Face kHexFaces[] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
constexpr Face kWedgeFaces[] = {{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
constexpr Face kPyramidFaces[] = {{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};
constexpr Face kTetFaces[] = {{0, 2, 1, -1}, {0, 1, 3, -1}, {1, 2, 3, -1}, {0, 3, 2, -1}};

std::span<const Corner> corners_of(ElementType t) {
  switch (t) {
    case ElementType::Hex8: return kHexCorners;
    case ElementType::Wedge6: return kWedgeCorners;
    case ElementType::Pyramid5: return kPyramidCorners;
    case ElementType::Tet4: return kTetCorners;
    default: break;
  }
  throw ContractError("scaled_jacobian: not a solid element type");
}

std::span<const Face> faces_of(ElementType t) {
  switch (t) {
    case ElementType::Hex8: return kHexFaces;
    case ElementType::Wedge6: return kWedgeFaces;
    case ElementType::Pyramid5: return kPyramidFaces;
    case ElementType::Tet4: return kTetFaces;
    default: break;
  }
  throw ContractError("signed_volume: not a solid element type");
}

double det(Vec3 a, Vec3 b, Vec3 c) { return dot(a, cross(b, c)); }

/// Corner values e_prev x e_next . n / (|e_prev||e_next|), minimised over the corners.
double quad_corner_min(const std::array<Vec3, 4>& q, Vec3 unit_normal) {
  double m = 1;
  for (int i = 0; i < 4; ++i) {
    const Vec3 e_next = q[(i + 1) % 4] - q[i];
    const Vec3 e_prev = q[(i + 3) % 4] - q[i];
    const double scale = norm(e_next) * norm(e_prev);
    m = std::min(m, scale > 0 ? dot(cross(e_next, e_prev), unit_normal) / scale : 0.0);
  }
  return m;
}

}  // namespace

double quad_scaled_jacobian(const std::array<Vec3, 4>& q) {
  // Principal axes of the bilinear map (Verdict): their cross product is the centre normal.
  const Vec3 x1 = (q[1] - q[0]) + (q[2] - q[3]);
  const Vec3 x2 = (q[2] - q[1]) + (q[3] - q[0]);
  const Vec3 n = cross(x1, x2);
  if (norm(n) == 0) return 0;
  return quad_corner_min(q, normalized(n));
}

double quad_scaled_jacobian(const std::array<Vec3, 4>& q, Vec3 normal) {
  VTM_REQUIRE(norm(normal) > 0, "quad_scaled_jacobian: zero reference normal");
  return quad_corner_min(q, normalized(normal));
}

double scaled_jacobian(ElementType type, std::span<const Vec3> p) {
  VTM_REQUIRE(p.size() == static_cast<std::size_t>(node_count(type)), "scaled_jacobian: wrong node count");
  double m = 1;
  for (const Corner& c : corners_of(type)) {
    const Vec3 e1 = p[c.e1] - p[c.at], e2 = p[c.e2] - p[c.at], e3 = p[c.e3] - p[c.at];
    const double scale = norm(e1) * norm(e2) * norm(e3);
    m = std::min(m, scale > 0 ? det(e1, e2, e3) / scale : 0.0);
  }
  return m;
}

CornerSigns corner_signs(ElementType type, std::span<const Vec3> p) {
  VTM_REQUIRE(p.size() == static_cast<std::size_t>(node_count(type)), "corner_signs: wrong node count");
  CornerSigns s;
  for (const Corner& c : corners_of(type)) {
    // Relative to the corner: coordinates far from the origin lose no digits.
    const double d = det(p[c.e1] - p[c.at], p[c.e2] - p[c.at], p[c.e3] - p[c.at]);
    ++s.corners;
    s.nonpositive += d <= 0;
    s.negative += d < 0;
  }
  return s;
}

std::span<const std::array<int, 4>> outward_faces(ElementType type) { return faces_of(type); }

double signed_volume(ElementType type, std::span<const Vec3> p) {
  VTM_REQUIRE(p.size() == static_cast<std::size_t>(node_count(type)), "signed_volume: wrong node count");
  // Relative to node 0, so that coordinates far from the origin lose no digits.
  auto at = [&](int i) { return p[i] - p[0]; };
  double six_v = 0;
  for (const Face& f : faces_of(type)) {
    if (f[3] < 0) {
      six_v += det(at(f[0]), at(f[1]), at(f[2]));
      continue;
    }
    const Vec3 a = at(f[0]), b = at(f[1]), c = at(f[2]), d = at(f[3]);
    six_v += 0.5 * (det(a, b, c) + det(a, c, d) + det(a, b, d) + det(b, c, d));
  }
  return six_v / 6;
}

double tet_radius_ratio(const std::array<Vec3, 4>& p) {
  const Vec3 a = p[1] - p[0], b = p[2] - p[0], c = p[3] - p[0];
  const double six_v = std::abs(det(a, b, c));
  if (six_v == 0) return 0;
  // r_in = 3 V / (total face area); r_circ = |a^2 (b x c) + b^2 (c x a) + c^2 (a x b)| / (12 V).
  const double area = 0.5 * (norm(cross(a, b)) + norm(cross(b, c)) + norm(cross(c, a)) +
                             norm(cross(p[2] - p[1], p[3] - p[1])));
  const double r_in = 0.5 * six_v / area;
  const Vec3 w = dot(a, a) * cross(b, c) + dot(b, b) * cross(c, a) + dot(c, c) * cross(a, b);
  const double r_circ = norm(w) / (2 * six_v);
  return r_circ > 0 ? 3 * r_in / r_circ : 0;
}

double tet_min_dihedral(const std::array<Vec3, 4>& p) {
  // Edge (i, j) with the other two nodes (k, l): the angle between the components of p_k - p_i
  // and p_l - p_i normal to the edge (crossing both with the edge turns them alike).
  constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  double m = 180;
  for (const auto& e : kEdges) {
    const Vec3 d = p[e[1]] - p[e[0]];
    const Vec3 u = cross(d, p[e[2]] - p[e[0]]), v = cross(d, p[e[3]] - p[e[0]]);
    if (norm(u) == 0 || norm(v) == 0) return 0;
    m = std::min(m, std::atan2(norm(cross(u, v)), dot(u, v)) * 180 / 3.14159265358979323846);
  }
  return m;
}

QualitySummary summarize(std::vector<double> values, int n_bins) { return summarize(std::move(values), n_bins, -1, 1); }

QualitySummary summarize(std::vector<double> values, int n_bins, double bin_lo, double bin_hi) {
  VTM_REQUIRE(n_bins >= 1, "summarize: n_bins must be >= 1");
  VTM_REQUIRE(bin_lo < bin_hi, "summarize: empty histogram range");
  QualitySummary s;
  s.bin_lo = bin_lo;
  s.bin_hi = bin_hi;
  s.histogram.assign(static_cast<std::size_t>(n_bins), 0);
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.count = values.size();
  s.min = values.front();
  s.max = values.back();
  double sum = 0;
  for (double v : values) {
    sum += v;
    const int bin = static_cast<int>(std::floor((v - bin_lo) / (bin_hi - bin_lo) * n_bins));
    ++s.histogram[static_cast<std::size_t>(std::clamp(bin, 0, n_bins - 1))];
  }
  s.mean = sum / static_cast<double>(values.size());
  const double pos = 0.05 * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  s.p05 = values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
  return s;
}

std::string describe(const QualitySummary& s) {
  char head[160];
  std::snprintf(head, sizeof head, "n=%zu min=%.4f p5=%.4f mean=%.4f max=%.4f |", s.count, s.min, s.p05, s.mean,
                s.max);
  std::string out = head;
  const double width = (s.bin_hi - s.bin_lo) / static_cast<double>(s.histogram.size());
  for (std::size_t b = 0; b < s.histogram.size(); ++b) {
    if (s.histogram[b] == 0) continue;
    char bin[64];
    std::snprintf(bin, sizeof bin, " [%.2f,%.2f):%zu", s.bin_lo + width * static_cast<double>(b),
                  s.bin_lo + width * static_cast<double>(b + 1), s.histogram[b]);
    out += bin;
  }
  return out;
}

}  // namespace vtm::hexmesh
