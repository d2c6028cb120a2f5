// SPDX-License-Identifier: AGPL-3.0-or-later
/// Step 3a of the layers reasoner (layers.h): the columns of an imprinted slab.
///
/// After the projection imprint (projection_imprint.h) every bottom face of a slab has a top
/// face with the same outline (its twin, the bottom moved by the slab's height along d). The
/// slab is then cut into one column per twin pair, one column at a time, smallest bottom
/// first: the column's lateral boundary is the slab's walls where the bottom face meets one,
/// and a cutting piece elsewhere — where the bottom face meets another bottom face, a
/// vertical strip from that edge to its twin on the top, planar along a straight edge, on a
/// cylinder about d along an arc. The strips meet in vertical edges: an edge already there,
/// a parasite edge on the wall the strip ends on (split_face), or an orphan edge inside the
/// slab; together they split the slab (split_body, §3.3). Each column is a one-to-one sweep
/// along d from its bottom to its top, every wall containing d. The last twin pair is what
/// remains of the slab.
///
/// A slab with a bottom face that has no twin, an edge that is neither straight nor an arc,
/// or a column whose plan does not hold is left as it was (Refusal, with the reason).
#pragma once

#include <vector>

#include "kernel/model.h"
#include "kernel/vec3.h"
#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"

namespace vtm::reasoners {

/// Pre: `slab` alive, layered along unit d with no level strictly inside its height range.
/// Post: on success t valid, the slab split into columns, one plan each (named `reasoner`)
/// appended to `plans`; on a Refusal t and plans are as they were.
void cut_columns(vt::AnalysisTopology& t, const kernel::Model& design, vt::ABodyId slab, kernel::Vec3 d, double tol,
                 const std::string& reasoner, std::vector<SweepPlan>& plans);

}  // namespace vtm::reasoners
