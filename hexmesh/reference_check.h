// SPDX-License-Identifier: AGPL-3.0-or-later
/// The reference-surface checks of the mesh checker (hexmesh/mesh_check.h): ref_distance,
/// ref_volume, ref_area, and the reference's own figures. Internal to hexmesh/.
/// The reference volume is |sum of a.(b x c) / 6| over its triangles taken about the mean
/// corner; closedness welds nothing (the caller welds equal coordinates, io::read_stl does).
#pragma once

#include <vector>

#include "hexmesh/mesh_check.h"
#include "hexmesh/mesh_check_tables.h"

namespace vtm::hexmesh::detail {

struct ReferenceTolerances {
  double distance = 0;        // absolute
  double volume = 1e-3;       // relative
  double area = 1e-3;         // relative
};

struct ReferenceCheck {
  std::vector<CheckResult> checks;  // ref_distance, ref_volume, ref_area
  ReferenceFigures figures;
};

ReferenceCheck check_reference(const ReferenceSurface& reference, const std::vector<BoundaryFace>& boundary,
                               const Solids& solids, const NodeTable& nodes, const ReferenceTolerances& tol,
                               double mesh_volume, double mesh_area);

}  // namespace vtm::hexmesh::detail
