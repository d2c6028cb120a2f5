// SPDX-License-Identifier: AGPL-3.0-or-later
/// Meshing a decomposed model (paper §3.5): edges first (by arc length; an edge climbing a
/// sweep at the cell's layer heights, an edge on a source or target with the nodes of its
/// twin across the sweep, an edge of a wall across the sweep between them with the source's
/// nodes moved there), then every wall and interface face (mapped quads by transfinite
/// interpolation; a hole's side as rows between its rings), then the source faces (TFI for a
/// four-sided patch with equal opposite sides whose TFI has positive quads, else unstructured
/// quads keeping their boundary nodes (the triangle splitting at 1, 0.7 and 0.5 times the
/// size), rows for a ring, quads around one node for a small loop, and last the paver's
/// recombination of a triangulation with every boundary node; a face at the other end of a sweep from a meshed one is a copy of it only where the
/// copy meets every node of its edges, else meshed on its own and the sweep blends between
/// the two), then hexes by hexmesh::sweep (one-to-one, by translation) from each
/// source to its target, layer by layer over the cell's bands; the layer nodes meet the wall
/// meshes' nodes in the registry. Interfaces are meshed once and
/// shared, so neighbouring cells are conformal by construction; every node lives in one
/// registry that merges points closer than 1e-9 of the model's size (the same node reached
/// from two faces).
///
/// Residual cells (no sweep, §3.5), last: the quads they share with hex cells get pyramids,
/// their other faces are triangulated (hexmesh/triangle_face.h), and TetGen fills the rest
/// (hexmesh/residual_fill.h); their elements are Pyramid5 and Tet4, their collectors after the
/// sweeps'. A selection may name residual cells (the re-mesh of an update): their faces shared
/// with frozen faces take pyramids on the frozen quads, those shared with re-meshed hex cells
/// are meshed first, as in the whole model. Limitation: a face between a selected residual cell
/// and a residual cell not selected cannot be frozen (its triangles are in no deck): the caller
/// selects neighbouring residual cells together.
#pragma once

#include <vector>

#include "hexmesh/mesh.h"
#include "kernel/expected.h"
#include "vt/mesh_attributes.h"
#include "vt/translator.h"

namespace vtm::hexmesh {

struct CellMeshes {
  Mesh volume;                                  // CHEXA, CPYRAM, CTETRA; property = index in cells + 1
  std::vector<vt::ABodyId> cells;               // the analysis cell of each property: the cells meshed
  std::vector<std::pair<vt::AFaceId, std::vector<std::array<std::uint32_t, 4>>>> faces;  // face quads (node ids)
  std::vector<double> scaled_jacobian;          // per volume element
  double residual_s = 0;                        // wall time filling residual cells (pyramids, TetGen)
};

/// The face mesh of a cell that is not re-meshed (the paper §5.3: an interface's nodes read
/// back from the mesh files and frozen), its quads over the ids of MeshNumbering::frozen.
struct FrozenFace {
  vt::AFaceId face;
  std::vector<std::array<std::uint32_t, 4>> quads;
};

/// What mesh_cells meshes (the re-mesh of an update, the paper §5.3).
///   cells   the cells to mesh, each the cell of one sweep of the attributes or one of its
///           residual cells; empty: every one
///   frozen  face meshes kept as they are: the interfaces with the cells that are not re-meshed
/// The default (everything, nothing frozen) is the mesh of the whole model.
struct MeshSelection {
  std::vector<vt::ABodyId> cells;
  std::vector<FrozenFace> frozen;
};

/// Pre: every sweep has a band of at least one layer; the divisions fit the topology (the
///      recipe's constraints hold), else ContractError (a bug upstream or here).
/// Post: every hex positive (hexmesh::sweep checks each); deterministic.
/// Errors: "unpaved" when every quad mesher fails on a source face with the boundary nodes
///      it was given (the recombination fails only where a quad stays folded or an edge
///      collapsed at every size it tries, or on a region with no all-quad mesh); entities[0]
///      is the analysis face id.
///      Every other failure (a folded sweep, a wall that is not four-sided along the sweep)
///      throws ContractError.
/// Numbering (§5.3, the re-mesh of an update):
///   frozen         nodes of an earlier mesh the new one must meet under their ids (the
///                  interfaces shared with cells that are not re-meshed), ascending ids; a
///                  node the meshers reach at a frozen node's position (within the registry's
///                  tolerance) is that node, with its id and its coordinates exactly
///   first_node     the id of the first new node; the others follow in registration order
///   first_element  the id of the first element
/// Pre: frozen ids strictly ascending, every one below first_node, no two frozen nodes within
///      the tolerance of each other (else ContractError).
/// Post: the nodes are those the elements use, ascending ids; the default numbering gives
///      nodes 1..n and elements 1..m, as before numbering existed.
struct MeshNumbering {
  std::vector<Node> frozen;
  std::uint32_t first_node = 1;
  std::uint32_t first_element = 1;
};
/// Selection (§5.3): the edges are planned over every sweep and band of `a` (climbing edges,
/// twins, split images), so that an edge shared with a cell that is not re-meshed gets the
/// nodes it had. A frozen face is used as is, and every edge of it takes the frozen nodes on it
/// (hexmesh/frozen_face.h), in order along it, so that a re-meshed neighbour meets them even
/// where the planning would put its nodes elsewhere (the planning itself is not changed: a
/// twin of a frozen edge keeps its planned nodes, and a sweep whose ends then differ is
/// morphed between them). Then only the walls, sources and targets of the selected cells
/// that are not frozen are meshed (a frozen source or target counts as meshed: it is copied
/// or morphed from, never meshed again), and only the selected cells are swept.
///   CellMeshes::cells   the selected cells in the order of a.sweeps, then the selected
///                       residual cells in the order of a.residual (its size: the cells
///                       meshed); a cell's elements have property = its index there + 1, which
///                       the caller maps to its own collectors
///   CellMeshes::faces   the faces meshed now (never a frozen one), ascending face id
/// Pre: every selected cell is the cell of a sweep of `a` or one of a.residual, none twice; a frozen face is a face
///      of t, none twice, its quads' ids are ids of numbering.frozen; every edge of a frozen
///      face carries its divisions + 1 frozen nodes, from its start to its end (else
///      ContractError naming the face and the edge: the caller's recipe must keep them).
/// Complexity: the planning runs over every sweep (cheap next to meshing); faces and hexes
///      only for the selected cells.
Expected<CellMeshes> mesh_cells(const vt::AnalysisTopology& t, const vt::Translator& tr, const vt::MeshAttributes& a,
                                const MeshNumbering& numbering = {}, const MeshSelection& selection = {});

/// The heights above s's source at which mesh_cells puts the layer nodes of s's cell: each of
/// its bands in `a` divided evenly, the first at 0 and the last at s.length (empty when `a`
/// has no band of the cell). An update asks it before meshing whether a frozen wall meets the
/// layers of a re-meshed cell.
std::vector<double> layer_heights(const vt::MeshAttributes& a, const vt::SweepAttributes& s);
/// The height of p above s's source along s.direction, measured from the start of the first
/// edge of the source's outer loop (the reference of layer_heights). Pre: s.source alive.
double sweep_height(const vt::AnalysisTopology& t, const vt::SweepAttributes& s, kernel::Vec3 p);

}  // namespace vtm::hexmesh
