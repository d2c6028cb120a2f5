// SPDX-License-Identifier: AGPL-3.0-or-later
/// Residual cells, meshed hex-dominant (paper §3.5): a cell that no sweep covers is filled
/// with pyramids and tetrahedra. Every quad the residual shares with a hex cell gets a
/// pyramid whose apex points into the residual, so the hexes stay conformal with it; the rest
/// is filled with tets bounded by the pyramids' side triangles and the residual's own faces.
///
///        apex               1. Pyramids: the apex of hex quad i sits on the quad's normal through
///        /|\  \             its centroid at h = apex_height * (mean edge of the quad); it is
///       / | \  \            accepted when the pyramid is positive (scaled_jacobian > 0), no side
///      /  |  \ /            triangle crosses a boundary face, no boundary node lies in it, and
///     +---+---+  hex quad   no other pyramid overlaps it; else h is halved (at most
///     ///hexes///           max_lowerings times; then an Error names the quad).
///
///   2. The tet region's surface: the pyramids' four side triangles (0,1,apex) (1,2,apex)
///      (2,3,apex) (3,0,apex), each own quad split into two triangles by its shorter diagonal
///      (the diagonal from node 0 on a tie), the own triangles.
///   3. TetGen (hexmesh/tetgen_backend.h) tetrahedralizes it without a Steiner point on it, with
///      the radius-edge bound and the volume bound of a regular tet of edge `size`. Voids
///      (further shells: a cavity inside the residual) are found by orientation, the caller
///      gives no point inside them: a shell (edge-connected triangles) enclosing a negative
///      volume is a void, and TetGen carves it from a point half way along the ray from the
///      centroid of the shell's largest triangle into it. As a check, tets on the back side of
///      a boundary triangle, and every tet reached from them without crossing the boundary,
///      are removed afterwards (none when every hole point fell inside its void).
///
/// Orientation: every boundary face (hex quad, own quad, own triangle) is given with its
/// right-hand normal pointing INTO the residual (for a hex quad: out of its hex; for the faces
/// of a void: away from the void).
///
/// Numbering: boundary nodes keep their ids (no element uses a node that is not a boundary node
/// or a new one); new nodes get ids first_node, first_node + 1, ...: the apexes in hex-quad
/// order, then TetGen's interior points in its order (those a kept tet uses). Elements: the
/// pyramids in hex-quad order from first_element, then the tets; every element gets
/// options.property. Pyramid5 base = the hex quad as given, apex 4; Tet4 with its 0-1-2
/// normal pointing at node 3 (hexmesh/mesh.h), flipped where TetGen gives the other order.
///
/// Pre (ContractError): node ids unique and >= 1; every face id is a node id; no face repeats
///      a node; first_node > every boundary node id; size > 0, radius_edge >= 0 (0: no quality
///      bound), apex_height > 0, all finite.
/// Post: pyramids positive (scaled Jacobian > 0), tets of positive volume; the pyramids and
///      tets together are conformal (every interior triangle in two elements, every own face
///      triangle in one) and fill the residual; deterministic (same input, same output).
/// Errors:
///   "not_closed"   an edge of the boundary (hex quads, own quads, own triangles) is not in
///                  exactly two faces, or twice in the same direction; entities[0] "a-b" (node
///                  ids, a < b), the first such edge in id order
///   "orientation"  the faces enclose a negative volume (given outward instead of inward)
///   "self_intersection"  two boundary triangles (the quads split as for the surface) meet
///                  beyond the nodes they share; entities: their node ids, "a b c" each
///   "pyramid"      a hex quad gets no valid pyramid after max_lowerings halvings of h (the
///                  residual too thin above it, or a neighbouring pyramid in the way);
///                  entities[0] "quad <i>" (index in hex_quads), then its node ids
///   "tetgen", "tetgen_moved"  from hexmesh/tetgen_backend.h (a surface this unit accepted that
///                  TetGen still refuses)
///   "boundary_lost" a boundary triangle is not the face of exactly one tet on its inner side
///                  after TetGen (should not happen with Y); entities: the triangle's node ids
/// Complexity: the self-intersection and pyramid checks query an AABB tree of the boundary triangles and one of the
///      pyramids: O(n log n) for n boundary faces of similar sizes; TetGen's refinement is
///      about linear in the tets it makes; a hole point costs a pass over the surface per void.
/// Limitations: the apex moves along the quad normal only (no smoothing, no sideways move);
///      pyramids are not merged into neighbouring tets; the region's volume bound is uniform.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hexmesh/mesh.h"
#include "kernel/expected.h"

namespace vtm::hexmesh {

struct ResidualBoundary {
  std::vector<Node> nodes;                                // every boundary node, its id and point
  std::vector<std::array<std::uint32_t, 4>> hex_quads;    // quads shared with hex cells (node ids)
  std::vector<std::array<std::uint32_t, 4>> own_quads;    // the residual's own quads (node ids)
  std::vector<std::array<std::uint32_t, 3>> own_triangles;
};

struct ResidualOptions {
  double size = 1;             // target tet edge: volume bound size^3 / (6 sqrt 2)
  double radius_edge = 1.5;    // TetGen's q bound on circumradius / shortest edge
  double apex_height = 0.5;    // first apex height over the quad's mean edge
  int max_lowerings = 4;       // halvings of the apex height before giving up
  std::uint32_t property = 0;  // the mesh collector of every element made
};

struct ResidualNumbering {
  std::uint32_t first_node = 1;     // > every boundary node id
  std::uint32_t first_element = 1;
};

struct ResidualMesh {
  std::vector<Node> new_nodes;      // apexes, then interior nodes, ascending ids
  std::vector<Element> pyramids;    // one per hex quad, in its order
  std::vector<Element> tets;
  std::vector<int> lowerings;       // per hex quad: how often its apex height was halved
  friend bool operator==(const ResidualMesh&, const ResidualMesh&) = default;
};

Expected<ResidualMesh> fill_residual(const ResidualBoundary& boundary, const ResidualOptions& options,
                                     const ResidualNumbering& numbering);

}  // namespace vtm::hexmesh
