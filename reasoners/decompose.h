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
#include "vt/carry_forward.h"

namespace vtm::reasoners {

/// The reasoners known to this build: "thin-sheet", "sweepable", "prism", "layers",
/// "columns" (the layers reasoner with the projection imprint and the column cut of its slabs,
/// layers.h) and "long-slender" (long_slender.h).
std::vector<std::string> available_reasoners();

struct DecomposeOptions {
  std::vector<std::string> sequence = {"thin-sheet", "sweepable", "prism", "layers", "long-slender"};
  /// Run from the start, one after the other, while the best decomposition so far leaves
  /// residual cells; one is kept when it leaves fewer (a part that is 2.5D as a whole
  /// decomposes best in columns first, most thin-walled parts best in sheets first, and the
  /// layers' own prism pairs are the last resort). Empty: none (a sequence the user chose is
  /// run alone).
  std::vector<std::vector<std::string>> fallbacks = {{"columns", "thin-sheet", "sweepable", "prism", "long-slender"},
                                                     {"layers", "thin-sheet", "sweepable", "prism", "long-slender"}};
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
/// carried topology, each on the cell and faces its stored ones were carried to, read again
/// from the cell's alive faces (refresh_plan), with its length measured on the variant. A cell
/// carried point for point keeps its plan as it was checked when made; one that moved is
/// checked again as decompose() checks a new plan (its ends match, plan_check.h). A cell the
/// carry did not make whole, or whose plan fails, is invalid: connected invalid cells are
/// merged into one superset across the virtual faces between them (keeping the imprints of
/// the cells beside them, the paper's Figure 11), and the reasoner sequence decomposes the
/// supersets again (the claimed cells are left as they are). Then every plan is settled as
/// decompose() settles its own (sweep ends matched, new and moved plans checked, overlaps).
/// Notes: the operations the carry skipped, the cells decomposed again and why, and the
/// reasoners' own notes. A cell no reasoner claims stays residual (out.residual, meshed with
/// pyramids and tets as in a fresh decomposition), with a note naming it and the note before
/// it (why its superset was decomposed again).
/// Pre: carried = vt::carry_forward(before, design, ...); `stored` the plans made on `before`.
/// Post: out.sweeps sorted by cell, and out.residual: one of them per alive cell of
/// carried.topology.
Expected<Decomposition> continue_decomposition(const kernel::Model& design, const vt::AnalysisTopology& before,
                                               vt::CarriedTopology& carried, const std::vector<SweepPlan>& stored,
                                               const DecomposeOptions& options);

}  // namespace vtm::reasoners
