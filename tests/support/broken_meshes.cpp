// SPDX-License-Identifier: AGPL-3.0-or-later
#include "tests/support/broken_meshes.h"

#include <algorithm>
#include <array>
#include <vector>

#include "tests/support/mesh_fixtures.h"

namespace vtm::test {

void sort_mesh(hexmesh::Mesh& m) {
  std::stable_sort(m.nodes.begin(), m.nodes.end(), [](const hexmesh::Node& a, const hexmesh::Node& b) { return a.id < b.id; });
  std::stable_sort(m.elements.begin(), m.elements.end(), [](const hexmesh::Element& a, const hexmesh::Element& b) { return a.id < b.id; });
}

// Two blocks side by side along x, the second with its own nodes (ids + 1000) at x + nx:
// the interface at x = nx has duplicated nodes, a crack.
hexmesh::Mesh cracked_blocks(int nx) {
  hexmesh::Mesh a = structured_block(nx, 2, 2);
  hexmesh::Mesh b = structured_block(nx, 2, 2, 1000);
  for (hexmesh::Node& n : b.nodes) n.point.x += nx;
  a.nodes.insert(a.nodes.end(), b.nodes.begin(), b.nodes.end());
  a.elements.insert(a.elements.end(), b.elements.begin(), b.elements.end());
  sort_mesh(a);
  return a;
}

// One unit hex on [0,1]^3 next to a 2x2 block of half hexes on [1,2] x [0,1] x [0,1] (only
// the hex's corners are shared): a 1:4 hanging-node interface.
hexmesh::Mesh hanging_nodes() {
  hexmesh::Mesh big = structured_block(1, 1, 1);
  hexmesh::Mesh small = structured_block(2, 2, 2, 100);
  for (hexmesh::Node& n : small.nodes) n.point = {1 + n.point.x / 2, n.point.y / 2, n.point.z / 2};
  // Merge the small block's nodes on x = 1 that coincide with the big hex's corners.
  auto id_at = [&](kernel::Vec3 p) -> std::uint32_t {
    for (const hexmesh::Node& n : big.nodes)
      if (n.point == p) return n.id;
    return 0;
  };
  std::vector<hexmesh::Node> kept;
  for (const hexmesh::Node& n : small.nodes) {
    const std::uint32_t same = id_at(n.point);
    if (same == 0) kept.push_back(n);
    for (hexmesh::Element& e : small.elements)
      for (auto& v : e.nodes)
        if (v == n.id && same != 0) v = same;
  }
  big.nodes.insert(big.nodes.end(), kept.begin(), kept.end());
  big.elements.insert(big.elements.end(), small.elements.begin(), small.elements.end());
  sort_mesh(big);
  return big;
}

// A 1x1x2 block whose upper hex is split into 6 tets (no pyramid between): a hex quad facing
// two tet triangles.
hexmesh::Mesh hex_against_tets() {
  hexmesh::Mesh m = structured_block(1, 1, 2);
  const hexmesh::Element top = m.elements[1];
  m.elements.pop_back();
  const auto& n = top.nodes;  // 0-3 bottom (the shared quad), 4-7 top
  // Kuhn split of the cube along the diagonal n0-n6, each tet positive.
  const std::array<std::array<int, 4>, 6> tets = {
      {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}}};
  std::uint32_t id = 10;
  for (const auto& t : tets) {
    hexmesh::Element e{id++, hexmesh::ElementType::Tet4, 2, {}};
    for (int k = 0; k < 4; ++k) e.nodes[k] = n[t[k]];
    m.elements.push_back(e);
  }
  return m;
}

hexmesh::Mesh edge_touching_pair() {
  hexmesh::Mesh m = structured_block(2, 2, 1);
  m.elements.erase(m.elements.begin() + 1, m.elements.begin() + 3);
  return m;
}

}  // namespace vtm::test
