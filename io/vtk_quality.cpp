// SPDX-License-Identifier: AGPL-3.0-or-later
// The VTK wall for quality: vtkMeshQuality's per-cell Verdict functions on one reusable
// cell per type (no unstructured grid is built).
#include "io/vtk_quality.h"

#include <vtkHexahedron.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkTetra.h>

#include <algorithm>
#include <optional>

namespace vtm::io {
namespace {

using hexmesh::Element;
using hexmesh::ElementType;

// The point of a GRID id, or nullopt (first definition of a duplicated id).
std::optional<kernel::Vec3> point_of(const hexmesh::Mesh& mesh, std::uint32_t id) {
  const auto it = std::lower_bound(mesh.nodes.begin(), mesh.nodes.end(), id,
                                   [](const hexmesh::Node& n, std::uint32_t v) { return n.id < v; });
  if (it == mesh.nodes.end() || it->id != id) return std::nullopt;
  return it->point;
}

// Loads the element's corners into `cell`; false if a GRID is missing.
bool load(const hexmesh::Mesh& mesh, const Element& e, vtkCell* cell) {
  const int n = hexmesh::node_count(e.type);
  for (int k = 0; k < n; ++k) {
    const auto p = point_of(mesh, e.nodes[k]);
    if (!p) return false;
    cell->GetPoints()->SetPoint(k, p->x, p->y, p->z);
  }
  return true;
}

}  // namespace

std::vector<ElementQuality> vtk_quality(const hexmesh::Mesh& mesh) {
  vtkNew<vtkHexahedron> hex;
  vtkNew<vtkTetra> tet;
  ElementQuality hex_sj{"CHEXA", "scaled_jacobian", {}};
  ElementQuality tet_rr{"CTETRA", "radius_ratio", {}};
  ElementQuality tet_angle{"CTETRA", "min_dihedral_angle", {}};
  for (const Element& e : mesh.elements) {
    if (e.type == ElementType::Hex8 && load(mesh, e, hex)) {
      hex_sj.values.push_back(vtkMeshQuality::HexScaledJacobian(hex));
    } else if (e.type == ElementType::Tet4 && load(mesh, e, tet)) {
      tet_rr.values.push_back(vtkMeshQuality::TetRadiusRatio(tet));
      tet_angle.values.push_back(vtkMeshQuality::TetMinAngle(tet));
    }
  }
  std::vector<ElementQuality> out;
  for (ElementQuality* q : {&hex_sj, &tet_rr, &tet_angle})
    if (!q->values.empty()) out.push_back(std::move(*q));
  return out;
}

}  // namespace vtm::io
