// SPDX-License-Identifier: AGPL-3.0-or-later
/// The analysis topology and its VT relation in the CDS (paper §3.1, §3.3): what a run
/// persists so that a later design change can be traced through the decomposition (§4).
///
/// Entity ids (persistent, vt/cds.h "Identity"): an analysis entity is found by its
/// analysis_index. One that is still its design entity (kind Original) is the design entity;
/// every virtual entity (parasite, subset, superset, orphan), dead ones included so that the
/// history can name them, is an entity of origin Analysis. Storing a topology again keeps every
/// id the CDS already holds and gives each entity the topology added since a new id
/// (issue_entity_id: vertices first, then edges, faces and bodies, each in analysis index order).
/// A virtual entity's stable key is the operation and host that made it (its first vt_relation
/// row); a topology that changed the key of a stored entity does not continue the CDS.
/// Loops and shells of the analysis topology are entities too: a face whose loops are the
/// design loops keeps them; otherwise its loops are entities of kind Subset, and each body has
/// one shell; such a loop or shell keeps its id from store to store while it is the same
/// (face or body, position).
/// Shell rows keep the design's orientation convention: +1 where the face's surface normal
/// points out of the body.
#pragma once

#include <array>
#include <vector>

#include "kernel/model.h"
#include "vt/analysis_topology.h"
#include "vt/cds.h"

namespace vtm::vt {

/// Analysis entity (dim, index) -> CDS entity id (dim 0..3: vertex, edge, face, body), read
/// from the entities' analysis indices. Build it once and look up many: O(1) per lookup.
class AnalysisIds {
 public:
  /// Throws InputError if the analysis indices of a type have a gap.
  explicit AnalysisIds(const Cds& cds);
  explicit AnalysisIds(std::array<std::vector<EntityId>, 4> ids) : ids_(std::move(ids)) {}
  /// Pre: 0 <= dim < 4 and index < count(dim) (else ContractError).
  EntityId operator()(int dim, std::uint32_t index) const;
  std::size_t count(int dim) const;

 private:
  std::array<std::vector<EntityId>, 4> ids_;
};

/// Replaces cds.analysis_topology and cds.vt_relation with those of `t`, and the attributes of
/// the CDS's virtual entities with t's; t's new entities get new ids.
/// Pre: cds holds the design `design` (make_cds, or an update of it) and either no analysis of
/// its own yet or the one `t` continues (t was loaded from cds or built on it since), else
/// ContractError.
/// Post: check_valid(cds) is empty; load_analysis(cds) == t; no id the CDS held changed.
void store_analysis(Cds& cds, const kernel::Model& design, const AnalysisTopology& t);

/// Rebuilds the analysis topology (dead entities and history included) from the CDS.
/// Throws InputError if the CDS's analysis relations do not describe a valid topology.
AnalysisTopology load_analysis(const Cds& cds);

}  // namespace vtm::vt
