// SPDX-License-Identifier: AGPL-3.0-or-later
/// The frozen values of an update in the meshing recipe (paper §5.1): the levels of a kept
/// cell's fixed bands, the check that a cell's planned levels are still those, and the naming
/// of the fixed entities (edges, cells) in a conflict, so that the caller can grow the
/// re-meshed region by them (reasoners/recipe.h, "Update").
/// Entity names: "edge N" for an analysis edge, "cell N" for an analysis body (a cell), the
/// names the recipe gives its edge variables and the prefix of its band variables.
/// Source: paper §5.1 (interface divisions of unmodified cells fixed; a new integer program
/// over the modified region). Deviations: none known.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kernel/expected.h"
#include "vt/analysis_topology.h"
#include "vt/mesh_attributes.h"

namespace vtm::reasoners {

/// The heights of a cell's bands: the first band's `from`, then every band's `to`.
/// Pre: bands non-empty, each band from < to and starting where the one before ends (tol),
/// layers > 0 (ContractError naming the cell otherwise).
std::vector<double> fixed_levels(const std::vector<vt::Band>& bands, double tol);

/// Why a cell's planned levels are not its fixed ones, or nullopt when both have the same
/// heights within tol (one for one). Names the first height present in one list only.
std::optional<std::string> level_mismatch(const std::vector<double>& planned, const std::vector<double>& fixed, double tol);

/// The fixed entities of a recipe's problem, by variable label: "edge 12" -> "edge 12",
/// "cell 3 band 2" -> "cell 3".
class FixedEntities {
 public:
  void add(const std::string& variable_label, const std::string& entity) { of_label_[variable_label] = entity; }
  bool empty() const { return of_label_.empty(); }
  /// d with code "fixed_conflict" and as entities the fixed entities among d.entities (variable
  /// labels), when there are any; else d unchanged. The message gets a first line naming them.
  Diagnostic name_conflict(Diagnostic d) const;

 private:
  std::map<std::string, std::string> of_label_;
};

/// Diagnostic{"fixed_conflict", "meshing recipe: fixed values in conflict (<entities>): <what>", entities}
/// with the entities ordered: edges by id, then cells by id.
Diagnostic fixed_conflict_diagnostic(const std::string& what, const std::set<std::string>& entities);

std::string edge_entity(vt::AEdgeId e);
std::string cell_entity(vt::ABodyId c);

}  // namespace vtm::reasoners
