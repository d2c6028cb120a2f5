// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/strategy_cds.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>

#include "kernel/error.h"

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

std::size_t residual_count(const vt::Cds& cds) {
  return static_cast<std::size_t>(std::count_if(cds.recipe.begin(), cds.recipe.end(), [](const vt::RecipeRow& r) {
    return r.key == "strategy" && r.value == vt::RecipeValue(std::string("residual"));
  }));
}

std::vector<SweepPlan> load_sweeps(const vt::Cds& cds) {
  std::map<vt::EntityId, std::map<std::string, vt::RecipeValue>> rows;
  for (const vt::RecipeRow& r : cds.recipe) rows[r.entity][r.key] = r.value;
  std::vector<SweepPlan> out;
  for (const auto& [cell, keys] : rows) {
    const auto strategy = keys.find("strategy");
    if (strategy == keys.end() || strategy->second != vt::RecipeValue(std::string("sweep"))) continue;
    const std::string where = "the CDS's sweep of cell " + std::to_string(cell.value());
    auto text = [&](const char* key) {
      const auto it = keys.find(key);
      if (it == keys.end() || !std::holds_alternative<std::string>(it->second)) throw InputError(where + ": no '" + key + "'");
      return std::get<std::string>(it->second);
    };
    auto real = [&](const char* key) {
      const auto it = keys.find(key);
      if (it == keys.end() || !std::holds_alternative<double>(it->second)) throw InputError(where + ": no '" + key + "'");
      return std::get<double>(it->second);
    };
    auto index = [&](vt::EntityId id, vt::EntityType type) {
      if (!vt::has_entity(cds, id) || vt::entity(cds, id).type != type || vt::entity(cds, id).analysis_index == vt::kNoIndex)
        throw InputError(where + ": entity " + std::to_string(id.value()) + " is not an analysis " +
                         std::string(vt::to_string(type)));
      return vt::entity(cds, id).analysis_index;
    };
    auto face = [&](const std::string& word) {
      std::uint32_t id = 0;
      const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), id);
      if (ec != std::errc() || end != word.data() + word.size()) throw InputError(where + ": '" + word + "' is not a face id");
      return vt::AFaceId(index(vt::EntityId(id), vt::EntityType::Face));
    };
    SweepPlan s;
    s.cell = vt::ABodyId(index(cell, vt::EntityType::Body));
    s.reasoner = text("reasoner");
    s.source = face(text("source"));
    s.target = face(text("target"));
    std::istringstream walls(text("walls"));
    for (std::string w; walls >> w;) s.walls.push_back(face(w));
    std::sort(s.walls.begin(), s.walls.end());
    s.direction = {real("direction_x"), real("direction_y"), real("direction_z")};
    s.length = real("length");
    out.push_back(std::move(s));
  }
  std::sort(out.begin(), out.end(), [](const SweepPlan& a, const SweepPlan& b) { return a.cell < b.cell; });
  return out;
}

}  // namespace vtm::reasoners
