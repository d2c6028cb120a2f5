// SPDX-License-Identifier: AGPL-3.0-or-later
/// The stored decomposition carried onto a variant of the design (paper §4.2–§4.3).
///
/// A run's analysis topology is its design topology plus the operations of its VT history
/// (vt/analysis_topology.h): each split is recorded with the entities it made, and those
/// entities keep the geometry they were made with (a parasite vertex its point, a parasite
/// edge its polyline, a cutting piece its loops and surface). So the history can be read
/// back as the operator calls that made it and replayed, in order, on the design topology of
/// a variant. Operators number what they make one after the other, so on a variant whose
/// design topology is the stored one entity for entity (a change of dimensions: the paper's
/// Figure 5(c)) the replay makes every virtual entity again under its stored id. When a feature
/// was added or removed, the design classification (§4.1) says which variant entity each
/// stored design entity is (DesignMap), and each operation is replayed on the entities its
/// inputs map to: the ids differ, and CarriedTopology says which is which.
///
/// The virtual geometry is re-projected onto the variant's hosts (§4.3.1; the rules are in
/// carry_forward.cpp, class Replay): a cutting piece that lay on a design face's surface takes
/// that face's surface on the variant; a parasite vertex goes where the planes of the pieces
/// through it cross its edge (two-way), else keeps its point or its place along the edge
/// (one-way); paths and imprinted rings follow the vertices they pass and those across their
/// face from them. Each result is checked on its surface. Where a check fails, or an input of
/// the operation is not on the variant (a deprecated design entity, or what a skipped
/// operation would have made), the operation is skipped, with the reason: the variant's own
/// geometry has moved away from the stored virtual geometry there (a cut that followed a
/// face which moved otherwise, a feature removed). The strategies of the cells are
/// re-checked, and the cells the skipped operations leave whole decomposed again, by the
/// reasoners (reasoners/decompose.h continue_decomposition).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kernel/expected.h"
#include "kernel/model.h"
#include "vt/analysis_topology.h"
#include "vt/cds.h"
#include "vt/design_classification.h"

namespace vtm::vt {

/// Which of the variant's design entities each stored design entity is, by kernel index, per
/// dimension (vertices, edges, faces, bodies); nullopt: it has none (deprecated). All empty:
/// the identity (the variant's design topology is the stored one, entity for entity).
struct DesignMap {
  std::array<std::vector<std::optional<std::uint32_t>>, 4> to;
  bool identity() const {
    return std::all_of(to.begin(), to.end(), [](const auto& v) { return v.empty(); });
  }
};

/// The design classification (§4.1) as a DesignMap: each stored design entity of `cds` that
/// is not deprecated -> the kernel index of the variant entity it is.
DesignMap design_map(const Cds& cds, const DesignClassification& dc);

/// The stored decomposition on the variant: the topology, which stored analysis entity each
/// carried one is, and the operations that were not replayed.
struct CarriedTopology {
  AnalysisTopology topology;
  /// Per dimension (vertex, edge, face, body): stored analysis id -> carried id, for every
  /// stored entity the carried topology has (the variant's design entities it maps to, and
  /// what the replayed operations made).
  std::array<std::map<std::uint32_t, std::uint32_t>, 4> ids;
  /// One line per operation not replayed: its number, kind and host, and why (an input the
  /// variant does not have, or virtual geometry the variant left behind). An operation whose
  /// input was not replayed is not replayed either, so what a skipped split would have made
  /// stays whole: a superset of the stored cells there (§4.4), for the reasoners to decompose
  /// again.
  std::vector<std::string> skipped;
};

/// Pre: stored is a valid analysis topology whose history holds split operations (a merge is
/// skipped); tol > 0 (the distance within which a point lies on a curve or surface); design
/// maps stored design entities to the variant's (identity: the same by index, and then the
/// variant must have as many of each, else a Diagnostic).
/// Post: the carried topology is valid; an operation is replayed on the entities its inputs
/// map to, with its virtual geometry re-projected and checked, or skipped (above). A
/// Diagnostic (code "not_carried") only when the replay cannot go on: an operation made
/// other entities than the stored one, or an operator failed half way.
/// Complexity: O(operations x faces) (each split rewrites the loops that use its edge).
Expected<CarriedTopology> carry_forward(const AnalysisTopology& stored, const kernel::Model& variant, const DesignMap& design,
                                        double tol);

}  // namespace vtm::vt
