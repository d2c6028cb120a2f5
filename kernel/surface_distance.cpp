// SPDX-License-Identifier: AGPL-3.0-or-later
// The third CGAL wall: AABB tree over Epick triangles behind kernel/surface_distance.h.
#include "kernel/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "kernel/error.h"

namespace vtm::kernel {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = K::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point_of(Vec3 p) { return {p.x, p.y, p.z}; }

}  // namespace

struct TriangleSearch::Impl {
  std::vector<Triangle> triangles;   // the non-degenerate ones
  std::vector<std::uint32_t> index;  // their positions in the constructor's list
  Tree tree;
};

TriangleSearch::TriangleSearch(const std::vector<Vec3>& points,
                               const std::vector<std::array<std::uint32_t, 3>>& triangles)
    : impl_(std::make_unique<Impl>()) {
  impl_->triangles.reserve(triangles.size());
  std::size_t skipped = 0;
  for (const auto& t : triangles) {
    for (std::uint32_t i : t)
      VTM_REQUIRE(i < points.size(), "TriangleSearch: triangle index " + std::to_string(i) +
                                         " >= " + std::to_string(points.size()) + " points");
    const Triangle tri(point_of(points[t[0]]), point_of(points[t[1]]), point_of(points[t[2]]));
    if (tri.is_degenerate()) {
      ++skipped;
      continue;
    }  // CGAL's distances need a proper triangle
    impl_->index.push_back(static_cast<std::uint32_t>(impl_->triangles.size() + skipped));
    impl_->triangles.push_back(tri);
  }
  if (impl_->triangles.empty()) return;
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

TriangleSearch::~TriangleSearch() = default;
TriangleSearch::TriangleSearch(TriangleSearch&&) noexcept = default;
TriangleSearch& TriangleSearch::operator=(TriangleSearch&&) noexcept = default;

std::size_t TriangleSearch::size() const { return impl_->triangles.size(); }  // searchable ones

double TriangleSearch::distance(Vec3 p) const {
  if (impl_->triangles.empty()) return std::numeric_limits<double>::infinity();
  return std::sqrt(CGAL::to_double(impl_->tree.squared_distance(point_of(p))));
}

std::vector<std::uint32_t> TriangleSearch::within(Vec3 p, double radius) const {
  VTM_REQUIRE(radius >= 0, "TriangleSearch::within: negative radius");
  std::vector<std::uint32_t> out;
  if (impl_->triangles.empty()) return out;
  const K::Iso_cuboid_3 box(p.x - radius, p.y - radius, p.z - radius, p.x + radius, p.y + radius,
                            p.z + radius);
  std::vector<Primitive::Id> hits;
  impl_->tree.all_intersected_primitives(box, std::back_inserter(hits));
  const K::Point_3 q = point_of(p);
  const double r2 = radius * radius;
  for (const Iterator& it : hits) {
    if (CGAL::squared_distance(q, *it) <= r2)
      out.push_back(impl_->index[static_cast<std::size_t>(it - impl_->triangles.cbegin())]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace vtm::kernel
