// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/mesh_cds.h"

#include <algorithm>
#include <map>

#include "kernel/error.h"
#include "vt/analysis_cds.h"

namespace vtm::app {

std::vector<vt::CollectorRow> collectors_of(const hexmesh::Mesh& mesh, const OwnerOfPid& owners, int dim,
                                            const vt::AnalysisIds& ids) {
  std::vector<vt::CollectorRow> rows;
  std::map<std::uint32_t, std::size_t> row_of;  // property id -> its row
  for (const auto& [pid, owner] : owners) {
    row_of[pid] = rows.size();
    rows.push_back({ids(dim, owner), pid, 0, 0, 0, {}});
  }
  std::uint32_t max_node = 0;
  for (const hexmesh::Node& n : mesh.nodes) max_node = std::max(max_node, n.id);
  std::vector<std::uint32_t> listed_in(max_node + 1, 0);  // node -> the last property it was listed in
  for (const hexmesh::Element& e : mesh.elements) {
    const auto row = row_of.find(e.property);
    VTM_REQUIRE(row != row_of.end(),
                "collectors_of: element " + std::to_string(e.id) + " has property " + std::to_string(e.property));
    vt::CollectorRow& r = rows[row->second];
    r.first_element = r.element_count == 0 ? e.id : std::min(r.first_element, e.id);
    r.last_element = std::max(r.last_element, e.id);
    ++r.element_count;
    for (int k = 0; k < hexmesh::node_count(e.type); ++k) {
      const std::uint32_t n = e.nodes[static_cast<std::size_t>(k)];
      VTM_REQUIRE(n <= max_node, "collectors_of: element " + std::to_string(e.id) + " uses missing node " + std::to_string(n));
      if (listed_in[n] != e.property) r.nodes.push_back(n);  // elements of one cell come together: few repeats
      listed_in[n] = e.property;
    }
  }
  for (vt::CollectorRow& r : rows) {
    std::sort(r.nodes.begin(), r.nodes.end());
    r.nodes.erase(std::unique(r.nodes.begin(), r.nodes.end()), r.nodes.end());
  }
  return rows;
}

OwnerOfPid cell_owners(const hexmesh::CellMeshes& cm) {
  OwnerOfPid out;
  for (std::size_t i = 0; i < cm.cells.size(); ++i) out[static_cast<std::uint32_t>(i + 1)] = cm.cells[i].value();
  return out;
}

OwnerOfPid face_owners(const hexmesh::CellMeshes& cm) {
  OwnerOfPid out;
  for (std::size_t i = 0; i < cm.faces.size(); ++i) out[static_cast<std::uint32_t>(i + 1)] = cm.faces[i].first.value();
  return out;
}

void store_mesh(vt::Cds& cds, const hexmesh::Mesh& volume, const OwnerOfPid& cells, const hexmesh::Mesh& interfaces,
                const OwnerOfPid& faces, const vt::MeshAttributes& a) {
  const vt::AnalysisIds ids(cds);
  cds.collectors = collectors_of(volume, cells, 3, ids);
  const auto face_rows = collectors_of(interfaces, faces, 2, ids);
  cds.collectors.insert(cds.collectors.end(), face_rows.begin(), face_rows.end());
  cds.bands.clear();
  std::map<vt::ABodyId, std::uint32_t> position;
  for (const vt::Band& b : a.bands)
    cds.bands.push_back({ids(3, b.cell.value()), position[b.cell]++, b.from, b.to, b.layers});
  std::erase_if(cds.recipe, [](const vt::RecipeRow& r) { return r.key == "paved"; });
  for (vt::AFaceId f : a.paved) cds.recipe.push_back({ids(2, f.value()), "paved", std::int64_t{1}});
  cds.size = a.size;
  cds = vt::sorted(std::move(cds));
}

}  // namespace vtm::app
