// SPDX-License-Identifier: AGPL-3.0-or-later
/// The mesh of a run recorded in its CDS (paper §5: what an update needs to re-mesh some cells
/// against the frozen meshes of the others): a collector per cell of mesh.bdf and per face of
/// interfaces.bdf (property id, element id range, node ids), the bands of every swept cell,
/// the paved faces (recipe key "paved") and the element size.
#pragma once

#include <vector>

#include "hexmesh/cell_mesher.h"
#include "hexmesh/mesh.h"
#include "vt/analysis_cds.h"
#include "vt/cds.h"
#include "vt/mesh_attributes.h"

namespace vtm::app {

/// One collector per property of `mesh`: property p holds the elements of `owners[p - 1]`
/// (analysis dimension `dim`: 3 for cells, 2 for faces), mapped to CDS entities by `ids`.
/// Pre: every element's property is in 1..owners.size() (else ContractError).
std::vector<vt::CollectorRow> collectors_of(const hexmesh::Mesh& mesh, const std::vector<std::uint32_t>& owners, int dim,
                                            const vt::AnalysisIds& ids);

/// Adds the mesh to `cds` (replacing any mesh it held): the cells of `cm.volume`, the faces of
/// `interfaces` (property i + 1 = cm.faces[i], as interfaces.bdf numbers them), the bands,
/// paved faces and size of `a`.
/// Pre: store_analysis has run on cds for the topology that was meshed.
void store_mesh(vt::Cds& cds, const hexmesh::CellMeshes& cm, const hexmesh::Mesh& interfaces,
                const vt::MeshAttributes& a);

}  // namespace vtm::app
