// SPDX-License-Identifier: AGPL-3.0-or-later
/// Planar (2D) geometry behind the CGAL wall: polygon booleans for the thin-sheet reasoner
/// (imprinting a face on its parallel partner, paper §3.6) and a constrained Delaunay
/// triangulation that keeps a given boundary discretisation, for the quad meshers (paper §3.5).
/// Only plain arrays cross this header; CGAL lives in kernel/cgal_boolean_2d.cpp (booleans) and
/// kernel/cgal_2d.cpp (triangulation) (README "Toolchain notes": CGAL wall).
///
/// Conventions: a Loop2 is a closed polyline without the repeated first vertex. A canonical
/// Polygon2 has its outer ring counter-clockwise and its holes clockwise (by signed area, for a
/// ring pinched at a vertex), every ring starts at its lexicographically smallest vertex (x,
/// then y; a pinch vertex: the rotation smallest as a sequence), and holes are sorted.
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

/// Relative height below which clean_ring takes a turn-back for a spike: 1e-10 of the ring's
/// extent, far above the rounding of a 3D ring projected to 2D and far below any feature.
inline constexpr double kSpikeTolerance = 1e-10;

/// The ring without zero-length edges and without spikes: a vertex equal to its predecessor is
/// dropped, and so is the tip t of every spike, where the ring turns back (the edges before and
/// after t point in opposite half-planes) and the far end of the shorter edge lies within
/// kSpikeTolerance x (the larger side of the ring's bounding box) of the longer edge's line
/// (an exact zero-area spike, or one that rounding made a sliver). Repeated until none is left;
/// straight-through collinear vertices are kept. May return fewer than 3 vertices.
/// Deterministic; O(n^2) in the worst case, O(n) per pass.
Loop2 clean_ring(Loop2 ring);

/// The canonical form described above (same point set, rings re-oriented and rotated).
/// Pre: every ring has >= 3 vertices and non-zero area.
Polygon2 canonical(Polygon2 polygon);

/// Regularised boolean a op b, where each side is the union of its polygons (they may overlap).
/// A polygon is the region of its outer ring minus the regions of its holes. The region of a
/// ring is its even-odd region, on exact predicates: the ring may touch itself (pass twice
/// through a vertex), run along itself, cross itself, hold consecutive collinear vertices,
/// zero-length edges and spikes (clean_ring drops those first); holes may touch the outer
/// ring or one another at vertices or along runs of edges, overlap one another, or reach out
/// of the outer ring (only their part inside removes anything). Rings of any orientation.
/// Pre: every ring has >= 3 vertices, all coordinates finite (else ContractError naming the
///      operand, polygon and ring). A ring whose region is empty adds (removes) nothing.
/// Post: canonical polygons with disjoint interiors sorted by (outer ring, then holes); same
///       input => same output, bit for bit. Each polygon is what CGAL's Polygon_set_2 gives:
///       its outer ring is one connected component of the result's boundary walked from
///       outside, and each hole is the boundary of one bounded gap inside it. So
///       - a hole touching the outer ring (at a vertex) stays a hole: hole and outer ring then
///         share that vertex; holes touching one another stay separate holes sharing a vertex;
///       - pieces meeting at a single vertex are one polygon whose outer ring is pinched there
///         (passes twice through the vertex, both lobes counter-clockwise);
///       - a hole touching the outer ring at two or more vertices splits the interior, and the
///         polygon then stands for several pieces;
///       - a hole meeting the outer ring along a run of edges is no hole but a notch.
///       No ring runs along an edge twice. area, contains, distance_to_loop and canonical hold
///       for such polygons (signed areas, even-odd, segments; rotate to the smallest sequence).
/// Complexity: O((n + k) log n) for n input edges and k intersections, for simple operands.
/// Source: CGAL 2D Regularized Boolean Set-Operations (Fogel, Wein, Zukerman, Halperin),
///         Polygon_set_2 on Epeck; CGAL 2D Arrangements (with history) for the even-odd region
///         of rings CGAL does not take as they are; deviations: the result is rounded to double.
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
/// Loops may be pinched: a hole may touch the outer loop or another hole at a shared vertex,
/// and a loop may pass twice through one vertex, as long as every edge of the outer loop has
/// the outside on one side and the region on the other, and every edge of a hole the region
/// and that hole (so a hole folded into the outer loop as one self-touching loop is refused).
/// Pre: target_size > 0; every loop has >= 3 points, all coordinates finite.
/// Post: points[0, n_boundary) are the loops' points concatenated in input order, bit for bit,
///       then interior points sorted by (x, y); a point given more than once is one vertex,
///       at its first index (its later indices are in no triangle); every triangle is
///       counter-clockwise and inside the region; the triangles tile the region (their areas
///       sum to its area); triangles are sorted, each starting at its smallest index.
///       Deterministic.
/// Errors (Diagnostic codes): "bad_loop" (a loop with < 3 points or zero area),
///       "duplicate_point" (a zero-length edge), "self_intersection" (edges cross or overlap,
///       or a point lies inside another edge),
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
