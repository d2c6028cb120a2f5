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
/// Figure 5(c)) the replay makes every virtual entity again under its stored id.
///
/// The virtual geometry is the stored one, on the variant's hosts (§4.3.1): a parasite vertex
/// is put back at its point, projected onto its host edge; a parasite edge follows its path
/// between its (possibly moved) ends; a cutting piece keeps its surface. Each is checked on the
/// variant: a parasite vertex must still lie on its host edge, a path, ring or cutting piece on
/// a plane must still lie on it, and one on a curved surface must find that surface and its
/// points where they were. Where a check fails the replay stops with the operation, the entity
/// and the reason: the variant's own geometry has moved away from the stored virtual geometry
/// (a cut that followed a face which moved, a hole imprinted at its old size), and the caller
/// decomposes the variant afresh. The strategies of the cells are re-checked by the reasoners
/// (reasoners/decompose.h continue_decomposition).
#pragma once

#include "kernel/expected.h"
#include "kernel/model.h"
#include "vt/analysis_topology.h"

namespace vtm::vt {

/// Pre: stored is a valid analysis topology whose history holds split operations only (its
/// merges, if any, are refused with a Diagnostic); tol > 0 (the distance within which a point
/// lies on a curve or surface).
/// Post, on success: the result is valid, made from from_design(variant) by stored's history;
/// its entities are stored's, id for id, with the same kinds, hosts, boundaries and history,
/// and the variant's geometry. On failure a Diagnostic (code "not_carried") names the first
/// operation that does not replay, its entity, and why; nothing else is changed.
/// Complexity: O(operations x faces) (each split rewrites the loops that use its edge).
Expected<AnalysisTopology> carry_forward(const AnalysisTopology& stored, const kernel::Model& variant, double tol);

}  // namespace vtm::vt
