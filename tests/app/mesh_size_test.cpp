// SPDX-License-Identifier: AGPL-3.0-or-later
// A default element size too coarse for a face (app/mesh_size.h) through the real binary: with
// no --size the model is meshed at the largest size that meshes, said on stderr and recorded
// in report.json; the same size given as --size is refused (exit 1) and nothing is written.
// The part: a plate with two square holes 0.3 apart. At the default size (its diagonal / 40,
// 3.16) the holes' sides get 3 divisions and the quad mesher cannot fill the room between
// them without a quad whose edge across the gap is 0.03 of its longest; at 2.53 it can.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

constexpr const char* kTwoHoles =
    "difference() { cube([120, 40, 2]); translate([40, 15, -1]) cube([10, 10, 4]);"
    " translate([50.3, 15, -1]) cube([10, 10, 4]); }\n";

}  // namespace

TEST_CASE("app/mesh_size: a default size too coarse for a face meshes at the largest size that does", "[app][unit]") {
  test::TempDir dir;
  const fs::path part = dir.path() / "two_holes.scad", run = dir.path() / "run", err = dir.path() / "stderr.txt";
  std::ofstream(part) << kTwoHoles;
  const std::string bin = q(test::vtmesh_binary());
  // run_command merges stderr into the output: the subshell sends it to a file first.
  const auto r = test::run_command("(" + bin + " mesh " + q(part) + " -o " + q(run) + " 2>" + q(err) + ")");
  const std::string errors = test::read_bytes(err);
  INFO(r.output << errors);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(errors, Catch::Contains("the default size 3.16267 is too coarse for face difference0/base/cube0:zmax") &&
                         Catch::Contains("; meshed with 2.53"));
  CHECK_THAT(r.output, Catch::Contains("hexes") && !Catch::Contains("too coarse"));
  const auto report = nlohmann::json::parse(std::ifstream(run / "report.json"));
  const auto& size = report.at("size");
  CHECK(size.at("from") == "finer than the default");
  CHECK(size.at("used").get<double>() == Approx(3.162673 / 1.25).epsilon(1e-6));
  CHECK(size.at("default").get<double>() == Approx(3.162673).epsilon(1e-6));
  CHECK_THAT(size.at("too_coarse_for").get<std::string>(), Catch::Contains("cube0:zmax"));

  // The same size given by the user: refused, with the size that meshes; nothing written.
  const fs::path run2 = dir.path() / "run2";
  const auto refused = test::run_command(bin + " mesh " + q(part) + " --size 3.16267 -o " + q(run2));
  INFO(refused.output);
  CHECK(refused.exit_code == 1);
  CHECK_THAT(refused.output, Catch::Contains("the element size 3.16267 is too coarse for face difference0/base/cube0:zmax") &&
                                 Catch::Contains("meshes with --size 2.53"));
  CHECK_FALSE(fs::exists(run2));

  // A size that meshes as given: "from" --size, nothing said.
  const auto given = test::run_command("(" + bin + " mesh " + q(part) + " --size 2.5 -o " + q(run2) + " 2>" + q(err) + ")");
  INFO(test::read_bytes(err));
  REQUIRE(given.exit_code == 0);
  CHECK_THAT(test::read_bytes(err), !Catch::Contains("too coarse"));
  const auto report2 = nlohmann::json::parse(std::ifstream(run2 / "report.json"));
  CHECK(report2.at("size") == nlohmann::json({{"used", 2.5}, {"from", "--size"}}));
}
