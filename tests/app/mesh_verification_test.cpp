// SPDX-License-Identifier: AGPL-3.0-or-later
// The self-check of vtmesh mesh (app/mesh_verification.h) on meshes built in code: a sound
// block passes; a cracked one fails with its checks, counts, cells and plane named.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include "app/mesh_verification.h"
#include "kernel/error.h"
#include "tests/support/broken_meshes.h"
#include "tests/support/mesh_fixtures.h"

using namespace vtm;

namespace {

hexmesh::ReferenceSurface surface_of(const hexmesh::Mesh& m) {
  test::Surface s = test::boundary_surface(m);
  return {std::move(s.points), std::move(s.triangles)};
}

/// A mesh as the mesher hands it over: PID p is analysis cell cells[p - 1].
hexmesh::CellMeshes cell_meshes(hexmesh::Mesh m, std::vector<vt::ABodyId> cells) {
  hexmesh::CellMeshes cm;
  cm.volume = std::move(m);
  cm.cells = std::move(cells);
  return cm;
}

}  // namespace

TEST_CASE("app/mesh_verification: a sound block passes with no message", "[app][unit]") {
  const hexmesh::Mesh block = test::structured_block(4, 2, 2);
  const app::MeshVerdict v =
      app::verify_mesh(cell_meshes(block, {vt::ABodyId(3), vt::ABodyId(5), vt::ABodyId(8), vt::ABodyId(9)}), surface_of(block));
  CHECK(v.valid());
  CHECK(v.message.empty());
  CHECK(v.check.reference.has_value());
  CHECK(v.check.checks.size() == 15);  // every check of vtmesh check --ref
  CHECK(app::verdict_json(v).at("valid") == true);
}

TEST_CASE("app/mesh_verification: a crack is caught and named by cell, plane and face", "[app][unit]") {
  // Two 2 x 2 x 2 blocks side by side, the second with its own nodes at x = 2; PID = 1 + the
  // slab: the first block's second slab (PID 2, cell 6) meets the second block's first slab
  // (PID 1, cell 4) at x = 2 without sharing nodes. The reference is the sound box.
  hexmesh::CellMeshes cm = cell_meshes(test::cracked_blocks(2), {vt::ABodyId(4), vt::ABodyId(6)});
  // One face mesh: the first block's quad at x = 2, y, z in [0, 1] (node ids 1 + i + 3 (j + 3 k)).
  cm.faces.push_back({vt::AFaceId(7), {{3, 6, 15, 12}}});
  const app::MeshVerdict v = app::verify_mesh(cm, surface_of(test::structured_block(4, 2, 2)),
                                              [](vt::AFaceId f) { return fmt::format("wall [{}]", f.value()); });
  INFO(v.message);
  REQUIRE_FALSE(v.valid());
  CHECK(v.check.check("coincident_nodes").failures == 9);
  CHECK(v.check.check("coincident_boundary_faces").failures == 8);
  CHECK(v.check.check("ref_distance").failures == 8);
  CHECK(v.check.check("element_validity").ok());
  CHECK_THAT(v.message, Catch::Contains("coincident_nodes (9)") && Catch::Contains("coincident_boundary_faces (8)") &&
                            Catch::Contains("ref_distance (8)"));
  CHECK_THAT(v.message, Catch::Contains("cells 6 and 4 meet in the plane x=2 at (2, 0.5, 0.5) without sharing nodes"));
  CHECK_THAT(v.message, Catch::Contains("(face wall [7])"));
  CHECK_THAT(v.message, Catch::Contains("a boundary face of cell 6 off the model's surface"));
  CHECK_THAT(v.message, Catch::Contains("cells 6 and 4: two distinct nodes at (2, 0, 0) (a crack)"));
  const auto j = app::verdict_json(v);
  CHECK(j.at("valid") == false);
  CHECK(j.at("checks").at("coincident_boundary_faces").at("failures") == 8);
  CHECK(j.at("message") == v.message);
}

TEST_CASE("app/mesh_verification: an inverted hex is named by its cell", "[app][unit]") {
  hexmesh::Mesh block = test::structured_block(2, 1, 1);
  const hexmesh::Mesh sound = block;
  std::swap(block.elements[1].nodes[0], block.elements[1].nodes[4]);  // hex 2 (PID 2) folded
  std::swap(block.elements[1].nodes[1], block.elements[1].nodes[5]);
  std::swap(block.elements[1].nodes[2], block.elements[1].nodes[6]);
  std::swap(block.elements[1].nodes[3], block.elements[1].nodes[7]);
  const app::MeshVerdict v = app::verify_mesh(cell_meshes(block, {vt::ABodyId(1), vt::ABodyId(12)}), surface_of(sound));
  INFO(v.message);
  REQUIRE_FALSE(v.valid());
  CHECK(v.check.check("element_validity").failures == 1);
  CHECK_THAT(v.message, Catch::Contains("an inverted or degenerate hex of cell 12 at (1.5, 0.5, 0.5)"));
}

TEST_CASE("app/mesh_verification: a property without a cell is a broken contract", "[app][unit]") {
  CHECK_THROWS_AS(app::verify_mesh(cell_meshes(test::structured_block(2, 1, 1), {vt::ABodyId(1)}), {}), ContractError);
}
