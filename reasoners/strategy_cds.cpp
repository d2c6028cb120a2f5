// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/strategy_cds.h"

#include <algorithm>

#include "vt/analysis_cds.h"

namespace vtm::reasoners {

void store_strategies(vt::Cds& cds, const Decomposition& d, const std::vector<std::string>& sequence) {
  cds.reasoners = sequence;
  const std::vector<std::string> keys = {"direction_x", "direction_y", "direction_z", "length", "reasoner",
                                         "source",      "strategy",    "target",      "walls"};
  std::erase_if(cds.recipe, [&](const vt::RecipeRow& r) { return std::find(keys.begin(), keys.end(), r.key) != keys.end(); });
  const vt::AnalysisIds ids(cds);
  auto face = [&](vt::AFaceId f) { return std::to_string(ids(2, f.value()).value()); };
  for (const SweepPlan& s : d.sweeps) {
    const vt::EntityId cell = ids(3, s.cell.value());
    std::string walls;
    for (vt::AFaceId w : s.walls) walls += (walls.empty() ? "" : " ") + face(w);
    cds.recipe.push_back({cell, "strategy", std::string("sweep")});
    cds.recipe.push_back({cell, "reasoner", s.reasoner});
    cds.recipe.push_back({cell, "source", face(s.source)});
    cds.recipe.push_back({cell, "target", face(s.target)});
    cds.recipe.push_back({cell, "walls", walls});
    cds.recipe.push_back({cell, "direction_x", s.direction.x});
    cds.recipe.push_back({cell, "direction_y", s.direction.y});
    cds.recipe.push_back({cell, "direction_z", s.direction.z});
    cds.recipe.push_back({cell, "length", s.length});
  }
  for (vt::ABodyId b : d.residual) cds.recipe.push_back({ids(3, b.value()), "strategy", std::string("residual")});
  cds = vt::sorted(std::move(cds));
}

}  // namespace vtm::reasoners
