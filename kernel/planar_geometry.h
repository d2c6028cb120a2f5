// SPDX-License-Identifier: AGPL-3.0-or-later
/// Planar (2D) geometry behind the CGAL wall: polygon booleans for the thin-sheet reasoner
/// (imprinting a face on its parallel partner, paper §3.6) and a constrained Delaunay
/// triangulation that keeps a given boundary discretisation, for the quad meshers (paper §3.5).
/// Only plain arrays cross this header; CGAL lives in kernel/cgal_2d.cpp (README "Toolchain notes": CGAL wall).
///
/// Conventions: a Loop2 is a closed polyline without the repeated first vertex. A canonical
/// Polygon2 has its outer ring counter-clockwise and its holes clockwise, every ring starts at
/// its lexicographically smallest vertex (x, then y), and holes are sorted by that vertex.
///
/// Limitations: booleans run on exact rationals (Epeck) and round the result to double, so
/// a computed vertex may sit within one ulp of its exact place; collinear vertices that the
/// arrangement keeps (e.g. where the other operand's edge ended) are kept as well.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/expected.h"
#include "kernel/vec3.h"

namespace vtm::kernel {

using Point2 = std::array<double, 2>;
using Loop2 = std::vector<Point2>;  // closed polyline, the first vertex is not repeated

struct Polygon2 {
  Loop2 outer;
  std::vector<Loop2> holes;
  friend bool operator==(const Polygon2&, const Polygon2&) = default;
};

enum class BooleanOp { Intersection, Difference, Union };

/// Shoelace area: > 0 for a counter-clockwise ring. O(n).
double signed_area(const Loop2& ring);

/// Area of the outer ring minus the areas of the holes, whatever their orientation.
double area(const Polygon2& polygon);

/// Distance from q to the closed polyline `ring` (its segments, the closing one included).
double distance_to_loop(const Loop2& ring, Point2 q);

/// Whether q lies inside the polygon (inside its outer ring and in none of its holes), by the
/// even-odd rule; points on the boundary may go either way (test distance_to_loop first).
bool contains(const Polygon2& polygon, Point2 q);

/// In-plane axes {u, v} of a plane with unit normal n (u x v = n): u is n crossed with +x, or
/// with +y when n is close to x.
std::array<Vec3, 2> plane_axes(Vec3 n);

/// Whether the 3D point p lies inside the closed 3D ring (even-odd), both projected onto the
/// plane with normal n.
bool ring_contains(const std::vector<Vec3>& ring, Vec3 p, Vec3 n);

/// The canonical form described above (same point set, rings re-oriented and rotated).
/// Pre: every ring has >= 3 vertices and non-zero area.
Polygon2 canonical(Polygon2 polygon);

/// Regularised boolean a op b, where each side is the union of its polygons (they may overlap).
/// Pre: every ring is simple with >= 3 vertices; holes lie inside their outer ring and do not
///      overlap one another (CGAL's "valid polygon with holes"); any orientation is accepted.
///      Violations throw ContractError naming the operand and polygon.
/// Post: disjoint canonical polygons sorted by (first outer vertex, then the whole outer ring);
///       same input => same output, bit for bit.
/// Complexity: O((n + k) log n) for n input edges and k intersections.
/// Source: CGAL 2D Regularized Boolean Set-Operations (Fogel, Wein, Zukerman, Halperin),
///         Polygon_set_2 on Epeck; deviations: the result is rounded to double.
std::vector<Polygon2> polygon_boolean(const std::vector<Polygon2>& a, const std::vector<Polygon2>& b,
                                      BooleanOp op);

struct Triangulation2 {
  std::vector<Point2> points;                           // boundary points first, in input order
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise
  friend bool operator==(const Triangulation2&, const Triangulation2&) = default;
};

struct TriangulateOptions {
  double shape_bound = 0.125;    // CGAL aspect bound B = sin^2(min angle): 0.125 ~ 20.7 degrees
  double size_factor = 1.0;      // longest refined edge <= size_factor * target_size
  int smoothing_iterations = 5;  // centroid smoothing + re-triangulation rounds; 0: none
};

/// Constrained Delaunay triangulation of the region bounded by `loops` (the first is the outer
/// boundary, the others holes; any orientation) that keeps EXACTLY the given boundary points:
/// no Steiner point on a boundary edge. Interior points are added by Delaunay refinement
/// towards edges of about target_size, then smoothed: each round moves every interior point
/// once (centroid_smoothing_pass) and re-triangulates, which restores the Delaunay property.
/// Pre: target_size > 0; every loop has >= 3 points, all coordinates finite.
/// Post: points[0, n_boundary) are the loops' points concatenated in input order, bit for bit,
///       then interior points sorted by (x, y); every triangle is counter-clockwise and inside
///       the region; the triangles tile the region (their areas sum to its area); triangles
///       are sorted, each starting at its smallest index. Deterministic.
/// Errors (Diagnostic codes): "bad_loop" (a loop with < 3 points or zero area),
///       "duplicate_point", "self_intersection" (edges cross or a point lies on another edge),
///       "bad_nesting" (a hole outside the outer loop, or holes inside holes).
/// Source: Shewchuk 2002 Delaunay refinement via CGAL Delaunay_mesher_no_edge_refinement_2.
/// Deviations: boundary edges are never split, so triangles at a coarse boundary may miss the
///         angle bound. CGAL::lloyd_optimize_mesh_2 is not used: it keeps its moving vertices
///         in a std::set of handles (heap addresses), so its result could depend on the
///         allocator; the smoothing below is deterministic and close to one Lloyd step.
Expected<Triangulation2> triangulate_region(const std::vector<Loop2>& loops, double target_size,
                                            const TriangulateOptions& options = {});

/// One Gauss-Seidel pass of area-weighted centroid smoothing over the points with index
/// >= n_fixed, in index order: a point moves to the area-weighted mean of the centroids of
/// its triangles (the centroid of its star), and the move is skipped if it would make one of
/// those triangles non-positive. Returns the new point list (the connectivity is unchanged).
/// Pre: every triangle is counter-clockwise; n_fixed <= points.size().
/// Source: area-weighted Laplacian smoothing (cf. Field 1988, "Laplacian smoothing and
///         Delaunay triangulations"); deviations: none. O(points + triangles).
std::vector<Point2> centroid_smoothing_pass(const Triangulation2& t, std::size_t n_fixed);

}  // namespace vtm::kernel
