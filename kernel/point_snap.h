// SPDX-License-Identifier: AGPL-3.0-or-later
/// Unifying near-equal coordinates of the primitives' points before the booleans. A
/// primitive's world coordinates are sums and products of the .csg's decimal numbers in
/// doubles, so two faces the model means to coincide can miss each other by an ulp: a wall
/// from y = 34.55 of thickness 6.9 ends at 41.449999999999996, the gusset placed beside it
/// starts at 41.45. The exact booleans then keep the gap, 7e-15 wide, as two boundary faces
/// back to back, which the clean-up's weld (mesh_cleanup.h) closes at the gap's edges but not
/// across its area: the model's surface held the contact twice (a crack) while its analysis
/// topology, and so the mesh, is glued there.
///
/// Per axis, the distinct values of that coordinate over all leaf points are sorted; values
/// that follow each other within snap_gap (1e-10 of the diagonal of the points' bounding box,
/// a tenth of the weld tolerance) form one cluster, and every value of a cluster becomes the
/// cluster's most frequent value (ties: the smallest). A value with no other within the gap
/// does not move, so a model without such near-contacts is evaluated exactly as before.
///
/// Limitation: axis by axis only: a near-contact between faces that are not perpendicular to
/// an axis (a rotated part) is not closed.
#pragma once

#include "kernel/solid_program.h"

namespace vtm::kernel {

/// The largest difference between two coordinate values made one, for points spanning a box
/// of diagonal `diagonal`: 1e-10 * diagonal.
double snap_gap(double diagonal);

/// Post: every leaf point's coordinates are unified as described above; deterministic (the
/// result depends on the set of points, not on their order); topology, face names and
/// surfaces unchanged.
void snap_points(SolidProgram& program);

}  // namespace vtm::kernel
