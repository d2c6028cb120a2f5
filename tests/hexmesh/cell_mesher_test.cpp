// SPDX-License-Identifier: AGPL-3.0-or-later
// hexmesh/cell_mesher.h's numbering: the mesh of a re-mesh meets the frozen nodes of an
// earlier mesh under their ids and coordinates, and numbers everything else from the starts it
// is given; the default numbering is the mesh of before.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "hexmesh/cell_mesher.h"
#include "kernel/build_model.h"
#include "kernel/error.h"
#include "reasoners/decompose.h"
#include "reasoners/recipe.h"
#include "tests/support/vt_fixtures.h"

using namespace vtm;

namespace {

struct Meshed {
  kernel::Model model;
  vt::AnalysisTopology t;
  reasoners::Decomposition d;
  vt::MeshAttributes attributes;
};

Meshed decomposed_bracket() {
  Meshed m;
  m.model = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  m.t = vt::AnalysisTopology::from_design(m.model);
  m.d = reasoners::decompose(m.model, m.t, {});
  m.attributes = reasoners::make_recipe(m.model, m.t, m.d, {}).value().attributes(m.d);
  return m;
}

}  // namespace

TEST_CASE("hexmesh/cell_mesher: frozen nodes keep their ids, the rest is numbered from the given starts", "[hexmesh][unit]") {
  const Meshed m = decomposed_bracket();
  const vt::Translator tr(m.model, m.t);
  const hexmesh::CellMeshes before = hexmesh::mesh_cells(m.t, tr, m.attributes).value();
  REQUIRE(before.faces.size() > 1);
  for (std::size_t i = 0; i < before.volume.nodes.size(); ++i) REQUIRE(before.volume.nodes[i].id == i + 1);
  for (std::size_t i = 0; i < before.volume.elements.size(); ++i) REQUIRE(before.volume.elements[i].id == i + 1);

  // Freeze the nodes of the first face mesh, under ids of another deck (old id + 10000).
  std::set<std::uint32_t> frozen_old;
  for (const auto& q : before.faces[0].second) frozen_old.insert(q.begin(), q.end());
  hexmesh::MeshNumbering numbering;
  for (std::uint32_t id : frozen_old) numbering.frozen.push_back({id + 10000, before.volume.nodes[id - 1].point});
  numbering.first_node = 50000;
  numbering.first_element = 70000;
  const hexmesh::CellMeshes after = hexmesh::mesh_cells(m.t, tr, m.attributes, numbering).value();

  // The same mesh under the new ids: frozen ones mapped, the others in their old order from 50000.
  std::map<std::uint32_t, std::uint32_t> expected;
  std::uint32_t next = 50000;
  for (const hexmesh::Node& n : before.volume.nodes) expected[n.id] = frozen_old.count(n.id) ? n.id + 10000 : next++;
  REQUIRE(after.volume.elements.size() == before.volume.elements.size());
  for (std::size_t i = 0; i < after.volume.elements.size(); ++i) {
    const auto& a = before.volume.elements[i];
    const auto& b = after.volume.elements[i];
    CHECK(b.id == 70000 + i);
    CHECK(b.property == a.property);
    for (int c = 0; c < 8; ++c) CHECK(b.nodes[c] == expected.at(a.nodes[c]));
  }
  REQUIRE(after.volume.nodes.size() == before.volume.nodes.size());
  for (std::size_t i = 0; i < after.volume.nodes.size(); ++i) {
    const hexmesh::Node& n = after.volume.nodes[i];
    if (i > 0) CHECK(after.volume.nodes[i - 1].id < n.id);  // ascending
    const std::uint32_t old = n.id >= 50000 ? 0 : n.id - 10000;
    if (old != 0) CHECK(n.point == before.volume.nodes[old - 1].point);  // a frozen node, exactly where it was
  }
  CHECK(after.faces.size() == before.faces.size());
  for (const auto& q : after.faces[0].second)
    for (std::uint32_t id : q) CHECK(id < 50000);  // the frozen face is made of frozen nodes only

  // The default numbering again: the mesh of before.
  CHECK(hexmesh::mesh_cells(m.t, tr, m.attributes).value().volume == before.volume);
}

TEST_CASE("hexmesh/cell_mesher: a frozen node at or above the first new id is refused", "[hexmesh][unit]") {
  const Meshed m = decomposed_bracket();
  const vt::Translator tr(m.model, m.t);
  hexmesh::MeshNumbering numbering;
  numbering.frozen = {{7, {0, 0, 0}}};
  numbering.first_node = 7;
  CHECK_THROWS_AS(hexmesh::mesh_cells(m.t, tr, m.attributes, numbering), ContractError);
  numbering.first_node = 8;
  numbering.frozen.push_back({6, {1, 0, 0}});  // out of order
  CHECK_THROWS_AS(hexmesh::mesh_cells(m.t, tr, m.attributes, numbering), ContractError);
}
