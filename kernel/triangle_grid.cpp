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
  const double diagonal = distance(lo, hi);
  // The origin is moved off the bounding box by irrational fractions of its diagonal: a mesh
  // aligned with its box would otherwise put its planes of faces on cell faces, and every
  // face in two cells across.
  origin_ = lo - diagonal * Vec3{0.3183098861837907, 0.2763932022500210, 0.4142135623730950};
  const double magnitude = std::max({std::abs(origin_.x), std::abs(origin_.y), std::abs(origin_.z), std::abs(hi.x),
                                     std::abs(hi.y), std::abs(hi.z)});
  // Grown boxes a little larger than the radius, so that rounding in box_overlaps never
  // accepts a point outside its triangle's cells; the finest level keeps cells countable.
  const double slack = radius * (1 + 1e-9) + 8 * std::numeric_limits<double>::epsilon() * (magnitude + radius);
  const int finest = exponent(std::max({diagonal, radius, std::numeric_limits<double>::min()})) - 40;
  // A triangle's cells: at a level of cells 2 to 4 times its grown box (fewer entries than 1
  // to 2 times, for a few more candidates per query), at most 2 x 2 x 2 of them.
  const auto for_cells = [&](std::uint32_t t, auto&& f) {
    const auto& c = corners_[t];
    std::array<double, 3> low{}, high{};
    double extent = 0;
    for (int a = 0; a < 3; ++a) {
      low[a] = std::min({c[0][a], c[1][a], c[2][a]}) - slack - origin_[a];
      high[a] = std::max({c[0][a], c[1][a], c[2][a]}) + slack - origin_[a];
      extent = std::max(extent, high[a] - low[a]);
    }
    const int level = extent > 0 ? std::max(finest, exponent(extent) + 1) : finest;
    for (std::int64_t i = cell_of(low[0], level); i <= cell_of(high[0], level); ++i)
      for (std::int64_t j = cell_of(low[1], level); j <= cell_of(high[1], level); ++j)
        for (std::int64_t k = cell_of(low[2], level); k <= cell_of(high[2], level); ++k)
          f(level, mix(mix(mix(mix(0, level), i), j), k));
  };
  std::vector<char> proper(corners_.size());
  std::size_t n_entries = 0;
  for (std::uint32_t t = 0; t < corners_.size(); ++t) {
    const auto& c = corners_[t];
    proper[t] = !is_degenerate(c[0], c[1], c[2]);
    if (!proper[t]) continue;
    for_cells(t, [&](int level, std::uint64_t) {
      ++n_entries;
      if (levels_.empty() || levels_.back() != level) levels_.push_back(level);
    });
  }
  std::sort(levels_.begin(), levels_.end());
  levels_.erase(std::unique(levels_.begin(), levels_.end()), levels_.end());
  // A table of 2^b slots >= the entries, each the entries of the cells hashed to it, in one
  // array (counting sort on the slot, the cells computed twice): O(entries) to build, O(1) to
  // look up.
  std::size_t slots = 1;
  while (slots < n_entries) slots *= 2;
  mask_ = slots - 1;
  start_.assign(slots + 1, 0);
  for (std::uint32_t t = 0; t < corners_.size(); ++t)
    if (proper[t]) for_cells(t, [&](int, std::uint64_t cell) { ++start_[(cell & mask_) + 1]; });
  for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
  entries_.resize(n_entries);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::uint32_t t = 0; t < corners_.size(); ++t)
    if (proper[t]) for_cells(t, [&](int, std::uint64_t cell) { entries_[fill[cell & mask_]++] = {cell, t}; });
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
