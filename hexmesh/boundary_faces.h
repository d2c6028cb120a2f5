// SPDX-License-Identifier: AGPL-3.0-or-later
/// Face matching of the mesh checker (hexmesh/mesh_check.h): every face of every solid,
/// keyed by its sorted node rows, grouped by a counting sort on the smallest row and a small
/// sort inside each group (no map per face, O(faces) memory); then the checks on the faces
/// used once. Internal to hexmesh/.
///
/// Winding of a face: seen from its smallest node, whether the next node is smaller than
/// the previous one. A face and its reverse always differ; two solids on opposite sides of
/// a face traverse it in opposite directions.
#pragma once

#include <vector>

#include "hexmesh/mesh_check.h"
#include "hexmesh/mesh_check_tables.h"

namespace vtm::hexmesh::detail {

struct FaceMatch {
  CheckResult multiplicity{"face_multiplicity", 0, "", {}};
  CheckResult orientation{"face_orientation", 0, "", {}};
  std::vector<BoundaryFace> boundary;  // by sorted node rows
};

/// Groups the faces of `solids`. Complexity: O(faces + nodes).
FaceMatch match_faces(const Solids& solids, const NodeTable& nodes);

/// boundary_manifold: every edge of the boundary faces in exactly two of them, traversed in
/// opposite directions.
CheckResult boundary_manifold(const std::vector<BoundaryFace>& boundary, const Solids& solids, const NodeTable& nodes);

/// quad_tri_conformity: boundary quads one of whose four corner triangles is a boundary
/// triangle.
CheckResult quad_tri_conformity(const std::vector<BoundaryFace>& boundary, const Solids& solids,
                                const NodeTable& nodes);

}  // namespace vtm::hexmesh::detail
