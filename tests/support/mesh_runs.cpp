// SPDX-License-Identifier: AGPL-3.0-or-later
#include "tests/support/mesh_runs.h"

#include <catch2/catch.hpp>
#include <fstream>

namespace vtm::test {

MeshRun vtmesh_mesh(const std::filesystem::path& scad, const std::filesystem::path& run, const std::string& args) {
  MeshRun r;
  const CommandResult res =
      run_command(shell_quoted(vtmesh_binary()) + " mesh " + shell_quoted(scad) + " -o " + shell_quoted(run) + " " + args);
  r.exit_code = res.exit_code;
  r.output = res.output;
  if (r.exit_code == 0) r.report = nlohmann::json::parse(std::ifstream(run / "report.json"));
  return r;
}

CheckReport check_run(const std::filesystem::path& run) {
  return vtmesh_check(run.parent_path(), shell_quoted(run / "mesh.bdf") + " --ref " + shell_quoted(run / "model.stl"));
}

bool every_grid_used(const nlohmann::ordered_json& check) {
  return check.contains("nodes") && check["nodes"].get<long>() > 0 && check["nodes"] == check["used_nodes"];
}

MeshRun require_valid_mesh(const std::filesystem::path& scad, const std::filesystem::path& run, const std::string& args) {
  MeshRun r = vtmesh_mesh(scad, run, args);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  r.check = check_run(run);
  INFO(r.check.output);
  CHECK(r.check.exit_code == 0);
  CHECK(every_grid_used(r.check.json));
  return r;
}

}  // namespace vtm::test
