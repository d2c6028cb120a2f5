// SPDX-License-Identifier: AGPL-3.0-or-later
/// The local update of `vtmesh update` (paper §5), for a variant whose decomposition continues
/// the stored one (app/update_plan.h):
///  1. §4.1/§4.4: the cells whose sweep or geometry changed are re-meshed; the others are kept.
///  2. §5.1: the recipe is solved again with the divisions of every edge and the bands of every
///     kept cell fixed; a kept cell named in a conflict joins the re-meshed region, which grows
///     until the recipe is solved (stderr says which cells joined and why).
///  3. §5.3: the re-meshed cells are meshed against the frozen face meshes of the kept cells
///     they touch, read back from interfaces.bdf (quads) and mesh.bdf (the nodes' ids and
///     coordinates as written); new nodes and elements are numbered above the decks' largest.
///  4. §5.4: mesh.bdf and interfaces.bdf are spliced (kept cards byte for byte), the spliced
///     deck is self-checked against the variant's surface, and the rest of the run (mesh.vtu,
///     model.stl, cds.sqlite, report.json, timings.json) is written from it.
/// A step that cannot be done locally (a conflict that names no kept cell, a face the mesher
/// cannot pave with its frozen boundary, a spliced deck that fails its self-check) falls back
/// to meshing the variant afresh, with the reason in report.json.
#pragma once

#include <chrono>

#include "app/commands.h"
#include "app/pipeline.h"
#include "app/progress.h"
#include "app/stored_run.h"
#include "app/update_plan.h"
#include "io/run_folder.h"
#include "vt/analysis_topology.h"
#include "vt/design_classification.h"

namespace vtm::app {

/// `before`: the stored analysis topology; `c`: which of the variant's entities are stored
/// ones (app/update_plan.h: by index when the decomposition continues the stored one, else by
/// geometry). Pre: `run` opened on variant.run, not started; p decomposed, its recipe not
/// solved. Returns the exit code (0); RUN is left as it was on any exception.
/// Property ids: see assign_pids in update_local.cpp (kept collectors keep theirs; re-meshed
/// cells keep theirs when matched by index; everything else is numbered above the largest).
/// `dc`: the design classification of the variant against the stored run (app/update_cds.h).
int update_locally(const CommandLine& variant, io::RunFolder& run, const StoredRun& stored, const vt::AnalysisTopology& before,
                   const Correspondence& c, const vt::DesignClassification& dc, Pipeline& p, Progress& progress,
                   std::chrono::steady_clock::time_point t0);

/// An update with nothing to do: says so (or prints the --json report of no change), touches
/// nothing, returns 0.
int report_no_change(const CommandLine& variant, const StoredRun& stored, Progress& progress);

/// The variant meshed afresh with RUN's files kept in previous/ and `why` in report.json
/// (the fallback of an update, and --full). Pre: p decomposed, its recipe not solved.
/// Its CDS keeps the ids of the design entities `dc` matched (vt::update_design). When a
/// residual cell of p's decomposition cannot be filled and `fresh_decomposition` is false (p's
/// decomposition may be the carried one, with supersets of invalid cells), the variant is
/// decomposed afresh and meshed once more, `why` saying so.
int mesh_afresh(const CommandLine& variant, io::RunFolder& run, const StoredRun& stored, Pipeline& p,
                const vt::DesignClassification& dc, const std::string& why, Progress& progress,
                std::chrono::steady_clock::time_point t0, bool fresh_decomposition = false);

}  // namespace vtm::app
