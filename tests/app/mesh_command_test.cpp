// SPDX-License-Identifier: AGPL-3.0-or-later
// The write step of vtmesh mesh (app/mesh_command.h write_verified_run) handed a mesh with a
// known defect: the L-bracket meshed, then the hexes of its first cell given their own copies
// of their nodes, so that the cell meets its neighbours without sharing nodes (a crack, as a
// non-conformal interface would leave). vtmesh meshes no known part invalid any more, so the
// defect is made here, on the real pipeline's output.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/mesh_command.h"
#include "app/pipeline.h"
#include "kernel/error.h"
#include "tests/support/external_tools.h"
#include "tests/support/test_paths.h"
#include "vt/translator.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

/// Every file of a folder, by name.
std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = test::read_bytes(e.path());
  return out;
}

/// The hexes of property 1 on fresh copies of their nodes (ids above the others).
void crack_first_cell(hexmesh::CellMeshes& cm) {
  std::map<std::uint32_t, std::uint32_t> copy;
  auto next = static_cast<std::uint32_t>(cm.volume.nodes.size());
  std::vector<hexmesh::Node> added;
  for (hexmesh::Element& e : cm.volume.elements) {
    if (e.property != 1) continue;
    for (std::size_t c = 0; c < 8; ++c) {
      auto [it, fresh] = copy.try_emplace(e.nodes[c], 0);
      if (fresh) {
        it->second = ++next;
        added.push_back({next, cm.volume.nodes[e.nodes[c] - 1].point});
      }
      e.nodes[c] = it->second;
    }
  }
  cm.volume.nodes.insert(cm.volume.nodes.end(), added.begin(), added.end());
}

struct Meshed {
  app::CommandLine cl;
  app::Pipeline pipeline;
  vt::MeshAttributes attributes;
  hexmesh::CellMeshes meshes;
};

Meshed mesh_l_bracket(const fs::path& run) {
  app::CommandLine cl;
  cl.command = "mesh";
  cl.model = (test::models_dir() / "l_bracket.scad").string();
  cl.run = run.string();
  app::Pipeline p = app::run_pipeline(cl);
  vt::MeshAttributes attrs = p.recipe.attributes(p.decomposition);
  const vt::Translator tr(p.model, p.analysis);
  hexmesh::CellMeshes cm = hexmesh::mesh_cells(p.analysis, tr, attrs).value();
  return {cl, std::move(p), std::move(attrs), std::move(cm)};
}

}  // namespace

TEST_CASE("app/mesh_command: a mesh that fails its self-check is not written and RUN is left alone", "[app]") {
  test::TempDir dir;
  const fs::path run_dir = dir.path() / "run";
  Meshed m = mesh_l_bracket(run_dir);
  REQUIRE(app::run_mesh(m.cl) == 0);  // an earlier run in RUN
  const auto before = files_of(run_dir);
  app::Progress quiet(std::cerr, false, 1);
  SECTION("the sound mesh is written") {
    io::RunFolder run(m.cl.run, app::mesh_run_files());
    std::optional<io::RunFolder> keep;
    CHECK(app::write_verified_run(m.cl, run, keep, {m.pipeline, m.attributes, m.meshes, 0, {}}, quiet) == 0);
    CHECK(files_of(run_dir).at("mesh.bdf") == before.at("mesh.bdf"));
  }
  SECTION("the cracked mesh is refused as an internal error") {
    crack_first_cell(m.meshes);
    io::RunFolder run(m.cl.run, app::mesh_run_files());
    std::optional<io::RunFolder> keep;
    try {
      app::write_verified_run(m.cl, run, keep, {m.pipeline, m.attributes, m.meshes, 0, {}}, quiet);
      FAIL("no error");
    } catch (const ContractError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK_THAT(what, Catch::Contains("invalid mesh") && Catch::Contains("nothing was written to") &&
                           Catch::Contains("coincident_nodes") && Catch::Contains("cell"));
    }
    CHECK(files_of(run_dir) == before);
    CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);  // no RUN.tmp, no RUN.old
  }
  SECTION("--keep-invalid DIR receives the cracked mesh, with the verdict in report.json") {
    crack_first_cell(m.meshes);
    m.cl.keep_invalid = (dir.path() / "bad").string();
    io::RunFolder run(m.cl.run, app::mesh_run_files());
    std::optional<io::RunFolder> keep(std::in_place, m.cl.keep_invalid, app::mesh_run_files());
    CHECK_THROWS_AS(app::write_verified_run(m.cl, run, keep, {m.pipeline, m.attributes, m.meshes, 0, {}}, quiet),
                    ContractError);
    CHECK(files_of(run_dir) == before);
    for (const char* f : {"mesh.bdf", "mesh.vtu", "model.stl", "cds.sqlite", "report.json", "timings.json"})
      CHECK(fs::exists(dir.path() / "bad" / f));
    const auto report = nlohmann::json::parse(std::ifstream(dir.path() / "bad" / "report.json"));
    CHECK(report.at("check").at("valid") == false);
    CHECK(report.at("check").at("checks").at("coincident_nodes").at("failures").get<int>() > 0);
    // vtmesh check sees the same deck as invalid.
    const auto check = test::vtmesh_check(dir.path(), "'" + (dir.path() / "bad" / "mesh.bdf").string() + "' --ref '" +
                                                          (dir.path() / "bad" / "model.stl").string() + "'");
    CHECK(check.exit_code == 1);
  }
}
