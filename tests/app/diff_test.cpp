// SPDX-License-Identifier: AGPL-3.0-or-later
// vtmesh diff as a user runs it: the summary table, the JSON figures, exit codes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "io/bdf.h"
#include "tests/support/mesh_fixtures.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string vtmesh(const std::string& args) { return "'" + test::vtmesh_binary().string() + "' " + args; }
std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

fs::path write_deck(const fs::path& file, const hexmesh::Mesh& mesh) {
  io::write_bdf(file, mesh, test::properties_for(mesh));
  return file;
}

}  // namespace

TEST_CASE("app/diff: a re-meshed collector is reported, the others untouched", "[app][unit]") {
  test::TempDir dir;
  const hexmesh::Mesh old_mesh = test::structured_block(2, 1, 1);  // PIDs 1 and 2
  hexmesh::Mesh new_mesh = old_mesh;
  new_mesh.elements[1].id = 10;  // hex 2 (PID 2) renumbered: removed + added
  new_mesh.nodes.back().point.z += 0.5;  // GRID 12, a corner of hex 2: moved
  const fs::path a = write_deck(dir.path() / "old.bdf", old_mesh);
  const fs::path b = write_deck(dir.path() / "new.bdf", new_mesh);
  const fs::path json = dir.path() / "diff.json";
  const auto r = test::run_command(vtmesh("diff " + quoted(a) + " " + quoted(b) + " --json " + quoted(json)));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("kept 11, moved 1") != std::string::npos);
  CHECK(r.output.find("1 of 2 property ids untouched") != std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(test::read_bytes(json));
  CHECK(j.at("nodes").at("moved") == 1);
  CHECK(j.at("nodes").at("moved_examples") == nlohmann::json::array({12}));
  CHECK(j.at("elements").at("kept") == 1);
  CHECK(j.at("elements").at("removed") == 1);
  CHECK(j.at("elements").at("added") == 1);
  CHECK(j.at("properties").at("1").at("untouched") == true);
  CHECK(j.at("properties").at("2").at("untouched") == false);
  CHECK(j.at("properties").at("2").at("nodes").at("moved") == 1);
  CHECK(j.at("untouched_properties") == nlohmann::json::array({1}));
  CHECK(j.at("changed_properties") == nlohmann::json::array({2}));

  SECTION("the same decks give the same bytes") {
    const fs::path json2 = dir.path() / "diff2.json";
    REQUIRE(test::run_command(vtmesh("diff " + quoted(a) + " " + quoted(b) + " --json " + quoted(json2))).exit_code == 0);
    CHECK(test::read_bytes(json) == test::read_bytes(json2));
  }
  SECTION("--tol 1 keeps the moved GRID") {
    const auto t = test::run_command(vtmesh("diff " + quoted(a) + " " + quoted(b) + " --tol 1"));
    CHECK(t.exit_code == 0);
    CHECK(t.output.find("kept 12, moved 0") != std::string::npos);
  }
}

TEST_CASE("app/diff: an unusable deck or tolerance exits 2 naming it", "[app][unit]") {
  test::TempDir dir;
  const fs::path a = write_deck(dir.path() / "old.bdf", test::structured_block(1, 1, 1));
  const auto missing = test::run_command(vtmesh("diff " + quoted(a) + " " + quoted(dir.path() / "nope.bdf")));
  CHECK(missing.exit_code == 2);
  CHECK(missing.output.find("nope.bdf") != std::string::npos);
  const auto tol = test::run_command(vtmesh("diff " + quoted(a) + " " + quoted(a) + " --tol -1"));
  CHECK(tol.exit_code == 2);
  CHECK(tol.output.find("--tol") != std::string::npos);
  const fs::path json = dir.path() / "d.json";
  const auto nan = test::run_command(vtmesh("diff " + quoted(a) + " " + quoted(a) + " --tol nan --json " + quoted(json)));
  CHECK(nan.exit_code == 2);
  CHECK_FALSE(fs::exists(json));
}
