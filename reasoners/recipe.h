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
///
/// Update (paper §5.1: "a new integer program over the modified region only", with "the
/// divisions of every interface shared with an unmodified cell fixed"). RecipeOptions can
/// freeze what the kept cells of an earlier mesh have:
///  - fixed_divisions: an analysis edge's divisions (hard goals; the bounds widen to admit
///    them, since the mesh exists). A faceted curve fixed at 1 or 2 x its facets locks that
///    multiplier for the curves tied to it (interval_facets.h).
///  - fixed_bands: a cell's bands (from, to, layers) as the kept cell had them. Its levels
///    start from the fixed heights (with its walls' heights) and reach its neighbours through
///    the shared walls as any level does; the bands then come out exactly so. A fixed cell
///    whose levels end up other than the fixed ones (its walls changed, a neighbour's level now
///    falls inside it, its length changed) is a conflict.
/// The fixed classes never reach lp_solve: the reduction (interval_reduction.h) moves them to
/// the right-hand sides, checks and drops the rows left without a free class and splits the
/// rest into components over the free classes only, so the integer programs are those of
/// the modified region (Recipe::solution.stats: free_classes, columns, rows).
/// Conflicts: a Diagnostic{"fixed_conflict"} whose `entities` are the fixed entities
/// involved, "edge N" (analysis edge id) and "cell N" (analysis body id), ascending, read back
/// by fixed_conflict(); the caller grows the re-meshed region by them and tries again. A
/// contradiction within the free region only keeps its own code ("infeasible", ...).
/// Size: the goals read only RecipeOptions::size when it is given (> 0); the bounding box
/// still sets the geometric tolerance (1e-6 x its diagonal) that merges levels.
#pragma once

#include <map>
#include <optional>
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
  std::map<vt::AEdgeId, int> fixed_divisions;             // §5.1: frozen edges (> 0); edges of no cell are ignored
  std::map<vt::ABodyId, std::vector<vt::Band>> fixed_bands;  // §5.1: frozen cells, bands by height
};

using vt::Band;

/// The fixed entities named by a Diagnostic{"fixed_conflict"} of make_recipe.
struct FixedConflict {
  std::vector<vt::AEdgeId> edges;   // ascending
  std::vector<vt::ABodyId> cells;   // ascending
};

/// Reads a fixed_conflict Diagnostic's entities back; nullopt for any other Diagnostic.
std::optional<FixedConflict> fixed_conflict(const Diagnostic& d);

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

/// Pre: d.sweeps refer to alive cells of t; every fixed value > 0; every fixed cell's bands
/// non-empty. Returns a Diagnostic (naming the constraints) when the divisions cannot satisfy
/// every constraint: "fixed_conflict" naming the fixed edges and cells involved (see above;
/// also a fixed cell that is not swept in d), else "infeasible" or "unmappable".
Expected<Recipe> make_recipe(const kernel::Model& design, const vt::AnalysisTopology& t, const Decomposition& d,
                             const RecipeOptions& options = {});

}  // namespace vtm::reasoners
