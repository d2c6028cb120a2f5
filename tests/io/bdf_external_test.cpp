// SPDX-License-Identifier: AGPL-3.0-or-later
// Decks written by write_bdf as other readers see them: `vtmesh check` (through its lenient
// reader and the mesh checker), meshio 5 and Gmsh 4.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "io/bdf.h"
#include "io/stl.h"
#include "tests/support/external_tools.h"
#include "tests/support/mesh_fixtures.h"
#include "tests/support/test_paths.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;
using hexmesh::Mesh;
using test::shell_quoted;

fs::path write_deck(const fs::path& dir, const std::string& name, const Mesh& mesh) {
  const fs::path deck = dir / name;
  write_bdf(deck, mesh, test::properties_for(mesh));
  return deck;
}

fs::path write_surface(const fs::path& dir, const std::string& name, const Mesh& mesh) {
  const test::Surface s = test::boundary_surface(mesh);
  write_stl(dir / name, s.points, s.triangles);
  return dir / name;
}

nlohmann::ordered_json check_json(const fs::path& dir, const std::string& args, int expected_exit) {
  const test::CheckReport r = test::vtmesh_check(dir, args);
  INFO(r.output);
  REQUIRE(r.exit_code == expected_exit);
  return r.json;
}

// Counts by type as each reader names them.
const std::map<std::string, long> kZooMeshio = {{"hexahedron", 2}, {"pyramid", 1},
                                                {"quad", 14},      {"tetra", 10},
                                                {"triangle", 12},  {"wedge", 1}};
// Gmsh element types: 5 hex, 6 prism, 7 pyramid, 4 tet, 3 quad, 2 triangle.
const std::map<std::string, long> kZooGmsh = {{"5", 2}, {"6", 1}, {"7", 1},
                                              {"4", 10}, {"3", 14}, {"2", 12}};

}  // namespace

TEST_CASE("io/bdf_external: vtmesh check passes the block against its STL", "[io][unit]") {
  test::TempDir dir("vtm-bdf-ext");
  const Mesh block = test::structured_block(3, 2, 2);
  const fs::path deck = write_deck(dir.path(), "block.bdf", block);
  const fs::path stl = write_surface(dir.path(), "block.stl", block);
  const auto j = check_json(dir.path(), shell_quoted(deck) + " --ref " + shell_quoted(stl), 0);
  CHECK(j["valid"] == true);
  CHECK(j["checks"]["ref_volume"]["ok"] == true);
  CHECK(j["checks"]["ref_area"]["ok"] == true);
  CHECK(j["checks"]["ref_distance"]["ok"] == true);
  CHECK(j["elements"]["CHEXA"] == 12);
}

TEST_CASE("io/bdf_external: vtmesh check fails a block with one inverted hex", "[io][unit]") {
  test::TempDir dir("vtm-bdf-ext");
  Mesh block = test::structured_block(3, 2, 2);
  auto& n = block.elements[4].nodes;  // mirror: top face first
  std::rotate(n.begin(), n.begin() + 4, n.end());
  const fs::path deck = write_deck(dir.path(), "inverted.bdf", block);
  const auto j = check_json(dir.path(), shell_quoted(deck), 1);
  CHECK(j["valid"] == false);
  CHECK(j["checks"]["element_validity"]["ok"] == false);
  CHECK(j["checks"]["element_validity"]["failures"] == 1);
}

TEST_CASE("io/bdf_external: vtmesh check, meshio and Gmsh read every element type", "[io][slow]") {
  test::TempDir dir("vtm-bdf-ext");
  const Mesh zoo = test::element_zoo();
  const fs::path deck = write_deck(dir.path(), "zoo.bdf", zoo);
  const fs::path stl = write_surface(dir.path(), "zoo.stl", zoo);
  const auto j = check_json(dir.path(), shell_quoted(deck) + " --ref " + shell_quoted(stl), 0);
  CHECK(j["valid"] == true);
  auto meshio = test::meshio_cell_counts(dir.path(), deck);
  CHECK(meshio["points"] == static_cast<long>(zoo.nodes.size()));
  meshio.erase("points");
  CHECK(meshio == kZooMeshio);
  REQUIRE(test::has_gmsh());
  auto gmsh = test::gmsh_counts(dir.path(), deck);
  CHECK(gmsh["exit_code"] == 0);
  CHECK(gmsh["errors"] == 0);
  CHECK(gmsh["nodes"] == static_cast<long>(zoo.nodes.size()));
  CHECK(gmsh["elements"] == static_cast<long>(zoo.elements.size()));
  for (const auto& [type, count] : kZooGmsh) {
    INFO("gmsh type " << type);
    CHECK(gmsh[type] == count);
  }
}

TEST_CASE("io/bdf_external: 8-digit ids read the same in vtmesh check, meshio and Gmsh", "[io][slow]") {
  test::TempDir dir("vtm-bdf-ext");
  Mesh block = test::structured_block(3, 2, 2, 99'999'950);  // ids up to 99,999,986
  for (auto& e : block.elements) e.property += 99'999'996;      // PIDs up to 99,999,999
  const fs::path deck = write_deck(dir.path(), "big.bdf", block);
  CHECK(read_bdf(deck).mesh == block);
  const fs::path stl = write_surface(dir.path(), "big.stl", block);
  const auto j = check_json(dir.path(), shell_quoted(deck) + " --ref " + shell_quoted(stl), 0);
  CHECK(j["valid"] == true);
  CHECK(j["properties"].contains("99999999"));  // a per-PID table entry
  // meshio: ids, PIDs and connectivity, compared in Python against what the mesh says.
  std::string expected = "ids = {";
  for (const auto& n : block.nodes) expected += std::to_string(n.id) + ",";
  expected += "}\nelements = [";
  for (const auto& e : block.elements) {
    expected += "(" + std::to_string(e.id) + "," + std::to_string(e.property) + ",[";
    for (int i = 0; i < 8; ++i) expected += std::to_string(e.nodes[i]) + ",";
    expected += "]),";
  }
  expected += "]\n";
  const test::CommandResult r = test::run_python(
      dir.path(), "import meshio\n" + expected + "m = meshio.read(" + shell_quoted(deck) + ")\n" +
                      "assert set(int(i) for i in m.points_id) == ids, 'node ids'\n"
                      "got = [(int(e), int(p), [int(m.points_id[k]) for k in c]) for e, p, c in\n"
                      "       zip(m.cells_id[0], m.cell_data['nastran:ref'][0], m.cells[0].data)]\n"
                      "assert sorted(got) == sorted(elements), got[:2]\nprint('ok')\n");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  auto gmsh = test::gmsh_counts(dir.path(), deck);
  CHECK(gmsh["exit_code"] == 0);
  CHECK(gmsh["errors"] == 0);
  CHECK(gmsh["5"] == 12);
  CHECK(gmsh["min_tag"] == 99'999'951);
  CHECK(gmsh["max_tag"] == 99'999'962);
}

TEST_CASE("io/bdf_external: meshio reads GRID* coordinates as read_bdf does", "[io][slow]") {
  test::TempDir dir("vtm-bdf-ext");
  // A cube of side 1/3 at (0.1 + 0.2, 123456.789012345, 1e-20): every coordinate needs
  // GRID*, some are rounded to 16 characters.
  Mesh block = test::structured_block(1, 1, 1);
  for (auto& n : block.nodes) n.point = n.point / 3.0 + kernel::Vec3{0.1 + 0.2, 123456.789012345, 1e-20};
  const fs::path deck = write_deck(dir.path(), "large.bdf", block);
  const BdfDeck back = read_bdf(deck);
  std::string expected = "expected = [";
  char buf[64];
  for (const auto& n : back.mesh.nodes)
    for (double c : {n.point.x, n.point.y, n.point.z}) {
      std::snprintf(buf, sizeof buf, "%a,", c);  // exact, as float.fromhex reads it
      expected += std::string("float.fromhex('") + std::string(buf, std::strlen(buf) - 1) + "'),";
    }
  expected += "]\n";
  const test::CommandResult r = test::run_python(
      dir.path(), "import meshio\n" + expected + "m = meshio.read(" + shell_quoted(deck) + ")\n" +
                      "got = [float(v) for p in m.points for v in p]\n"
                      "assert got == expected, list(zip(got, expected))\nprint('ok')\n");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(test::read_bytes(deck).find("\nGRID ") == std::string::npos);
  CHECK(test::vtmesh_check(dir.path(), shell_quoted(deck)).exit_code == 0);
}

}  // namespace vtm::io
