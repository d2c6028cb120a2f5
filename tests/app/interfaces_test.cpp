// SPDX-License-Identifier: AGPL-3.0-or-later
// RUN/interfaces.bdf (the face meshes, one PSHELL per face): only the GRIDs its quads use,
// each with the id and the coordinates it has in mesh.bdf, and every face node of the hexes'
// boundary present.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "io/bdf.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

TEST_CASE("app/interfaces: interfaces.bdf holds only the GRIDs its quads use", "[app][unit]") {
  for (const char* name : {"l_bracket", "rib"}) {
    INFO("model " << name);
    test::TempDir dir;
    const fs::path run = dir.path() / "run";
    const auto r = test::run_command("'" + test::vtmesh_binary().string() + "' mesh '" +
                                     (test::models_dir() / (std::string(name) + ".scad")).string() + "' -o '" +
                                     run.string() + "' 2>&1");
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const io::BdfDeck faces = io::read_bdf(run / "interfaces.bdf");
    const io::BdfDeck volume = io::read_bdf(run / "mesh.bdf");
    std::set<std::uint32_t> used;
    for (const auto& e : faces.mesh.elements) {
      CHECK(e.type == hexmesh::ElementType::Quad4);
      for (int c = 0; c < 4; ++c) used.insert(e.nodes[c]);
    }
    REQUIRE_FALSE(used.empty());
    std::set<std::uint32_t> grids;
    for (const auto& n : faces.mesh.nodes) grids.insert(n.id);
    CHECK(grids == used);
    CHECK(faces.mesh.nodes.size() < volume.mesh.nodes.size());  // the interior nodes are not in it
    std::map<std::uint32_t, kernel::Vec3> at;
    for (const auto& n : volume.mesh.nodes) at[n.id] = n.point;
    for (const auto& n : faces.mesh.nodes) {
      REQUIRE(at.count(n.id));
      CHECK(at.at(n.id) == n.point);
    }
  }
}
