// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/update_cds.h"

#include <map>

#include "kernel/error.h"
#include "vt/design_update.h"

namespace vtm::app {
namespace {

/// `cds` with every design entity's name and attributes those of fresh's entity of the same
/// type and design index (edge ends renamed to cds's vertex ids). Pre: the same structure.
void refresh_design(vt::Cds& cds, const vt::Cds& fresh) {
  std::map<std::pair<vt::EntityType, std::uint32_t>, const vt::Entity*> by_index;
  for (const vt::Entity& f : fresh.entities)
    if (f.origin == vt::Origin::Design) by_index[{f.type, f.design_index}] = &f;
  std::map<vt::EntityId, vt::EntityId> id_of;  // fresh id -> cds id
  for (const vt::Entity& e : cds.entities)
    if (e.origin == vt::Origin::Design) {
      const auto it = by_index.find({e.type, e.design_index});
      VTM_REQUIRE(it != by_index.end(), "updated_cds: design " + std::string(vt::to_string(e.type)) + " " +
                                            std::to_string(e.design_index) + " is not in the variant");
      id_of[it->second->id] = e.id;
    }
  for (vt::Entity& e : cds.entities) {
    if (e.origin != vt::Origin::Design) continue;
    const vt::Entity& f = *by_index.at({e.type, e.design_index});
    e.name = f.name;
    e.geometry = f.geometry;
    if (auto* g = std::get_if<vt::EdgeGeometry>(&e.geometry)) g->start = id_of.at(g->start), g->end = id_of.at(g->end);
  }
}

}  // namespace

vt::DesignClassification classify_variant(const vt::Cds& stored, const Pipeline& p) {
  return vt::classify_design(stored, vt::make_cds(p.model, p.source.source_hash));
}

vt::Cds updated_cds(const vt::Cds& stored, const Pipeline& p, bool by_index, const vt::DesignClassification& dc) {
  vt::Cds cds = stored;
  if (by_index) {
    refresh_design(cds, vt::make_cds(p.model, p.source.source_hash));
  } else {
    vt::update_design(cds, p.model, dc);
  }
  cds = record_pipeline(std::move(cds), p);
  const auto violations = vt::check_valid(cds);
  VTM_REQUIRE(violations.empty(), "updated_cds: " + (violations.empty() ? std::string() : violations.front()));
  return cds;
}

}  // namespace vtm::app
