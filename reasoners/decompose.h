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

/// The reasoners known to this build: "thin-sheet", "sweepable", "prism", "layers" and
/// "columns" (the layers reasoner with the projection imprint and the column cut of its slabs,
/// layers.h).
std::vector<std::string> available_reasoners();

struct DecomposeOptions {
  std::vector<std::string> sequence = {"thin-sheet", "sweepable", "prism", "layers"};
  /// Run from the start, one after the other, while the best decomposition so far leaves
  /// residual cells; one is kept when it leaves fewer (a part that is 2.5D as a whole
  /// decomposes best in columns first, most thin-walled parts best in sheets first, and the
  /// layers' own prism pairs are the last resort). Empty: none (a sequence the user chose is
  /// run alone).
  std::vector<std::vector<std::string>> fallbacks = {{"columns", "thin-sheet", "sweepable", "prism"},
                                                     {"layers", "thin-sheet", "sweepable", "prism"}};
  ThinSheetOptions thin_sheet;
};

/// Runs the sequence on t (and the fallbacks, see DecomposeOptions), then gives every sweep's
/// source and target matching vertices (a vertex of one, moved along the sweep, splits an
/// edge of the other), and drops the plans a sweep cannot mesh (reasoners/plan_check.h) and
/// the plans whose cells overlap (reasoners/cell_sides.h), with a note each. Throws InputError naming an unknown reasoner and listing the known.
/// Post: t valid; out.sweeps sorted by cell; out.residual = alive cells without a plan;
/// out.sequence = the sequence that made it.
Decomposition decompose(const kernel::Model& design, vt::AnalysisTopology& t, const DecomposeOptions& options = {});

}  // namespace vtm::reasoners
