// SPDX-License-Identifier: AGPL-3.0-or-later
/// All-quad mesh of a planar face with holes that keeps EXACTLY the given boundary nodes (the
/// interface edge meshes, paper §3.5), for paved source faces of sweeps (paper §3.4: "source
/// faces can either be paved or mapped"). Each loop needs an even node count, which is why the
/// interval assignment puts even-sum constraints on such faces (paper §3.4, Figure 3).
///
/// Method (triangle splitting with the skipped boundary nodes as edge midpoints):
///   1. every other node of each loop forms a coarse boundary (the parity per loop keeps the
///      most corners, reflex ones first), triangulated at ~coarse_factor * target_size
///      (kernel::triangulate_region);
///      (second resort, below) a coarse boundary vertex in a single coarse triangle where the
///      region's angle is above 150 degrees (a node in the middle of a side, at a coarse ear)
///      would be the 180-degree corner of one quad: that triangle is split in three at its
///      centroid;
///   2. each coarse triangle (a, b, c) becomes three quads around its centroid g:
///
///               c                    quads (a, m_ab, g, m_ca), (b, m_bc, g, m_ab),
///              / \                         (c, m_ca, g, m_bc), counter-clockwise;
///          m_ca   m_bc               m_xy is the midpoint of an interior edge, or, on a
///            /  g  \                 coarse boundary edge, EXACTLY the skipped input node
///           /   |   \                between x and y, so the final boundary is the input;
///          a--m_ab---b
///   3. interior nodes are untangled and smoothed (hexmesh/quad_smoothing.h: smart Laplacian,
///      then a max-min compass search where quads stay below the quality floor).
///   If a parity choice yields an invalid coarse boundary, a non-positive quad or a collapsed
///   edge, the opposite parity is tried; then both again with the lone flat corners split.
/// General fallback, where all four tries fail (or a loop has only 4 nodes): the region is
/// triangulated with ALL boundary nodes at ~target_size (kernel::triangulate_region), the
/// triangles are merged into quads by a matching of the dual graph and the unmatched ones
/// joined in pairs along dual paths (hexmesh/quad_recombination.h: first with chords split
/// only where a triangle finds no partner, then with every fixed-node triangle split), and
/// step 3 smooths (twice the iterations, a compass search down to 1e-4 of the edge length:
/// slivers); if a quad stays folded or an edge collapsed, again at 1/2 and 1/4 of target_size.
/// Across the region's narrowest gap (the smallest distance from a boundary node to a boundary
/// edge not at it) the geometry imposes short edges: for the fallback, a made edge is collapsed
/// only if it is below 1/20 of both its quad's longest edge and that gap.
///
/// Output numbering: points[0, n_boundary) are the input nodes, loop by loop in input order,
/// bit for bit; then coarse interior nodes, edge midpoints, centroids (the fallback: the
/// triangulation's interior nodes, then the nodes the recombination adds). Quads are counter-
/// clockwise seen from plane.normal.
///
/// Limitations: boundary spacing much finer than target_size gives small quads near the
/// boundary and a size jump inside (no grading control); the fallback's quads are worse than
/// the splitting's (a cardinality matching, and quads of half size along the joining paths).
#pragma once

#include <vector>

#include "hexmesh/quad_mesh.h"
#include "hexmesh/quad_smoothing.h"
#include "kernel/expected.h"
#include "kernel/surface.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh {

/// Which of the two methods above unstructured_quad uses.
enum class PaveMethod {
  split_then_recombine,  // the triangle splitting, then the recombination where it fails
  split_only,            // for callers with other fallbacks to try before the recombination
  recombine_only,
};

struct UnstructuredQuadOptions {
  PaveMethod method = PaveMethod::split_then_recombine;
  double coarse_factor = 2.0;       // coarse triangle size / target_size
  int triangle_smoothing = 5;       // kernel::TriangulateOptions::smoothing_iterations
  QuadSmoothingOptions smoothing;   // step 3
  double plane_tolerance = 1e-6;    // node distance to the plane / bounding box diagonal
};

/// Pre: target_size > 0; plane.normal != 0.
/// Post: an all-quad conforming mesh of the region (loops[0] outer, the others holes, any
///       orientation) whose boundary nodes are the input nodes; every quad has a positive
///       scaled Jacobian with respect to plane.normal (above 1e-6 at every corner) and, unless
///       it is the single quad of a four-node loop, a shortest edge >= 1/20 of its longest
///       (input boundary edges, which the geometry imposes, left out of the shortest; for the
///       fallback, of min(longest, narrowest gap)); deterministic.
/// Errors (Diagnostic codes): "bad_loop" (no loops, or a loop with < 4 nodes), "odd_loop",
///       "not_planar", the kernel::triangulate_region codes for an invalid region
///       ("self_intersection", "bad_nesting", "duplicate_point"), "odd_region" (a part of a
///       pinched region with an odd number of boundary edges: no all-quad mesh exists);
///       and where the fallback fails too (or with split_only, the splitting's reason alone):
///       "coarse_boundary", "inverted", "collapsed_edge" (a quad's shortest edge that is no
///       input boundary edge below 1/20 of its longest: a scaled Jacobian cannot see it, but
///       the edge is two nearly coincident nodes); the message gives both methods' reasons.
/// Complexity: O(n log n) for the triangulation plus O(iterations * n) smoothing.
/// Source: the split of triangles into three quads is the classic all-quad conversion
///         (e.g. Owen 1998, "A survey of unstructured mesh generation technology");
///         using the skipped boundary nodes as midpoints is our variant so that the boundary is
///         kept exactly; smart Laplacian after Canann, Tristano & Staten 1998.
Expected<QuadMesh> unstructured_quad(const std::vector<std::vector<kernel::Vec3>>& loops,
                                     const kernel::Plane& plane, double target_size,
                                     const UnstructuredQuadOptions& options = {});

}  // namespace vtm::hexmesh
