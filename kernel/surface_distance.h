// SPDX-License-Identifier: AGPL-3.0-or-later
/// Distances from points to a triangle soup, through CGAL's AABB tree on Epick (the third
/// CGAL wall: CGAL is included only in kernel/surface_distance.cpp).
///
/// Why CGAL and not a uniform grid: the reference surfaces are kernel boundaries and STL
/// files with triangles of very different sizes (long slivers next to small fillets), where
/// a uniform grid needs a cell-size heuristic and a brute-force fallback for far points;
/// the AABB tree answers both the nearest-triangle query (any distance) and the box query
/// (triangles near a point) exactly and in O(log m) per query. Its build costs about 0.1 s
/// per 100k triangles and the one translation unit costs compile time once.
///
/// Source: CGAL 5.5 manual, "3D Fast Intersection and Distance Computation (AABB Tree)".
/// Deviations: none.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "kernel/vec3.h"

namespace vtm::kernel {

/// Whether a, b, c are collinear (exact predicate): TriangleSearch leaves such triangles out.
bool is_degenerate(Vec3 a, Vec3 b, Vec3 c);

/// The test of TriangleSearch::within for one proper triangle abc: it meets the cube of
/// half-side `radius` about p (exact predicate) and its squared distance to p, in doubles, is
/// at most radius^2. Pre: abc not degenerate.
bool triangle_within(Vec3 p, double radius, Vec3 a, Vec3 b, Vec3 c);

/// A triangle soup indexed for distance queries. A value type would copy the tree; this
/// owns it through a pointer to keep CGAL out of the header (pimpl), so it is move-only.
class TriangleSearch {
 public:
  /// Pre (ContractError): every index < points.size(); points finite.
  /// Degenerate (zero-area) triangles are left out: CGAL's distances need proper ones, and in
  /// a closed surface their edges belong to neighbouring triangles.
  TriangleSearch(const std::vector<Vec3>& points,
                 const std::vector<std::array<std::uint32_t, 3>>& triangles);
  ~TriangleSearch();
  TriangleSearch(TriangleSearch&&) noexcept;
  TriangleSearch& operator=(TriangleSearch&&) noexcept;

  /// The number of triangles searched (the non-degenerate ones).
  std::size_t size() const;

  /// Euclidean distance from p to the nearest triangle; +inf when there is none.
  double distance(Vec3 p) const;

  /// The triangles (indices into the constructor's list, ascending) within `radius` of p:
  /// those for which triangle_within holds. Pre: radius >= 0.
  std::vector<std::uint32_t> within(Vec3 p, double radius) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtm::kernel
