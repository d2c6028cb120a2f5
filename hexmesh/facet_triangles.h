// SPDX-License-Identifier: AGPL-3.0-or-later
/// Triangle mesh of a curved face of a residual cell (paper §3.5) on the model's own facets:
/// OpenSCAD gives a curved surface as a polyhedron, so a node on its facets is on the model's
/// surface exactly, and `vtmesh check --ref` measures the mesh against those facets.
///
/// Method:
///   0. the facets inside the boundary are kept (a piece of a design face, which the
///      decomposition split, has only some of the design face's facets): those on the left of
///      a boundary side as the boundary runs, and every facet reached from them without
///      crossing the boundary;
///   1. the facets are grouped into planar pieces: neighbours across a side whose planes agree
///      (a cylinder's strip between two rulings is one piece, however the booleans cut it);
///   2. every side of a piece is given nodes once, for both pieces along it: a side on the
///      face's boundary takes the boundary nodes on it (the analysis edge's nodes), an inner
///      side is divided evenly near target_size;
///   3. a piece's corner on the boundary that is no boundary node (a point the booleans left on
///      a straight run) is dropped from its loop; each piece is triangulated in its plane
///      (hexmesh/triangle_face.h) between the nodes on its sides.
/// Shared sides carry the same nodes on both pieces, so the result is conformal.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hexmesh/triangle_face.h"
#include "kernel/expected.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh {

/// A face as facets: the triangles, counter-clockwise seen from the side the face's normal
/// points to, over `points`.
struct FacetedFace {
  std::vector<kernel::Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> facets;
};

/// An edge of the face's boundary, as the face's loop runs (the face on its left seen from the
/// side the facets face): its polyline (points that are facet corners, bit for bit) and its
/// nodes from its start to its end, on the polyline.
struct BoundaryRun {
  std::vector<kernel::Vec3> polyline;
  std::vector<kernel::Vec3> nodes;
};

/// Pre: target_size > 0, tol > 0 (a length: coplanarity of neighbouring facets, and nodes on
///      their polyline).
/// Post: the triangles tile the facets, each in the plane of its facet, right-hand normal as
///      the facets'; every boundary node is a point of the mesh, bit for bit; every node lies
///      on a facet; deterministic. n_boundary is 0 (boundary nodes are not listed first).
/// Errors (Diagnostic codes): "not_faceted" (a polyline point that is no facet corner, a node
///      off its polyline), "hanging_corner" (a piece's corner on the boundary that is no
///      boundary node, where an inner side ends: it cannot be dropped), "pinched_piece" (a
///      piece whose boundary passes a point twice; also no facet left of the boundary), and
///      hexmesh::triangle_face's.
Expected<TriangleMesh> facet_triangles(const FacetedFace& face, const std::vector<BoundaryRun>& boundary, double target_size,
                                       double tol);

}  // namespace vtm::hexmesh
