// SPDX-License-Identifier: AGPL-3.0-or-later
/// The integrated workflow (paper §3.6): decomposition reasoners run in the sequence the user
/// chooses, each on the analysis topology the previous ones left (§3.2); what no reasoner
/// claims stays a residual cell.
#pragma once

#include <string>
#include <vector>

#include "kernel/expected.h"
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

/// §4.4 on a decomposition carried forward (vt/carry_forward.h): the stored plans on the
/// carried topology t, each read again from its cell's alive faces (refresh_plan) with its
/// length measured on the variant. A cell whose points moved (against `before`, the stored
/// topology, beyond the reasoners' tolerance) is checked again as decompose() checks the plans
/// it makes: its ends match, its plan passes plan_check.h, and neither it nor a cell across
/// one of its faces overlaps another; a cell that did not move passed these when it was made.
/// The first plan that fails makes the carried decomposition unusable: the Diagnostic (code
/// "not_carried") names its cell and why, and the caller decomposes the variant afresh.
/// Pre: t = carry_forward(before, design, ...); `stored` the plans made on `before`,
/// `sequence` the reasoners that made them.
/// Post: out.sweeps sorted by cell, one per alive cell of t; out.residual empty; t unchanged.
Expected<Decomposition> continue_decomposition(const kernel::Model& design, const vt::AnalysisTopology& before,
                                               const vt::AnalysisTopology& t, const std::vector<SweepPlan>& stored,
                                               const std::vector<std::string>& sequence);

}  // namespace vtm::reasoners
