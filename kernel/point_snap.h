// SPDX-License-Identifier: AGPL-3.0-or-later
/// Snapping of the primitives' points to one fine grid before the booleans. A primitive's
/// world coordinates are sums and products of the .csg's decimal numbers in doubles, so two
/// faces the model means to coincide can miss each other by an ulp: a wall from y = 34.55
/// of thickness 6.9 ends at 41.449999999999996, the gusset placed beside it starts at 41.45.
/// The exact booleans then keep a gap 7e-15 wide as two boundary faces back to back, which
/// the clean-up's weld (mesh_cleanup.h) closes at the gap's edges but not across its area: the
/// model's surface held the contact twice (a crack) while its analysis topology, and so the
/// mesh, is glued there. On a grid of spacing g every coordinate that differs from another
/// by far less than g lands on the same grid point (unless the two straddle a grid line
/// halfway between points: a chance of about |difference| / g), so such faces meet exactly.
///
/// The grid: g = the power of two nearest below 1e-10 x the diagonal of the primitives'
/// bounding box (a tenth of the weld tolerance; points move by at most g / 2). Coordinates
/// that are multiples of g stay as they are (integers, halves, ... of a model of ordinary
/// size), so most of the corpus's points do not move at all.
#pragma once

#include "kernel/solid_program.h"

namespace vtm::kernel {

/// The grid spacing for points spanning a box of diagonal `diagonal` (> 0): a power of two.
double snap_spacing(double diagonal);

/// Every leaf point rounded to the nearest multiple of snap_spacing(diagonal of all leaves'
/// points). Post: deterministic; a leaf's topology, face names and surfaces are unchanged.
void snap_points(SolidProgram& program);

}  // namespace vtm::kernel
