// SPDX-License-Identifier: AGPL-3.0-or-later
// The vtmesh command line as a user runs it: output format, determinism, and bad input
// (clear message naming the file and the cause, non-zero exit, nothing written).
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "io/cds_store.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string vtmesh(const std::string& args) { return "'" + test::vtmesh_binary().string() + "' " + args; }

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

/// All files below `dir` with their sizes: what a command must leave as it was.
std::vector<std::pair<std::string, std::uintmax_t>> listing(const fs::path& dir) {
  std::vector<std::pair<std::string, std::uintmax_t>> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.emplace_back(e.path().string(), e.is_regular_file() ? e.file_size() : 0);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("app/cli: inspect --json prints one JSON object with the design topology", "[app][unit]") {
  const fs::path model = test::models_dir() / "l_bracket.scad";
  const auto r = test::run_command(vtmesh("inspect " + quoted(model) + " --json 2>/dev/null"));
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);  // throws unless exactly one JSON value
  REQUIRE(j.is_object());
  for (const char* key : {"vertices", "edges", "faces", "loops", "shells", "bodies"})
    CHECK(j.at("design_topology").at(key).get<int>() > 0);
  CHECK(j.at("faces").size() == j.at("design_topology").at("faces").get<std::size_t>());
  CHECK(j.at("edges").size() == j.at("design_topology").at("edges").get<std::size_t>());
  CHECK(j.at("vertices").size() == j.at("design_topology").at("vertices").get<std::size_t>());
  for (const auto& f : j.at("faces")) {
    CHECK(f.contains("name"));
    CHECK(f.at("area").get<double>() > 0);
    CHECK(f.at("centroid").size() == 3);
    CHECK(f.at("surface").contains("kind"));
  }
  for (const auto& e : j.at("edges")) {
    CHECK(e.at("length").get<double>() > 0);
    CHECK(e.at("midpoint").size() == 3);
  }
  for (const auto& v : j.at("vertices")) CHECK(v.at("point").size() == 3);
  CHECK(j.at("valid").get<bool>());
}

TEST_CASE("app/cli: inspect prints the same bytes for the same input", "[app][property]") {
  const fs::path model = test::models_dir() / "l_bracket.scad";
  const auto a = test::run_command(vtmesh("inspect " + quoted(model) + " --json -D t=6 2>/dev/null"));
  const auto b = test::run_command(vtmesh("inspect " + quoted(model) + " --json -D t=6 2>/dev/null"));
  REQUIRE(a.exit_code == 0);
  CHECK(a.output == b.output);
  const auto c = test::run_command(vtmesh("inspect " + quoted(model) + " --json -D t=7 2>/dev/null"));
  CHECK(c.output != a.output);  // a parameter reaches the geometry
}

TEST_CASE("app/cli: inspect --cds writes a CDS that reads back", "[app][unit]") {
  test::TempDir dir;
  const fs::path cds = dir.path() / "cds.sqlite";
  const auto r = test::run_command(
      vtmesh("inspect " + quoted(test::models_dir() / "l_bracket.scad") + " --cds " + quoted(cds) + " >/dev/null"));
  REQUIRE(r.exit_code == 0);
  const vt::Cds back = io::read_cds(cds);
  CHECK(back.design_topology == back.analysis_topology);
  CHECK_FALSE(back.entities.empty());
}

TEST_CASE("app/cli: params lists the top-level assignments with their ranges", "[app][unit]") {
  const auto r = test::run_command(vtmesh("params --json " + quoted(test::models_dir() / "l_bracket.scad")));
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  bool has_t = false;
  for (const auto& p : j)
    if (p.at("name") == "t") has_t = p.contains("range");
  CHECK(has_t);
}

TEST_CASE("app/cli: bad input gets a clear message, a non-zero exit and writes nothing", "[app][unit]") {
  test::TempDir dir;
  const fs::path d = dir.path();
  write_file(d / "syntax.scad", "cube([1,2,3]) \n sphere(;\n");
  write_file(d / "hull.csg", "group() {\n  hull() {\n    cube(size = [1, 1, 1], center = false);\n  }\n}\n");
  write_file(d / "flat.scad", "square([10, 10]);\n");
  write_file(d / "empty.scad", "x = 1;\n");
  write_file(d / "nothing_left.scad", "difference() { cube(1); cube(3, center = true); }\n");
  write_file(d / "touching.scad", "cube(1); translate([1, 1, 0]) cube(1);\n");
  write_file(d / "param.scad", "t = 5; // [1:10]\nw = 3;\ncube([t, w, 1]);\n");

  struct Case {
    std::string args, must_name, cause;
  };
  const std::vector<Case> cases = {
      {quoted(d / "missing.scad"), "missing.scad", "no such file"},
      {quoted(d / "syntax.scad"), "syntax.scad", "error"},
      {quoted(d / "hull.csg"), "hull.csg", "hull"},
      {quoted(d / "flat.scad"), "flat.scad", "2D"},
      {quoted(d / "empty.scad"), "empty.scad", "empty"},
      {quoted(d / "nothing_left.scad"), "nothing_left.scad", "empty"},
      {quoted(d / "touching.scad"), "touching.scad", "non-manifold"},
      {quoted(d / "param.scad") + " -D thickness=4", "thickness", "t, w"},
  };
  for (const Case& c : cases) {
    INFO("vtmesh inspect " << c.args);
    const auto before = listing(d);
    const auto r = test::run_command(vtmesh("inspect " + c.args + " --cds " + quoted(d / "out.sqlite")));
    CHECK(r.exit_code != 0);
    CHECK_THAT(r.output, Catch::Contains(c.must_name) && Catch::Contains(c.cause, Catch::CaseSensitive::No));
    CHECK(listing(d) == before);
  }
}

TEST_CASE("app/cli: decompose claims every cell of the L-bracket and names bad reasoners", "[app][unit]") {
  const fs::path model = test::models_dir() / "l_bracket.scad";
  const auto r = test::run_command(vtmesh("decompose " + quoted(model) + " --json 2>/dev/null"));
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  REQUIRE(j.at("cells").size() == 3);
  for (const auto& c : j.at("cells")) CHECK(c.at("strategy") == "sweep");
  CHECK(j.at("recipe").at("status") == "optimal");
  test::TempDir dir;
  const auto cds = dir.path() / "cds.sqlite";
  REQUIRE(test::run_command(vtmesh("decompose " + quoted(model) + " --cds " + quoted(cds) + " >/dev/null")).exit_code == 0);
  const vt::Cds back = io::read_cds(cds);
  CHECK_FALSE(back.vt_relation.empty());
  CHECK(back.reasoners == std::vector<std::string>{"thin-sheet", "sweepable", "prism", "layers", "long-slender"});
  const auto bad = test::run_command(vtmesh("decompose " + quoted(model) + " --reasoners thin-sheet,medial-axis"));
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.output, Catch::Contains("medial-axis") && Catch::Contains("known: thin-sheet, sweepable, prism, layers"));
}
