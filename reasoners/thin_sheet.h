// SPDX-License-Identifier: AGPL-3.0-or-later
/// The thin-sheet decomposition reasoner (paper §3.6, after Robinson et al. [25]).
///
/// Step 1: face pairs. Two planar faces of one cell form a pair when their outward normals
///         are opposite, the cell's material lies between them (distance d > 0 along the
///         first face's inward normal), and d is small against their overlap R (the
///         intersection of the two faces projected into a common plane, computed with CGAL's
///         2D Boolean operations): d <= max_ratio * sqrt(area(R)).
/// Step 2: imprint. The boundary of R is classified segment by segment: where a side face of
///         the cell runs from one face to the other (or two side faces on one plane are
///         stacked between them) the cell's lateral boundary is there already; every other
///         segment is part of a cutting sheet, along the surface of the face that carries the
///         model's boundary on beyond the slab (the upright leg's inner face at an L corner, a
///         boss's side over a plate). A cut segment that is not on a face's boundary is
///         imprinted on that face: a parasite edge between two boundary points, or a closed
///         chain of parasite edges when the ring lies wholly inside the face (under a boss,
///         under a pocket).
/// Step 3: split. Consecutive cut segments along one surface form one piece of the cutting
///         sheet, bounded by the segment on each face and by a lateral edge at each end: a
///         parasite edge on the side face where the piece meets the model's boundary, an orphan
///         edge where two pieces meet inside the cell; a ring along one surface is a tube with
///         no lateral edge. Pieces that share edges form one sheet, and each sheet splits the
///         cell holding it in two (split_edge, split_face, imprint_loop, split_body; §3.3).
/// Step 4: strategy. The cell R x [0, d] is swept through its thickness: source = its face on
///         the first face, target = its face on the second, walls = the rest.
/// Pairs are taken largest overlap first; a pair whose slab a side face reaches into (a blind
/// pocket's wall) waits until the cells around it are cut; a cell that is itself a sheet
/// (nothing to cut) is claimed whole. All geometry comes through the VT translator (§3.2).
///
/// A pair's face may be an interface whose other cell is claimed already: what is left beside
/// extracted sheets (a box's corner frame) is cut further against them. A cut segment whose
/// neighbour does not contain the sweep direction (a gusset's slanted face meeting a leg) is
/// cut along the plane through it and the pair's normal (the segment projected through the
/// thickness), so that every wall of the new cell contains the sweep direction. Cutting sheets
/// that do not separate a ring-shaped cell on their own are cut together.
///
/// A segment with no face beyond the slab whose face across lies in the pair's own plane (a
/// pocket's floor beside it, a level piece of the layers reasoner) is cut along its projection
/// through the thickness. The overlap's rings get back every vertex of either face that lies
/// on them (the Booleans drop collinear points), so that each segment runs along one edge.
///
/// Limitations (reported in Decomposition::notes, never silent; the cell stays residual): an
/// overlap made of several polygons; an imprint that would join two different loops of a face
/// (a bridge, not a split); a cut segment with no surface to run along (the pair waits for
/// later rounds, and is noted if nothing else can be cut).
#pragma once

#include <string>

#include "kernel/model.h"
#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"

namespace vtm::reasoners {

struct ThinSheetOptions {
  double max_ratio = 0.25;          // thickness / sqrt(overlap area), at most
  double angle_tolerance = 1e-6;    // radians, for "opposite normals"
  bool along_layers = false;        // only pairs normal to the direction their cell is layered along (layers.h)
  /// The pairs an earlier decomposition of the part took, in the order it took them, as the
  /// design faces their faces lie on (each pair with the smaller face id first): taken first,
  /// in that order, before the largest overlap, so that an update keeps the stored cells
  /// where proportions alone changed (paper §4.4: the reasoner re-run reuses the cell's face
  /// pair; a longer leg would otherwise take the L-bracket's corner block from the other).
  std::vector<std::pair<kernel::FaceId, kernel::FaceId>> preferred;
};

/// Pre: t built from `design` (possibly already decomposed by other reasoners).
/// Post: t valid; every new sheet cell has a SweepPlan in `out.sweeps` (appended).
void run_thin_sheet(const kernel::Model& design, vt::AnalysisTopology& t, Decomposition& out,
                    const ThinSheetOptions& options = {});

/// The prism reasoner, for what the thin sheets leave at corners, junctions and rims (the
/// frame of a box's edges, the strip under a rib, a rib's foot in a wall): Steps 1-4 above on
/// the cells still unclaimed, with no thinness test. Two opposite parallel faces of a cell,
/// however far apart, bound a prism (their overlap times their distance); it is cut out of
/// the cell and swept from one face to the other. A face may be an interface with a claimed
/// cell, so each prism is cut against the sheets around it. Run it after `sweepable`, which
/// claims the cells that are prisms whole.
/// The paper's long-slender reasoner (§3.6, after Sun et al. [26]) finds such regions from
/// their long edges and sweeps them along their length; this one sweeps them across, which
/// gives the same conformal hexes with interfaces from the pair's imprints.
void run_prism(const kernel::Model& design, vt::AnalysisTopology& t, Decomposition& out);

/// Steps 1-4 under any options, the plans named after `reasoner` (the layers reasoner's
/// slabs: no thinness test, pairs along the layers only).
void run_pairs(const kernel::Model& design, vt::AnalysisTopology& t, Decomposition& out, const ThinSheetOptions& options,
               const std::string& reasoner);

}  // namespace vtm::reasoners
