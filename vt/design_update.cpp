// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vt/design_update.h"

#include <algorithm>

#include "kernel/error.h"

namespace vtm::vt {
namespace {

// Pre of update_design: c was made from this CDS's design and this model's.
void require_classification_fits(const Cds& cds, const Cds& fresh, const DesignClassification& c) {
  std::vector<EntityId> design;
  for (const Entity& e : cds.entities)
    if (e.origin == Origin::Design) design.push_back(e.id);
  std::vector<EntityId> classified;
  for (const StoredEntityClass& s : c.stored) classified.push_back(s.stored);
  VTM_REQUIRE(design == classified, "update_design: the classification lists " + std::to_string(classified.size()) +
                                        " stored entities, not the CDS's " + std::to_string(design.size()) + " design entities");
  VTM_REQUIRE(c.fresh.size() == fresh.entities.size(), "update_design: the classification lists " + std::to_string(c.fresh.size()) +
                                                           " new-design entities, the model has " +
                                                           std::to_string(fresh.entities.size()));
  for (std::size_t i = 0; i < c.fresh.size(); ++i) {
    const FreshEntityClass& f = c.fresh[i];
    const Entity& e = fresh.entities[i];
    VTM_REQUIRE(f.fresh == e.id && f.type == e.type && f.design_index == e.design_index,
                "update_design: new-design entity " + std::to_string(f.fresh.value()) + " of the classification is not the model's " +
                    std::string(to_string(e.type)) + " " + std::to_string(e.design_index));
    VTM_REQUIRE(f.change == DesignChange::New || (f.stored.valid() && has_entity(cds, f.stored) &&
                                                  entity(cds, f.stored).type == f.type),
                "update_design: new-design entity " + std::to_string(f.fresh.value()) + " is matched to stored entity " +
                    std::to_string(f.stored.value()) + ", which is not a design " + std::string(to_string(f.type)) + " of the CDS");
  }
}

}  // namespace

DesignUpdate update_design(Cds& cds, const kernel::Model& model, const DesignClassification& c) {
  cds = sorted(std::move(cds));
  const Cds fresh = make_cds(model, cds.source_hash);
  require_classification_fits(cds, fresh, c);
  DesignUpdate out;
  // Topology first: every new-design entity's id (matched: the stored id; New: a new id).
  std::vector<EntityId> kept;
  for (const FreshEntityClass& f : c.fresh) {
    out.ids.push_back(f.change == DesignChange::New ? issue_entity_id(cds) : f.stored);
    if (f.change == DesignChange::New) out.added.push_back(out.ids.back());
    else kept.push_back(f.stored);
  }
  std::sort(kept.begin(), kept.end());
  const auto id_of = [&](EntityId fresh_id) {
    const auto it = std::lower_bound(fresh.entities.begin(), fresh.entities.end(), fresh_id,
                                     [](const Entity& e, EntityId x) { return e.id < x; });
    VTM_REQUIRE(it != fresh.entities.end() && it->id == fresh_id, "update_design: the model's CDS has no entity " +
                                                                      std::to_string(fresh_id.value()));
    return out.ids[static_cast<std::size_t>(it - fresh.entities.begin())];
  };
  std::vector<TopologyRow> rows = fresh.design_topology;
  for (TopologyRow& r : rows) {
    r.bounded = id_of(r.bounded);
    r.bounding = id_of(r.bounding);
  }
  for (const Entity& e : cds.entities)
    if (!std::binary_search(kept.begin(), kept.end(), e.id)) out.removed.push_back(e.id);
  // Then the attributes: each entity as the new design has it, under its id.
  std::vector<Entity> entities;
  for (std::size_t i = 0; i < fresh.entities.size(); ++i) {
    Entity e = fresh.entities[i];
    e.id = out.ids[i];
    if (auto* g = std::get_if<EdgeGeometry>(&e.geometry)) {
      g->start = id_of(g->start);
      g->end = id_of(g->end);
    }
    entities.push_back(std::move(e));
  }
  cds.entities = std::move(entities);
  cds.design_topology = std::move(rows);
  cds.analysis_topology = cds.design_topology;  // §3.1: a copy of the design, until the caller stores an analysis
  cds.vt_relation.clear();
  cds.recipe.clear();
  cds.collectors.clear();
  cds.bands.clear();
  cds.size = 0;
  cds = sorted(std::move(cds));
  return out;
}

}  // namespace vtm::vt
