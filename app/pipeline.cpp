// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/pipeline.h"
#include "app/mesh_size.h"

#include <iostream>

#include "kernel/build_model.h"
#include "kernel/error.h"
#include "reasoners/strategy_cds.h"
#include "vt/analysis_cds.h"

namespace vtm::app {
std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

Pipeline decompose_model(const CommandLine& cl, Progress* progress) {
  Pipeline p = build_design(cl, progress);
  decompose_built(p, progress);
  return p;
}

Pipeline build_design(const CommandLine& cl, Progress* progress) {
  if (progress) progress->stage("building the B-rep (OpenSCAD, exact booleans)");
  auto t0 = std::chrono::steady_clock::now();
  std::vector<io::Override> overrides;
  for (const std::string& d : cl.defines) overrides.push_back(io::parse_override(d));
  Pipeline p;
  p.source = io::load_model(cl.model, overrides);
  for (const std::string& w : p.source.warnings) std::cerr << "vtmesh: " << cl.model << ": " << w << "\n";
  p.model = kernel::build_model(p.source.csg_text, cl.model).model;
  check_element_budget(p.model, cl.size, cl.model);  // before anything is sized by it
  p.brep_s = seconds_since(t0);
  if (!cl.reasoners.empty()) {
    p.options.sequence = split_list(cl.reasoners);
    p.options.fallbacks.clear();  // the user's sequence, alone
  }
  return p;
}

void decompose_built(Pipeline& p, Progress* progress) {
  if (progress) progress->stage("decomposing");
  const auto t0 = std::chrono::steady_clock::now();
  p.analysis = vt::AnalysisTopology::from_design(p.model);
  p.decomposition = reasoners::decompose(p.model, p.analysis, p.options);
  p.decompose_s = seconds_since(t0);
}

void solve_recipe(const CommandLine& cl, Pipeline& p, Progress* progress) {
  if (progress) progress->stage("solving the meshing recipe (lp_solve)");
  const auto t0 = std::chrono::steady_clock::now();
  reasoners::RecipeOptions ropt;
  ropt.size = cl.size;
  auto recipe = reasoners::make_recipe(p.model, p.analysis, p.decomposition, ropt);
  if (!recipe) throw InputError(cl.model + ": meshing recipe: " + recipe.error().message);
  p.recipe = std::move(recipe).value();
  p.recipe_s = seconds_since(t0);
}

Pipeline run_pipeline(const CommandLine& cl, Progress* progress) {
  Pipeline p = decompose_model(cl, progress);
  solve_recipe(cl, p, progress);
  return p;
}

vt::Cds pipeline_cds(const Pipeline& p) { return record_pipeline(vt::make_cds(p.model, p.source.source_hash), p); }

vt::Cds record_pipeline(vt::Cds cds, const Pipeline& p) {
  cds.source_hash = p.source.source_hash;
  cds.parameters.clear();
  for (const io::Override& o : p.source.overrides) cds.parameters.push_back({o.name, o.value});
  vt::store_analysis(cds, p.model, p.analysis);
  reasoners::store_strategies(cds, p.decomposition, p.decomposition.sequence);
  std::erase_if(cds.recipe, [](const vt::RecipeRow& r) { return r.key == "divisions"; });
  const vt::AnalysisIds ids(cds);
  for (vt::AEdgeId e : p.analysis.edges())
    if (const int n = p.recipe.edge_divisions[e.value()]; n > 0)
      cds.recipe.push_back({ids(1, e.value()), "divisions", static_cast<std::int64_t>(n)});
  return vt::sorted(std::move(cds));
}

}  // namespace vtm::app
