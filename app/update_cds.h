// SPDX-License-Identifier: AGPL-3.0-or-later
/// The CDS of an updated run (paper §4.2: the design topology updated, topology first, then
/// attributes; §4.3: the analysis topology carried forward): ids persist across the update.
#pragma once

#include "app/pipeline.h"
#include "vt/cds.h"
#include "vt/design_classification.h"

namespace vtm::app {

/// The design classification of the variant against the stored run (§4.1.1–§4.1.4).
vt::DesignClassification classify_variant(const vt::Cds& stored, const Pipeline& p);

/// The stored CDS brought up to the variant p (before its mesh is stored):
///  - `by_index` (the variant's decomposition continues the stored one, app/update_plan.h):
///    the design keeps its structure, so every design entity takes the attributes and name of
///    the variant's entity of the same kind and kernel index, and the analysis is stored over
///    the stored one: every entity, design and analysis, keeps its id;
///  - otherwise: vt::update_design (matched design entities keep their ids, new ones get new
///    ids, deprecated ones go) and the variant's analysis stored anew (its virtual entities get
///    new ids);
/// then p's parameters, source hash, strategies and divisions (record_pipeline).
/// Post: check_valid is empty; no id of `stored` names another entity.
vt::Cds updated_cds(const vt::Cds& stored, const Pipeline& p, bool by_index, const vt::DesignClassification& dc);

}  // namespace vtm::app
