// SPDX-License-Identifier: AGPL-3.0-or-later
/// The meshing recipe reasoner (paper §3.4): turns the sweep strategies of the decomposition
/// into an interval-assignment problem over the analysis edges, solves it with lp_solve
/// (interval_problem.h), and returns a division number for every edge of the claimed cells.
///
/// Constraints, per swept cell (source, target, walls, direction):
///  - Layers. The heights of the walls' vertices along the direction cut the cell into bands;
///    each band has a layer count (a variable). An edge of a wall that climbs from height a to
///    height b has as many divisions as the bands between a and b; a wall with no such edge
///    (a hole's cylinder, a tube between two rings) gets one `across` variable, the sum of the
///    bands it spans, shared by every cell it walls, so neighbouring cells agree. Two cells
///    swept along one axis that share a wall take each other's levels within it, and their
///    bands there get equal layers, so that their layer nodes meet on the wall.
///  - Sweep. Each source edge and its image on the target have equal divisions; so do a
///    source edge and its image on a wall edge across the sweep between source and target
///    (a wall split along the sweep), where the layer is the source's mesh moved.
///  - Mapped walls. On every wall, the edges at its lowest height and those at its highest
///    have equal sums (the bottom and top sides of a mapped face; for a sweep this ties the
///    source's loops to the target's).
///  - Paved sources. A source face (and with it its target) that is not a wall of another
///    cell is meshed with unstructured quads: every loop gets an even sum (§3.4); with the
///    boundary-preserving mesher of hexmesh/unstructured_quad.h each loop must be even, and
///    each loop of a face with holes >= 6 (lower bounds on its free edges; a loop of fixed
///    polygonal edges only gets its facets halved, see Goals). A source that is a four-sided patch is mapped instead (opposite sides equal; meshed by
///    TFI) unless that makes the problem infeasible, in which case it is solved again without.
///  - Goals. Soft goal length / size for every edge and band; a thin sheet's band (its layers
///    through the thickness) has the hard lower bound max(min_layers, round(d / size)); a
///    curved edge (the polygon OpenSCAD faceted it into) is divided exactly at its corners
///    (kernel/polyline.h polyline_corners), so that the mesh's boundary is the
///    model's boundary: k x its facets, one k in {1, 2} for all the curves tied together by
///    equalities, 2 only where a paved loop of such curves alone would be odd (a hole of 23
///    facets) or short of 6 nodes (reasoners/interval_facets.h), so that a ring whole on one
///    side of a wall and cut into arcs on the other gets equal sums.
#pragma once

#include <string>
#include <vector>

#include "kernel/expected.h"
#include "reasoners/interval_problem.h"
#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"

namespace vtm::reasoners {

struct RecipeOptions {
  double size = 0;       // target element size; 0: the model's bounding-box diagonal / 40
  int min_layers = 2;    // layers through a thin sheet, at least
  IntervalOptions intervals;
};

using vt::Band;

struct Recipe {
  double size = 0;
  std::vector<int> edge_divisions;       // indexed by analysis edge id; 0 for edges of no cell
  std::vector<Band> bands;               // by cell, then height
  std::vector<vt::AFaceId> paved;        // faces meshed with unstructured quads, ascending
  std::vector<vt::AFaceId> slit_walls;   // walls of zero area (two coincident edges), ascending
  IntervalProblem problem;               // what was solved (for reports and tests)
  IntervalSolution solution;
  /// The recipe as the meshers read it, with the strategies of the decomposition.
  /// Slit walls are left out: they carry no mesh.
  vt::MeshAttributes attributes(const Decomposition& d) const;
};

/// Pre: d.sweeps refer to alive cells of t. Returns a Diagnostic (naming the constraints) when
/// the divisions cannot satisfy every constraint.
Expected<Recipe> make_recipe(const kernel::Model& design, const vt::AnalysisTopology& t, const Decomposition& d,
                             const RecipeOptions& options = {});

}  // namespace vtm::reasoners
