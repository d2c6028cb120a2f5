// SPDX-License-Identifier: AGPL-3.0-or-later
/// Meshing attributes of analysis cells (architecture: vt owns the types in which the
/// reasoners and the meshers meet): the sweep strategy of a cell (paper §3.2, §3.6) and the
/// meshing recipe (§3.4: edge divisions, layers, paved faces).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "kernel/surface.h"
#include "kernel/vec3.h"
#include "vt/analysis_topology.h"

namespace vtm::vt {

/// One-to-one sweep of a cell from its source face to its target face through its walls.
struct SweepAttributes {
  ABodyId cell;
  AFaceId source, target;
  std::vector<AFaceId> walls;  // ascending
  kernel::Vec3 direction;      // unit, from source to target
  double length = 0;           // distance from source to target along direction
  std::string reasoner;        // "thin-sheet" or "sweepable"
  friend bool operator==(const SweepAttributes&, const SweepAttributes&) = default;
};

/// Whether the sweep is tapered: a wall of it does not contain its direction (a cone about it,
/// a plane slanted to it; reasoners/sweepable.h), so its target is not its source moved but
/// the source's image through the walls (hexmesh::mesh_cells maps it so).
inline bool is_tapered(const AnalysisTopology& t, const SweepAttributes& s) {
  return std::any_of(s.walls.begin(), s.walls.end(),
                     [&](AFaceId w) { return !kernel::contains_direction(t.face(w).surface, s.direction); });
}

/// A band of a swept cell: layers between two heights along its direction.
struct Band {
  ABodyId cell;
  double from = 0, to = 0;  // heights above the source
  int layers = 0;
  friend bool operator==(const Band&, const Band&) = default;
};

/// The meshing recipe of a decomposed model.
struct MeshAttributes {
  std::vector<SweepAttributes> sweeps;
  std::vector<int> edge_divisions;  // indexed by analysis edge id; 0 for edges of no cell
  std::vector<Band> bands;          // by cell, then height
  std::vector<AFaceId> paved;       // faces meshed with unstructured quads, ascending
  double size = 0;                  // target element size
  std::vector<ABodyId> residual;    // cells no reasoner claims, ascending: meshed hex-dominant
                                    // (§3.5: pyramids on the quads they share with hex cells,
                                    // tetrahedra inside)
  friend bool operator==(const MeshAttributes&, const MeshAttributes&) = default;
};

}  // namespace vtm::vt
