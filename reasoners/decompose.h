// SPDX-License-Identifier: AGPL-3.0-or-later
/// The integrated workflow (paper §3.6): decomposition reasoners run in the sequence the user
/// chooses, each on the analysis topology the previous ones left (§3.2); what no reasoner
/// claims stays a residual cell.
#pragma once

#include <string>
#include <vector>

#include "kernel/model.h"
#include "reasoners/strategy.h"
#include "reasoners/thin_sheet.h"
#include "vt/analysis_topology.h"

namespace vtm::reasoners {

/// The reasoners known to this build, in their default order: "thin-sheet", "sweepable",
/// "prism".
std::vector<std::string> available_reasoners();

struct DecomposeOptions {
  std::vector<std::string> sequence = available_reasoners();
  ThinSheetOptions thin_sheet;
};

/// Runs the sequence on t, then gives every sweep's source and target matching vertices (a
/// vertex of one, moved along the sweep, splits an edge of the other), and drops the plans
/// whose cells are not the prisms they claim (reasoners/cell_sides.h), with a note each. Throws InputError
/// naming an unknown reasoner and listing the known.
/// Post: t valid; out.sweeps sorted by cell; out.residual = alive cells without a plan.
Decomposition decompose(const kernel::Model& design, vt::AnalysisTopology& t, const DecomposeOptions& options = {});

}  // namespace vtm::reasoners
