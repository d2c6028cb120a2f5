// SPDX-License-Identifier: AGPL-3.0-or-later
/// The long-slender reasoner (paper §3.6): a long, thin region of a cell — a rod, a bar, a
/// strut between two blocks — is swept along its own axis, between caps made of virtual
/// edges, even where its ends meet the rest of the part obliquely.
///
///        block            rod (cylinder, axis a)              block
///     +--------+ - - - - - - - - - - - - - - - - - - - - +--------+
///     |        |\ end |          swept along a          | end\|        |
///     |        | \ piece                                 piece\ |       |
///     +--------+  \ - cap h1 - - - - - - - - - - - cap h2 - \  +--------+
///
/// Step 1: the axis. For each direction a of a cylinder face of an unclaimed cell (ascending
///         face id, one per direction), the walls are the faces that contain a (cylinders
///         about a, planes parallel to it), the ends everything else.
/// Step 2: the slender run. The heights along a that no end reaches form gaps; the longest
///         gap [g0, g1] must be at least kMinSlenderness times the cell's width across a (its
///         extent perpendicular to a): the walls alone bound the cell there.
/// Step 3: the caps. The cell is cut at g0 + offset and g1 - offset (layers.h cut_at_level:
///         the walls get the section as virtual edges, each section is a parasite face
///         splitting the cell), offset = kCapOffset times the width but at most a quarter of
///         the gap, so that the cap stays off the oblique end and the hexes beside it are not
///         skewed; a gap that reaches an end of the cell that is one plane normal to a needs
///         no cut there.
/// Step 4: the middle cell is claimed by the sweepable reasoner (a translation along a); the
///         end pieces are left to the reasoners after this one, or residual (§3.5).
/// Every split is a VT operator (split_edge, split_face, imprint_loop, split_body), so the
/// design-change update carries it forward like any other.
/// Limitations: straight axes only (a curved bar is not followed); one slender run per cell
/// per round (the rounds repeat on the pieces).
#pragma once

#include "kernel/model.h"
#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"

namespace vtm::reasoners {

/// The smallest ratio of a slender run's length to its width.
inline constexpr double kMinSlenderness = 3.0;
/// The caps' offset from the ends, in widths.
inline constexpr double kCapOffset = 0.1;

/// Pre: t built from `design` (possibly decomposed by other reasoners already; claimed cells
/// are those with a plan in out.sweeps). Post: t valid; new plans appended to out.sweeps; a
/// cut that fails leaves the cell as it was, with the reason in out.notes.
void run_long_slender(const kernel::Model& design, vt::AnalysisTopology& t, Decomposition& out);

}  // namespace vtm::reasoners
