// SPDX-License-Identifier: AGPL-3.0-or-later
/// The layers reasoner: the many-to-many sweep of a 2.5D cell, decomposed into one-to-one
/// sweeps (paper §3.4's sweepable cells, §3.6's integrated workflow applied to what the
/// thin-sheet and prism reasoners leave).
///
/// A cell is layered along a direction d when every face of it is either a plane normal to d
/// (a "level" face) or a surface that contains d (a plane or cylinder parallel to d: a wall).
/// Most of what the thin sheets leave is: the foot of a rib that a notch or a hole cuts into,
/// a pocket that a hole crosses, a boss standing over a pocket. Such a cell is a stack of
/// slabs, one between each pair of consecutive levels (the heights of its level faces), and
/// within a slab every wall runs from the bottom to the top.
///
/// Step 1: the direction. Among the normals of the cell's planar faces, those it is layered
///         along; the one whose level faces have the largest area (ties: the first face).
/// Step 2: level cuts. For each level strictly inside the cell's height range, lowest first:
///         every edge crossing the level is split there (split_edge); every wall crossing it
///         gets its section as parasite edges (split_face between the section's ends on a
///         planar wall, along the facets at that height on a cylinder, imprint_loop for a ring
///         round a cylinder that no edge crosses); the cutting piece is the cross-section of
///         the cell at that height, bounded by those section edges and by the edges where a
///         level face meets a wall rising beyond it (a pocket's floor and its wall); each
///         connected piece splits the cell holding it (split_body), outer loops
///         counter-clockwise about d, holes clockwise.
/// Step 2d (the "columns" reasoner only, LayersOptions::columns): every level face of a
///         stack of slabs gets the projections of the other levels' edges
///         (projection_imprint.h), so that each bottom face has a top face of its outline.
/// Step 3a (the same): each such slab is cut into one column per bottom face (columns.h).
/// Step 3: the slabs. What is left is a set of cells whose walls each span the cell: the
///         prism reasoner's Steps 1-4 cut each into one-to-one sweeps between a bottom face
///         and a top face (a column under a pocket, the strip beside it).
/// A cell that cannot be cut (a pinched section, a cylinder crossed at a single point) keeps
/// its state, with the reason in Decomposition::notes.
#pragma once

#include <optional>

#include "kernel/model.h"
#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"
#include "vt/translator.h"

namespace vtm::reasoners {

/// The area of `cell`'s level faces along unit d when the cell is layered along d (every
/// other face a wall containing d whose edges run along d or at one height); nullopt if not.
std::optional<double> level_area(const vt::AnalysisTopology& t, const vt::Translator& tr, vt::ABodyId cell, kernel::Vec3 d);

/// Step 1: the direction `cell` is layered along, if any (deterministic: d and -d are one
/// direction, given with its largest component positive).
std::optional<kernel::Vec3> layer_direction(const vt::AnalysisTopology& t, const vt::Translator& tr, vt::ABodyId cell);

/// Step 2e, for a cell that is not layered only because of its caps: faces that are neither
/// level nor wall along d (a dome's sphere, a countersink's cone, a fillet), all above (or
/// all below) one of its level heights z strictly inside its extent, else the height where
/// the caps begin (or end) when that is strictly inside. The direction d (a planar face's
/// normal, the largest level area first) and the z nearest the caps; cut there
/// (Step 2), the cell below is layered and the caps keep a cell of their own, residual unless
/// a reasoner claims it (§3.5: pyramids and tets). nullopt when there is no such level.
std::optional<std::pair<kernel::Vec3, double>> capped_level(const vt::AnalysisTopology& t, const vt::Translator& tr,
                                                            vt::ABodyId cell);

/// Step 2: cuts `cell` at height z along unit d (z = dot(p, d) of the level's points): every
/// edge crossing the level split there, every wall (a face containing d) crossing it cut,
/// and the section's pieces split the cell holding them (split_body). Throws Refusal (t is
/// then partly cut: the caller restores it) when an edge crosses the level at its end, a
/// face that is no wall crosses it, or the pieces do not separate the cell.
void cut_at_level(vt::AnalysisTopology& t, const kernel::Model& design, vt::ABodyId cell, kernel::Vec3 d, double z,
                  double tol);

struct LayersOptions {
  /// Steps 2d and 3a (projection_imprint.h, columns.h) before the prism pairs: the "columns"
  /// reasoner. Off: the slabs go to the prism pairs directly (the "layers" reasoner).
  bool columns = false;
};

/// Pre: t built from `design` (possibly decomposed by other reasoners already; claimed cells
/// are those with a plan in out.sweeps). Post: t valid; new plans appended to out.sweeps.
void run_layers(const kernel::Model& design, vt::AnalysisTopology& t, Decomposition& out, const LayersOptions& options = {});

}  // namespace vtm::reasoners
