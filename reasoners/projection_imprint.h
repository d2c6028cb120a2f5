// SPDX-License-Identifier: AGPL-3.0-or-later
/// Step 2d of the layers reasoner (layers.h): the projection imprint of a stack of slabs.
///
/// After the level cuts every cell of a 2.5D stack is a slab: its bottom faces lie at one
/// level, its top faces at the next, and its walls run from one to the other. A slab is a
/// set of one-to-one sweeps (columns) only where its bottom and its top are split alike, and a
/// column's top is the next slab's bottom, so the splits of every level carry through the
/// whole stack (the many-to-many sweep's imprinting, paper §3.4; Figure 12's cutting of a
/// slab along its neighbour's imprint, done once for all levels).
///
/// Here every level face of the stack gets, as parasite edges, the projections along d of
/// every edge of every level face of the stack, clipped to the face's inside: a path of
/// projected segments from one boundary point of the face to another is imprinted with
/// split_face (its ends split the boundary edges they fall on, split_edge), a projected ring
/// that stays inside the face with imprint_loop. Crossing paths meet at a vertex because the
/// second is clipped to the faces the first made. Afterwards the level faces of the stack
/// are the faces of one planar arrangement, restricted to each level's cross-section: the
/// prism pairs of Step 3 find every bottom face's top face with the same outline and cut the
/// columns without imprinting anything more.
///
/// Faces that bound a cell already claimed by another reasoner keep their state (their
/// cell's plan names them).
#pragma once

#include <vector>

#include "kernel/model.h"
#include "kernel/vec3.h"
#include "vt/analysis_topology.h"

namespace vtm::reasoners {

/// Pre: every cell of `stack` is alive and layered along unit d (layers.h, Step 1) without a
/// level strictly inside its height range; `claimed` lists cells whose faces must not change.
/// Post: t valid; no projected segment of a level edge of the stack runs through the inside
/// of a level face of the stack (within tol), except along a path that cannot be imprinted
/// (a ring touching the face's boundary at one point, a chain that crosses itself or ends
/// inside the face, a split the operators refuse): that one is skipped, and the slabs it
/// crosses keep a bottom face without a twin, which the column cut refuses (columns.h).
/// Every vertex of the stack projected onto a level face's boundary is a vertex there.
/// Returns the number of imprints and vertex splits made.
int imprint_projections(vt::AnalysisTopology& t, const kernel::Model& design, const std::vector<vt::ABodyId>& stack,
                        const std::vector<vt::ABodyId>& claimed, kernel::Vec3 d, double tol);

}  // namespace vtm::reasoners
