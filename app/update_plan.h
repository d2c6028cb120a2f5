// SPDX-License-Identifier: AGPL-3.0-or-later
/// What an update keeps and what it re-meshes (paper §4.1 analysis classification, §4.4,
/// §5.1): the stored decomposition against the variant's, cell by cell.
///
/// The variant is decomposed with the stored reasoner sequence. When that decomposition
/// continues the stored one — the same entities, made by the same VT operations on the same
/// hosts, over a design whose entities keep their places (continues(): geometry aside, the two
/// analysis topologies are equal) — every analysis entity of the variant is the stored entity
/// of the same index, and a cell is kept when its sweep is the stored sweep and none of its
/// vertices, edges or faces moved; every other cell is re-meshed. A decomposition that does not
/// continue the stored one (a feature added or removed, a proportion that flips a reasoner's
/// choice) is not updated here: the caller falls back to a full re-mesh and says why.
///
/// Source: paper §4.1 (analysis entities classified through the VT relation: a cell bounded by
/// a modified entity is modified), §5.1 (the cells whose mesh is kept fix the divisions of
/// every interface they share).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/pipeline.h"
#include "app/stored_run.h"
#include "kernel/model.h"
#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"
#include "vt/cds.h"
#include "vt/carry_forward.h"
#include "vt/design_classification.h"

namespace vtm::app {

/// The distance below which a point of the variant is the stored point: 1e-9 of the model's
/// bounding-box diagonal (an untouched feature comes out of the booleans bit for bit).
double unchanged_tolerance(const kernel::Model& design);

/// Empty when `fresh` continues `stored` (above): equal counts of entities, dead ones
/// included, every entity with the same kind, host, liveness and boundary (edge ends, face
/// loops and cells, body faces), the same VT history, and the design entities of the same
/// kernel index with the same names in `cds` and `design`. Else the first difference, in
/// words.
std::string continuation_gap(const vt::Cds& cds, const vt::AnalysisTopology& stored, const kernel::Model& design,
                             const vt::AnalysisTopology& fresh);

/// §4.2–§4.4: the stored decomposition carried onto the variant instead of decomposing it
/// afresh. The stored VT history is replayed on the variant (vt/carry_forward.h): by index
/// when the variant's design entities are the stored ones, index for index and name for
/// name, else on the entities `design` (vt::design_map of the design classification) maps
/// them to. Then the stored plans
/// are re-checked on it and what the replay left whole decomposed again
/// (reasoners::continue_decomposition). On success p.analysis, p.decomposition and
/// p.decompose_s are set, and `text` is "carried forward", with how many operations were
/// not replayed and cells decomposed again when there were any. Else `text` says why not,
/// and p is left as it was (the caller decomposes the variant afresh).
/// Pre: p built (build_design), not decomposed; `stored` = vt::load_analysis(cds).
struct CarriedDecomposition {
  bool carried = false;
  bool partial = false;  // some operations not replayed, or stored cells decomposed again
  std::string text;
};
CarriedDecomposition carry_decomposition(const vt::Cds& cds, const vt::AnalysisTopology& stored, const vt::DesignMap& design,
                                         Pipeline& p);

/// The variant's analysis entities that are stored entities (§4.1): a cell, face or edge of
/// the variant -> the stored entity it is.
struct Correspondence {
  bool by_index = false;  // the decomposition continues the stored one (every entity is the stored one of its index)
  std::string decomposition;  // "carried forward", or "decomposed afresh: " and why it was not
  std::map<vt::ABodyId, vt::ABodyId> cells;
  std::map<vt::AFaceId, vt::AFaceId> faces;
  std::map<vt::AEdgeId, vt::AEdgeId> edges;
};

/// By index: every alive entity of `fresh` is the stored entity of its index.
/// Pre: continuation_gap(...) is empty.
Correspondence same_indices(const vt::AnalysisTopology& fresh);

/// By geometry, for a decomposition that does not continue the stored one (a feature added or
/// removed): an alive edge of `fresh` is the stored alive edge with the same polyline (either
/// way, every point within tol); a face, the stored face whose edges are its edges' (as many
/// of them); a cell, the stored cell whose faces are its faces'. Entities that moved have no
/// stored counterpart. O((edges + faces + cells) log n) through a grid on edge midpoints.
Correspondence same_geometry(const vt::AnalysisTopology& stored, const vt::AnalysisTopology& fresh, double tol);

/// The thin-sheet pairs of the stored run in the order the reasoner took them (its cells'
/// order), as the variant's design faces their source and target lie on, matched through the
/// design classification; pairs whose faces have no match are left out. For
/// reasoners::ThinSheetOptions::preferred: the variant is decomposed as the stored run was
/// where it can be (paper §4.4: the cell's reasoner re-run on its face pair first).
std::vector<std::pair<kernel::FaceId, kernel::FaceId>> stored_pairs(const vt::Cds& cds, const vt::AnalysisTopology& stored,
                                                                    const vt::DesignMap& design);

/// One cell of the variant and why it is re-meshed ("" when kept).
struct CellFate {
  vt::ABodyId cell;
  std::string remesh_because;
  bool kept() const { return remesh_because.empty(); }
};

/// A cell keeps its mesh when it is a stored cell (`c`), its sweep is the stored sweep of that
/// cell (the same faces through `c`, direction and length) and none of its points moved
/// farther than `tol`. `stored_sweeps` from the CDS (reasoners::load_sweeps).
/// Post: one CellFate per sweep of `decomposition`, in its order.
std::vector<CellFate> cell_fates(const vt::AnalysisTopology& stored, const std::vector<reasoners::SweepPlan>& stored_sweeps,
                                 const vt::AnalysisTopology& fresh, const reasoners::Decomposition& decomposition,
                                 const Correspondence& c, double tol);

/// The reason of a cell that was swept in the stored run and is residual in the variant (its
/// sweep no longer holds and no reasoner claims its superset: Figure 11): an invalid cell.
inline constexpr const char* residual_now = "it was swept and is residual now";

/// The fates of the variant's residual cells (§3.5), appended to `fates` in the order of
/// decomposition.residual: a residual cell keeps its mesh when it is a stored residual cell
/// (`c`) bounded by the stored cell's faces, none of its edges moved farther than `tol`; else
/// it is re-meshed: new, a stored swept cell now residual (residual_now), other faces, or an
/// edge new or moved. (Whether a kept one must be re-meshed with a re-meshed neighbour is the
/// update's plan: app/update_local.cpp.)
void add_residual_fates(const vt::AnalysisTopology& stored, const std::vector<reasoners::SweepPlan>& stored_sweeps,
                        const vt::AnalysisTopology& fresh, const reasoners::Decomposition& decomposition, const Correspondence& c,
                        double tol, std::vector<CellFate>& fates);

/// §4.1, "inferred through ... the meshing constraints": a cell whose geometry is unchanged but
/// whose mesh the variant's own recipe would make otherwise is re-meshed too, so that the
/// update stays close to a fresh mesh of the variant: when its bands there have other heights
/// (a level a removed feature had put through it), or its layers or the divisions round its
/// source differ by more than a tenth (a thinner wall elsewhere asks for more layers through
/// a sheet it shares a band with). The variant's recipe is solved without fixed values at the
/// stored size; if it cannot be, nothing is marked. Pre: `fates` are cell_fates' (sweeps only).
void mark_recipe_drift(const CommandLine& variant, const Pipeline& p, const Correspondence& c, const StoredMesh& sm,
                       std::vector<CellFate>& fates);

/// report.json's update.classification (§4.1): the design's vertices, edges, faces and bodies
/// (original, modified, new, deprecated; faces also split and merged), and the analysis cells: original (kept), modified
/// (re-meshed), invalid (their sweep no longer holds: other faces), new, deprecated (stored
/// cells that are no cell of the variant). `fates` null: the cells are not classified (the
/// variant is meshed afresh).
nlohmann::ordered_json classification_json(const vt::DesignClassification& dc, const std::vector<CellFate>* fates,
                                           const Correspondence* c, std::size_t stored_cells);

}  // namespace vtm::app
