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

#include <optional>
#include <string>
#include <vector>

#include "kernel/model.h"
#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"
#include "vt/cds.h"

namespace vtm::app {

/// Empty when `fresh` continues `stored` (above): equal counts of entities, dead ones
/// included, every entity with the same kind, host, liveness and boundary (edge ends, face
/// loops and cells, body faces), the same VT history, and the design entities of the same
/// kernel index with the same names in `cds` and `design`. Else the first difference, in
/// words.
std::string continuation_gap(const vt::Cds& cds, const vt::AnalysisTopology& stored, const kernel::Model& design,
                             const vt::AnalysisTopology& fresh);

/// One cell of the variant and why it is re-meshed ("" when kept).
struct CellFate {
  vt::ABodyId cell;
  std::string remesh_because;
  bool kept() const { return remesh_because.empty(); }
};

/// Pre: continuation_gap(...) is empty. `stored_sweeps` from the CDS (reasoners::load_sweeps),
/// `fresh` the variant's decomposition. `tol`: the distance below which a point has not moved.
/// Post: one CellFate per sweep of `fresh`, in its order.
std::vector<CellFate> cell_fates(const vt::AnalysisTopology& stored, const std::vector<reasoners::SweepPlan>& stored_sweeps,
                                 const vt::AnalysisTopology& fresh, const reasoners::Decomposition& decomposition, double tol);

}  // namespace vtm::app
