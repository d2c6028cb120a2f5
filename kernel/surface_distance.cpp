// SPDX-License-Identifier: AGPL-3.0-or-later
// The third CGAL wall: AABB tree over Epick triangles behind kernel/surface_distance.h.
#include "kernel/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intersections_3/Iso_cuboid_3_Triangle_3.h>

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

K::Iso_cuboid_3 cube(Vec3 p, double radius) {
  return {p.x - radius, p.y - radius, p.z - radius, p.x + radius, p.y + radius, p.z + radius};
}

// The exact part of within(): the tree has already tested the cube against the triangle.
bool close_enough(const K::Point_3& q, double radius, const Triangle& t) {
  return CGAL::squared_distance(q, t) <= radius * radius;
}

}  // namespace

bool is_degenerate(Vec3 a, Vec3 b, Vec3 c) { return Triangle(point_of(a), point_of(b), point_of(c)).is_degenerate(); }

bool triangle_within(Vec3 p, double radius, Vec3 a, Vec3 b, Vec3 c) {
  const Triangle t(point_of(a), point_of(b), point_of(c));
  return CGAL::do_intersect(cube(p, radius), t) && close_enough(point_of(p), radius, t);
}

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
  std::vector<Primitive::Id> hits;
  impl_->tree.all_intersected_primitives(cube(p, radius), std::back_inserter(hits));
  const K::Point_3 q = point_of(p);
  for (const Iterator& it : hits) {
    if (close_enough(q, radius, *it))
      out.push_back(impl_->index[static_cast<std::size_t>(it - impl_->triangles.cbegin())]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace vtm::kernel
