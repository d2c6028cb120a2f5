// SPDX-License-Identifier: AGPL-3.0-or-later
#include "kernel/triangle_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "kernel/error.h"
#include "kernel/surface_distance.h"

namespace vtm::kernel {
namespace {

std::uint64_t mix(std::uint64_t h, std::int64_t v) {
  // splitmix64 step: spreads neighbouring cells over the key space.
  std::uint64_t z = h + static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The exponent e with x <= 2^e (x > 0 finite).
int exponent(double x) {
  int e = 0;
  std::frexp(x, &e);
  return e;
}

// The cell of coordinate x (from the origin) at a level: monotone in x, clamped far away.
std::int64_t cell_of(double x, int level) {
  constexpr double kFar = 4.0e18;  // < 2^63
  return static_cast<std::int64_t>(std::clamp(std::floor(std::ldexp(x, -level)), -kFar, kFar));
}

// The triangle's bounding box overlaps the cube of half-side r about p, in the doubles
// CGAL's cube is made of: a necessary condition of the exact cube-triangle test.
bool box_overlaps(const std::array<Vec3, 3>& t, Vec3 p, double r) {
  for (int a = 0; a < 3; ++a) {
    const double lo = std::min({t[0][a], t[1][a], t[2][a]}), hi = std::max({t[0][a], t[1][a], t[2][a]});
    if (hi < p[a] - r || lo > p[a] + r) return false;
  }
  return true;
}

}  // namespace

TriangleGrid::TriangleGrid(const std::vector<Vec3>& points, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                           double radius)
    : radius_(radius) {
  VTM_REQUIRE(radius >= 0 && std::isfinite(radius), "TriangleGrid: radius must be finite and >= 0");
  corners_.reserve(triangles.size());
  for (const auto& t : triangles) {
    for (std::uint32_t i : t)
      VTM_REQUIRE(i < points.size(), "TriangleGrid: triangle index " + std::to_string(i) + " >= " +
                                         std::to_string(points.size()) + " points");
    corners_.push_back({points[t[0]], points[t[1]], points[t[2]]});
  }
  if (points.empty()) return;
  const auto [lo, hi] = bounding_box(points);
  origin_ = lo;
  const double magnitude = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x), std::abs(hi.y),
                                     std::abs(hi.z)});
  // Grown boxes a little larger than the radius, so that rounding in box_overlaps never
  // accepts a point outside its triangle's cells; the finest level keeps cells countable.
  const double slack = radius * (1 + 1e-9) + 8 * std::numeric_limits<double>::epsilon() * (magnitude + radius);
  const int finest = exponent(std::max({distance(lo, hi), radius, std::numeric_limits<double>::min()})) - 40;
  std::vector<Entry> entries;
  entries.reserve(4 * corners_.size());
  for (std::uint32_t t = 0; t < corners_.size(); ++t) {
    const auto& c = corners_[t];
    if (is_degenerate(c[0], c[1], c[2])) continue;
    std::array<std::int64_t, 3> first{}, last{};
    double extent = 0;
    for (int a = 0; a < 3; ++a) extent = std::max(extent, std::max({c[0][a], c[1][a], c[2][a]}) -
                                                              std::min({c[0][a], c[1][a], c[2][a]}) + 2 * slack);
    const int level = extent > 0 ? std::max(finest, exponent(extent)) : finest;
    for (int a = 0; a < 3; ++a) {
      first[a] = cell_of(std::min({c[0][a], c[1][a], c[2][a]}) - slack - origin_[a], level);
      last[a] = cell_of(std::max({c[0][a], c[1][a], c[2][a]}) + slack - origin_[a], level);
    }
    for (std::int64_t i = first[0]; i <= last[0]; ++i)
      for (std::int64_t j = first[1]; j <= last[1]; ++j)
        for (std::int64_t k = first[2]; k <= last[2]; ++k) entries.push_back({mix(mix(mix(mix(0, level), i), j), k), t});
    levels_.push_back(level);
  }
  std::sort(levels_.begin(), levels_.end());
  levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
  // A table of 2^b slots >= the entries, each the entries of the cells hashed to it, in one
  // array (counting sort on the slot): O(entries) to build, O(1) to look up.
  std::size_t slots = 1;
  while (slots < entries.size()) slots *= 2;
  mask_ = slots - 1;
  start_.assign(slots + 1, 0);
  for (const Entry& e : entries) ++start_[(e.cell & mask_) + 1];
  for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
  entries_.resize(entries.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (const Entry& e : entries) entries_[fill[e.cell & mask_]++] = e;
}

std::uint64_t TriangleGrid::cell_key(int level, Vec3 p) const {
  const Vec3 d = p - origin_;
  return mix(mix(mix(mix(0, level), cell_of(d.x, level)), cell_of(d.y, level)), cell_of(d.z, level));
}

std::vector<std::uint32_t> TriangleGrid::candidates(Vec3 p, std::pair<std::uint32_t, std::uint32_t> skip) const {
  std::vector<std::uint32_t> out;
  for (int level : levels_) {
    const std::uint64_t key = cell_key(level, p);
    const std::size_t slot = key & mask_;
    for (std::uint32_t i = start_[slot]; i < start_[slot + 1]; ++i) {
      const Entry& e = entries_[i];
      if (e.cell != key) continue;  // another cell in the same slot
      const std::uint32_t t = e.triangle;
      if ((t < skip.first || t >= skip.second) && box_overlaps(corners_[t], p, radius_)) out.push_back(t);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());  // a hash collision can repeat one
  return out;
}

std::vector<std::uint32_t> TriangleGrid::within(Vec3 p) const {
  std::vector<std::uint32_t> out = candidates(p, {0, 0});
  std::erase_if(out, [&](std::uint32_t t) {
    const auto& c = corners_[t];
    return !triangle_within(p, radius_, c[0], c[1], c[2]);
  });
  return out;
}

std::optional<std::uint32_t> TriangleGrid::first_within(Vec3 p, std::pair<std::uint32_t, std::uint32_t> skip) const {
  for (std::uint32_t t : candidates(p, skip)) {
    const auto& c = corners_[t];
    if (triangle_within(p, radius_, c[0], c[1], c[2])) return t;
  }
  return std::nullopt;
}

}  // namespace vtm::kernel
