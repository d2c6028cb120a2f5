// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/update_command.h"

#include <chrono>

#include <fmt/format.h>

#include "app/mesh_command.h"
#include "app/pipeline.h"
#include "app/stored_run.h"
#include "app/update_cds.h"
#include "app/update_local.h"
#include "app/update_plan.h"
#include "io/run_folder.h"
#include "kernel/error.h"
#include "reasoners/strategy_cds.h"
#include "vt/analysis_cds.h"

namespace vtm::app {
namespace {

/// The faces of the decomposition's residual cells, counted per cell: how much of the part
/// is left to pyramids and tets (a swept cell merged into a residual superset adds its walls).
std::size_t residual_faces(const Pipeline& p) {
  std::size_t n = 0;
  for (vt::ABodyId c : p.decomposition.residual) n += p.analysis.body(c).faces.size();
  return n;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ",") + w;
  return out;
}

}  // namespace

void add_update_command(CLI::App& app, CommandLine& cl) {
  auto* update = app.add_subcommand("update", "re-mesh only what a design change touched, in an existing run folder");
  update->add_option("RUN", cl.run, "the run folder to update (written by vtmesh mesh or vtmesh update)")->required();
  update->add_option("MODEL", cl.model, "the model's variant: an OpenSCAD model (.scad) or a CSG tree (.csg)")->required();
  update->add_option("-D", cl.defines, "override a top-level parameter of the model: -D NAME=VALUE")
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);
  update->add_flag("--full", cl.update.full, "mesh the variant afresh (the fallback) instead of re-meshing what changed");
  update->add_flag("--json", cl.json, "print the update's report as one JSON object");
  update->callback([&cl] { cl.command = "update"; });
}

int run_update(const CommandLine& cl) {
  io::RunFolder run(cl.run, mesh_run_files());  // refuses a user's folder before any work
  const StoredRun stored = read_stored_run(cl.run, mesh_run_files());
  if (!cl.update.full && !stored.decks_changed.empty())
    throw InputError(stored.decks_changed + "; vtmesh update splices only into decks as it wrote them: " +
                     "run `vtmesh update --full " + cl.run + " " + cl.model + " ...` to mesh the variant afresh");
  const auto t0 = std::chrono::steady_clock::now();
  // The variant, decomposed as the stored run was: its sequence alone, at its size.
  CommandLine variant = cl;
  variant.reasoners = joined(stored.cds.reasoners);
  variant.size = stored.cds.size;
  Progress progress = Progress::on_terminal(8);
  Pipeline p = build_design(variant, &progress);
  const vt::DesignClassification dc = classify_variant(stored.cds, p);  // §4.1.1-§4.1.4
  const vt::AnalysisTopology before = vt::load_analysis(stored.cds);
  // §4.2-§4.4: the stored decomposition carried onto the variant; where it does not hold, the
  // variant decomposed afresh with the stored pairs first.
  // Either way the thin-sheet reasoner takes the stored run's pairs first (§4.4: a cell's own
  // reasoner re-run on its face pair, Figure 12(d)).
  progress.stage("carrying the decomposition forward");
  const vt::DesignMap design = vt::design_map(stored.cds, dc);  // stored design entity -> the variant's
  p.options.thin_sheet.preferred = stored_pairs(stored.cds, before, design);
  CarriedDecomposition carried =
      cl.update.full ? CarriedDecomposition{false, false, "--full"} : carry_decomposition(stored.cds, before, design, p);
  bool decomposed = carried.carried;
  if (carried.partial || (carried.carried && !p.decomposition.residual.empty())) {
    // A feature added or removed: the carried cells may keep cuts the change made pointless
    // (a removed slot's level through the plate). A fresh decomposition of fewer cells wins.
    // A carried decomposition with residual cells: its supersets of invalid cells may leave
    // more of the part to tets than a fresh decomposition would (a swept column merged with
    // the dome on it, whose cap the layers reasoner would cut off alone). A fresh one with no
    // more residual cells and fewer residual faces wins.
    Pipeline fresh = p;
    decompose_built(fresh, &progress);
    const std::size_t rc = p.decomposition.residual.size(), rf = fresh.decomposition.residual.size();
    if (fresh.decomposition.residual.empty() && rc == 0 && fresh.decomposition.sweeps.size() < p.decomposition.sweeps.size()) {
      carried = {false, false, fmt::format("the carried decomposition has {} cells, a fresh one {}", p.decomposition.sweeps.size(),
                                           fresh.decomposition.sweeps.size())};
      p = std::move(fresh);
    } else if (rc > 0 && rf <= rc && residual_faces(fresh) < residual_faces(p)) {
      carried = {false, false, fmt::format("the carried decomposition leaves {} residual cell(s) of {} faces, a fresh one {} of {}", rc,
                                           residual_faces(p), rf, residual_faces(fresh))};
      p = std::move(fresh);
    }
  }
  if (!decomposed) decompose_built(p, &progress);
  if (cl.update.full) return mesh_afresh(variant, run, stored, p, dc, "--full", progress, t0);
  // The variant of a part with residual cells (pyramids and tets, §3.5) from the stored run's
  // source: with its options, the mesh would be the stored one (its residual fill included).
  if (!p.decomposition.residual.empty() && p.source.source_hash == stored.cds.source_hash)
    return report_no_change(variant, stored, progress);
  // Residual cells are updated locally like swept ones (app/update_local.cpp: a residual cell
  // touching a re-meshed cell is re-meshed with it; the others keep their pyramids and tets).
  // §4.1: the variant's entities that are stored ones: by index when its decomposition
  // continues the stored one, else by geometry (a feature added or removed elsewhere).
  const double tol = unchanged_tolerance(p.model);
  const std::string gap = continuation_gap(stored.cds, before, p.model, p.analysis);
  Correspondence c = gap.empty() ? same_indices(p.analysis) : same_geometry(before, p.analysis, tol);
  c.decomposition = carried.carried ? carried.text : "decomposed afresh: " + carried.text;
  return update_locally(variant, run, stored, before, c, dc, p, progress, t0);
}

}  // namespace vtm::app
