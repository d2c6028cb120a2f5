// SPDX-License-Identifier: AGPL-3.0-or-later
/// The design update of the CDS (paper §4.2): the stored design replaced by the new one while
/// every entity the classification matched keeps its id.
#pragma once

#include <vector>

#include "kernel/model.h"
#include "vt/cds.h"
#include "vt/design_classification.h"

namespace vtm::vt {

/// What update_design did to the ids.
struct DesignUpdate {
  std::vector<EntityId> ids;      // parallel to DesignClassification::fresh: each new-design entity's id now
  std::vector<EntityId> added;    // ids issued to New entities, ascending
  std::vector<EntityId> removed;  // ids no longer in the CDS (Deprecated design entities and every
                                  // Analysis entity), ascending; never given out again
  friend bool operator==(const DesignUpdate&, const DesignUpdate&) = default;
};

/// Replaces the design of `cds` with `model` (§4.2): Deprecated design entities are removed,
/// matched ones (Original, Modified) keep their id and take the new design's name, geometric
/// attributes and design_index (the new kernel id), New ones get issue_entity_id() ids in the
/// order vertices, edges, loops, faces, shells, bodies, each in kernel id order. The design
/// topology becomes the new design's rows on those ids ("topology first, then attributes": the
/// rows are built from the matched and new ids before any attribute is written, so no two
/// entities ever share an attribute). last_id only grows: removed ids are never reused.
///
/// The analysis side: the CDS is left as make_cds leaves a first design, "no analysis of its
/// own yet" (vt/analysis_cds.h): every Analysis entity is removed, analysis_topology is a copy of
/// the new design_topology, each design vertex, edge, face and body has analysis_index =
/// design_index, and vt_relation, recipe, collectors and bands are emptied, size = 0: they
/// belong to the old decomposition and mesh, which the caller reads from the CDS it classified
/// against (ids of matched entities are the same in both) and carries forward (§4.3–§5), e.g.
/// with store_analysis. parameters, reasoners and source_hash are left for the caller to set.
///
/// Pre: `c` is classify_design(cds, make_cds(model, ...)): it lists exactly cds's Design
/// entities and model's entities (else ContractError).
/// Post: check_valid(cds) is empty; classify_design(cds, make_cds(model, ...)) is all Original
/// with every entity matched to itself in kernel order; cds is in canonical order.
/// Complexity: O(n log n) in the entities and rows.
DesignUpdate update_design(Cds& cds, const kernel::Model& model, const DesignClassification& c);

}  // namespace vtm::vt
