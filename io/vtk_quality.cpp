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
#include <cstdint>

namespace vtm::io {
namespace {

using hexmesh::Element;
using hexmesh::ElementType;

// Points by GRID id (the first definition of a duplicated id): a dense table when the ids
// are compact, else a binary search.
class PointIndex {
 public:
  explicit PointIndex(const hexmesh::Mesh& mesh) : nodes_(mesh.nodes) {
    const std::uint64_t max_id = nodes_.empty() ? 0 : nodes_.back().id;
    if (max_id > 8 * std::uint64_t{nodes_.size()} + 1024) return;
    dense_.assign(max_id + 1, kNone);
    for (std::size_t i = nodes_.size(); i-- > 0;) dense_[nodes_[i].id] = static_cast<std::uint32_t>(i);
  }
  const kernel::Vec3* find(std::uint32_t id) const {
    if (!dense_.empty() || nodes_.empty()) {
      const std::uint32_t i = id < dense_.size() ? dense_[id] : kNone;
      return i == kNone ? nullptr : &nodes_[i].point;
    }
    const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), id,
                                     [](const hexmesh::Node& n, std::uint32_t v) { return n.id < v; });
    return it == nodes_.end() || it->id != id ? nullptr : &it->point;
  }

 private:
  static constexpr std::uint32_t kNone = 0xFFFFFFFF;
  const std::vector<hexmesh::Node>& nodes_;
  std::vector<std::uint32_t> dense_;
};

// Loads the element's corners into `cell`; false if a GRID is missing.
bool load(const PointIndex& index, const Element& e, vtkCell* cell) {
  const int n = hexmesh::node_count(e.type);
  for (int k = 0; k < n; ++k) {
    const kernel::Vec3* p = index.find(e.nodes[k]);
    if (!p) return false;
    cell->GetPoints()->SetPoint(k, p->x, p->y, p->z);
  }
  return true;
}

}  // namespace

std::vector<ElementQuality> vtk_quality(const hexmesh::Mesh& mesh) {
  const PointIndex index(mesh);
  vtkNew<vtkHexahedron> hex;
  vtkNew<vtkTetra> tet;
  ElementQuality hex_sj{"CHEXA", "scaled_jacobian", {}};
  ElementQuality tet_rr{"CTETRA", "radius_ratio", {}};
  ElementQuality tet_angle{"CTETRA", "min_dihedral_angle", {}};
  for (const Element& e : mesh.elements) {
    if (e.type == ElementType::Hex8 && load(index, e, hex)) {
      hex_sj.values.push_back(vtkMeshQuality::HexScaledJacobian(hex));
    } else if (e.type == ElementType::Tet4 && load(index, e, tet)) {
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
