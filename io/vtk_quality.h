// SPDX-License-Identifier: AGPL-3.0-or-later
/// Element quality through VTK's Verdict measures (vtkMeshQuality, module FiltersVerdict),
/// for `vtmesh check`. VTK stays inside io/vtk_quality.cpp; this header has plain vectors.
///
/// Measures (VTK 9.1):
///   CHEXA  scaled_jacobian        Verdict hex scaled Jacobian (corners and centre), [-1, 1]
///   CTETRA radius_ratio           R / (3 r): circumradius over 3 x inradius, 1 regular, >= 1
///   CTETRA min_dihedral_angle     smallest dihedral angle in degrees, 70.53 regular
/// VTK 9.1's vtkMeshQuality (the version Debian 12 ships) has no measure for wedges
/// (VTK_WEDGE) or pyramids (VTK_PYRAMID): its header declares triangle, quad, tet and hex
/// measures only (later VTK versions added some). `vtmesh check` reports the corner scaled
/// Jacobian of hexmesh/quality.h for them instead, under "corner_scaled_jacobian".
/// Node order: Nastran's and VTK's hexahedron and tetrahedron agree (hexmesh/mesh.h).
/// Source: Stimpson et al. 2007, The Verdict Geometric Quality Library; VTK 9.1
/// vtkMeshQuality.h. Deviations: none.
#pragma once

#include <string>
#include <vector>

#include "hexmesh/mesh.h"

namespace vtm::io {

struct ElementQuality {
  std::string card;     // "CHEXA", "CTETRA"
  std::string measure;  // "scaled_jacobian", "radius_ratio", "min_dihedral_angle"
  std::vector<double> values;  // one per element of the card whose nodes exist, in mesh order
};

/// The measures above for the hexes and tets of `mesh` (elements using a GRID the mesh lacks
/// are left out), in the order listed; a card without elements gives no entry.
/// Pre: mesh.nodes sorted by id (duplicates allowed: the first is used).
std::vector<ElementQuality> vtk_quality(const hexmesh::Mesh& mesh);

}  // namespace vtm::io
