// SPDX-License-Identifier: AGPL-3.0-or-later
/// The mesh of a run recorded in its CDS (paper §5: what an update needs to re-mesh some cells
/// against the frozen meshes of the others): a collector per cell of mesh.bdf and per face of
/// interfaces.bdf (property id, element id range, node ids), the bands of every swept cell,
/// the paved faces (recipe key "paved") and the element size.
#pragma once

#include <map>
#include <vector>

#include "hexmesh/cell_mesher.h"
#include "hexmesh/mesh.h"
#include "vt/analysis_cds.h"
#include "vt/cds.h"
#include "vt/mesh_attributes.h"

namespace vtm::app {

/// The analysis entity (index) whose elements each property id of a deck holds.
using OwnerOfPid = std::map<std::uint32_t, std::uint32_t>;

/// One collector per property of `owners`: property p holds the elements of analysis entity
/// owners[p] (dimension `dim`: 3 for cells, 2 for faces), mapped to CDS entities by `ids`.
/// Pre: every element's property is a key of `owners` (else ContractError).
std::vector<vt::CollectorRow> collectors_of(const hexmesh::Mesh& mesh, const OwnerOfPid& owners, int dim,
                                            const vt::AnalysisIds& ids);

/// Adds the mesh to `cds` (replacing any mesh it held): the cells of `volume` (mesh.bdf, a
/// property per cell: `cells`), the faces of `interfaces` (interfaces.bdf: `faces`), the
/// bands, paved faces and size of `a`.
/// Pre: store_analysis has run on cds for the topology that was meshed.
void store_mesh(vt::Cds& cds, const hexmesh::Mesh& volume, const OwnerOfPid& cells, const hexmesh::Mesh& interfaces,
                const OwnerOfPid& faces, const vt::MeshAttributes& a);

/// The owners of a fresh mesh (hexmesh::mesh_cells): property i + 1 is cm.cells[i] in
/// mesh.bdf and cm.faces[i] in interfaces.bdf.
OwnerOfPid cell_owners(const hexmesh::CellMeshes& cm);
OwnerOfPid face_owners(const hexmesh::CellMeshes& cm);

}  // namespace vtm::app
