// SPDX-License-Identifier: AGPL-3.0-or-later
/// The steps that `vtmesh decompose` and `vtmesh mesh` share: load and build the model,
/// decompose it with the chosen reasoner sequence, solve the meshing recipe; and the CDS that
/// records all of it.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "app/commands.h"
#include "io/openscad.h"
#include "kernel/model.h"
#include "app/progress.h"
#include "reasoners/decompose.h"
#include "reasoners/recipe.h"
#include "vt/analysis_topology.h"
#include "vt/cds.h"

namespace vtm::app {

struct Pipeline {
  io::ModelSource source;
  kernel::Model model;
  vt::AnalysisTopology analysis;
  reasoners::DecomposeOptions options;
  reasoners::Decomposition decomposition;
  reasoners::Recipe recipe;
  double brep_s = 0, decompose_s = 0, recipe_s = 0;
  // vtmesh mesh without --size: the default size when it was too coarse for a face (named in
  // coarse_face) and `recipe` was solved again at the largest size that meshes; 0: it was not.
  double coarse_default = 0;
  std::string coarse_face;
};

/// "thin-sheet,sweepable,prism" -> {"thin-sheet", "sweepable", "prism"}.
std::vector<std::string> split_list(const std::string& s);

/// The first two stages: the B-rep of the model and its decomposition (`recipe` left empty).
/// `progress`, if given, gets a stage() call before each stage.
Pipeline decompose_model(const CommandLine& cl, Progress* progress = nullptr);

/// decompose_model in two steps, so that the caller can set p.options in between (an update
/// hands the thin-sheet reasoner the stored run's pairs): the B-rep, with p.options from
/// --reasoners; then the decomposition with p.options.
Pipeline build_design(const CommandLine& cl, Progress* progress = nullptr);
void decompose_built(Pipeline& p, Progress* progress = nullptr);

/// The third stage: solves `p.recipe` for `p.decomposition`.
/// Throws InputError naming the model for a recipe that cannot be solved (`p` keeps its cells).
void solve_recipe(const CommandLine& cl, Pipeline& p, Progress* progress = nullptr);

/// decompose_model, then solve_recipe.
Pipeline run_pipeline(const CommandLine& cl, Progress* progress = nullptr);

/// The CDS of the run: design and analysis topology, VT relation, strategies, the reasoner
/// sequence, the parameters and every edge's divisions.
vt::Cds pipeline_cds(const Pipeline& p);

/// The same recorded over `cds`, a CDS that holds p's design (make_cds, or a design update
/// of an earlier run's CDS) and either no analysis of its own or the one p.analysis continues:
/// its parameters, source hash, analysis, strategies and divisions are replaced by p's.
vt::Cds record_pipeline(vt::Cds cds, const Pipeline& p);

}  // namespace vtm::app
