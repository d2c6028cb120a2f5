// SPDX-License-Identifier: AGPL-3.0-or-later
/// All-quad recombination of a planar triangulation that keeps its boundary edges: the
/// paver's general fallback (hexmesh/unstructured_quad.h) for regions where its triangle
/// splitting on every other boundary node cannot work (narrow bands, combs, C-shapes).
///
/// Method:
///   1. pairs of triangles sharing an interior edge whose union is a convex quad are merged
///      by a matching of the dual graph: greedily by the merged quad's scaled Jacobian (best
///      first), then grown to a maximum matching by Edmonds' augmenting paths (Boost.Graph);
///   2. the triangles left unmatched (an even number in each connected part of a region whose
///      loops have even node counts) are joined two at a time: from the first one, t0, a
///      breadth-first search over the elements finds the nearest other one t_k at least two
///      steps away, t0 - e_1 - ... - t_k (through quads only); a node is put on each interior
///      edge the path crosses, so that t0 and t_k get four nodes each (one quad) and each quad
///      e_i on the path six, split into quads:
///
///        crossed edges opposite: 2 quads      crossed edges adjacent: 3 quads around g
///          3-----m'----2                        3-----------2
///          |     |     |                        |  \        |
///          |     |     |                        |    g------m'
///          0-----m-----1                        0----m------1
///
///      The node is the edge's midpoint, except next to an end triangle: there it is moved a
///      quarter of the way into the quad beyond, so that the triangle's quad is convex at it.
///      With convex pairs, every quad is then usually positive before any smoothing. No
///      boundary edge is ever crossed, so the boundary stays as it is;
///   0. a triangle can find no partner (its neighbours are unmatched triangles, or none): then
///      the chords (interior edges between two fixed nodes) of the triangles at its nodes get
///      a free node at their midpoints, the triangles with such edges split in 2 to 4, two
///      area-weighted centroid passes move the new nodes, and steps 1-2 start again; after 20
///      such rounds, or with options.split_fixed_triangles from the start, every chord of a
///      triangle with three fixed nodes is split; as the last resort, step 1 also takes the
///      non-convex pairs whose fixed corners (three fixed nodes, which no smoothing moves) are
///      convex, for the smoother to open;
///   3. a free node in only two quads (both its edges shared: one of them would be non-convex
///      whatever the smoothing) is removed, the two quads merged; free points no quad uses are
///      dropped.
/// The quads are not smoothed here (hexmesh/quad_smoothing.h does it).
///
/// Limitations: the matching counts pairs, it does not weigh them (a maximum-weight matching,
/// as Blossom-Quad uses, would give better quads); the quads on a path of step 2 are about
/// half the size of their neighbours, and its end quads have a corner near 180 degrees.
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
  // Step 0 for every chord of a triangle with three fixed nodes from the start, not only
  // near a triangle without a partner: more free nodes (more room for the smoother), but in
  // the thinnest parts too. unstructured_quad tries without, then with.
  bool split_fixed_triangles = false;
};

/// Pre: triangulation.triangles counter-clockwise and conforming (an edge in one triangle is a
///      boundary edge, else in exactly two with opposite directions), indices < points.size();
///      n_fixed <= points.size().
/// Post: quads tiling the same region, counter-clockwise; points start with
///       triangulation.points unchanged (n_boundary = n_fixed), then the new nodes on crossed
///       edges and the centres g; every edge in one triangle is an edge of one quad;
///       deterministic.
/// Errors: "odd_region" (a triangle finds no partner even after every split and with the
///       non-convex pairs: a connected part of the region, triangles linked through interior
///       edges, has an odd number of triangles, hence of boundary edges, and no all-quad mesh
///       with these boundary nodes).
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
