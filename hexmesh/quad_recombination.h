// SPDX-License-Identifier: AGPL-3.0-or-later
/// All-quad recombination of a planar triangulation that keeps its boundary edges: the
/// paver's general fallback (hexmesh/unstructured_quad.h) for regions where its triangle
/// splitting on every other boundary node cannot work (narrow bands, combs, C-shapes).
///
/// Method:
///   0. (optional) each interior edge of a triangle with three fixed nodes gets a free node at
///      its midpoint (the triangles with such edges split in 2 to 4);
///   1. pairs of triangles sharing an interior edge are merged into quads by a matching of the
///      dual graph: greedily by the merged quad's scaled Jacobian (best first) over the convex
///      pairs, then grown to a maximum matching (Edmonds' augmenting paths, Boost.Graph) first
///      over the convex pairs, then over every pair that is convex or has a free node (one the
///      smoother can move);
///   2. the triangles left unmatched (an even number in each connected part of a region whose
///      loops have even node counts) are removed two at a time: from the unmatched triangle
///      t0 a breadth-first search over the elements finds the nearest other one t_k at least
///      two steps away, t0 - e_1 - ... - t_k; a node is put on each interior edge the path
///      crosses (its midpoint), so that t0 and t_k have four nodes each (one quad, flat at the
///      new node until smoothed) and each quad e_i on the path six, split into quads:
///
///        crossed edges opposite: 2 quads      crossed edges adjacent: 3 quads around g
///          3-----m'----2                        3-----------2
///          |     |     |                        |     g-----m'
///          0-----m-----1                        0-----m-----1
///
///      No boundary edge is ever crossed, so the boundary stays as it is.
///   3. a free node in only two quads (both its edges shared) is removed, the quads merged.
/// The quads are not smoothed here: the flat corners at the new nodes need the untangling of
/// hexmesh/quad_smoothing.h.
///
/// Limitations: the matching counts pairs, it does not weigh them (a maximum-weight matching,
/// as Blossom-Quad uses, would give better quads); each path of step 2 leaves a quad with a
/// 180-degree corner for the smoother to open, and the quads on the path are about half the
/// size of their neighbours.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/expected.h"
#include "kernel/planar_geometry.h"

namespace vtm::hexmesh {

/// A quad mesh in a plane's 2D coordinates; points[0, n_boundary) never move.
struct PlanarQuadMesh {
  std::vector<kernel::Point2> points;
  std::vector<std::array<std::uint32_t, 4>> quads;  // counter-clockwise
  std::size_t n_boundary = 0;
};

struct RecombineOptions {
  // Step 0: split the interior edges of triangles with three fixed nodes. Without it, such a
  // triangle whose every merge is non-convex at a fixed corner stays unmatched (and may find
  // no partner: "odd_region"); with it, free nodes go into the thinnest parts, where the
  // smoother has least room. unstructured_quad tries both.
  bool split_fixed_triangles = true;
};

/// Pre: triangulation.triangles counter-clockwise and conforming (an edge in one triangle is a
///      boundary edge, else in exactly two with opposite directions), indices < points.size();
///      n_fixed <= points.size().
/// Post: quads tiling the same region, counter-clockwise; points start with
///       triangulation.points unchanged (n_boundary = n_fixed), then the new nodes on crossed
///       edges and the centres g; every edge in one triangle is an edge of one quad;
///       deterministic.
/// Errors: "odd_region" (an unmatched triangle finds no partner: without step 0, possibly
///       because its merges are all non-convex at fixed corners; with it, a connected part of the region, triangles linked through interior
///       edges, has an odd number of triangles, hence an odd number of boundary edges: it has
///       no all-quad mesh with these boundary nodes).
/// Complexity: O(T^2) worst case for the matching (T triangles), O(T) per path of step 2.
/// Source: triangle merging by a perfect matching of the dual graph as in Blossom-Quad
///         (Remacle et al. 2012, "Blossom-Quad: a non-uniform quadrilateral mesh generator
///         using a minimum-cost perfect-matching algorithm", IJNME 89); deviations: a
///         cardinality matching (Edmonds 1965 via Boost.Graph) seeded by a greedy quality
///         order instead of a minimum-cost one, and the unmatched triangles joined by node
///         insertion along dual paths instead of a preceding boundary refinement (the
///         boundary nodes here are imposed).
Expected<PlanarQuadMesh> recombine_triangles(const kernel::Triangulation2& triangulation, std::size_t n_fixed,
                                             const RecombineOptions& options = {});

}  // namespace vtm::hexmesh
