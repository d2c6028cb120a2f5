// SPDX-License-Identifier: AGPL-3.0-or-later
// A default element size too coarse for the paver's triangle splitting on one face, through
// the real binary. The part: a plate with two square holes 0.3 apart. At the default size (its
// diagonal / 40, 3.16) the holes' sides get 3 divisions and the splitting cannot fill the room
// between them without a quad whose edge across the gap is 0.03 of its longest; the model was
// then meshed at the largest size that meshes (2.53, app/mesh_size.h), and that size given as
// --size was refused. The paver's recombination (hexmesh/quad_recombination.h) now meshes the
// face at 3.16: no finer size, no refusal, and a better mesh (min scaled Jacobian 0.60
// against 0.06 at 2.53).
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

TEST_CASE("app/mesh_size: a face the paver's splitting cannot fill is recombined at the default size", "[app][unit]") {
  test::TempDir dir;
  const fs::path part = dir.path() / "two_holes.scad", run = dir.path() / "run", err = dir.path() / "stderr.txt";
  std::ofstream(part) << kTwoHoles;
  const std::string bin = q(test::vtmesh_binary());
  // run_command merges stderr into the output: the subshell sends it to a file first.
  const auto r = test::run_command("(" + bin + " mesh " + q(part) + " -o " + q(run) + " 2>" + q(err) + ")");
  const std::string errors = test::read_bytes(err);
  INFO(r.output << errors);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(errors + r.output, !Catch::Contains("too coarse"));
  const auto report = nlohmann::json::parse(std::ifstream(run / "report.json"));
  CHECK(report.at("size").at("from") == "default");
  CHECK(report.at("size").at("used").get<double>() == Approx(3.162673).epsilon(1e-6));
  CHECK(test::run_command(bin + " check " + q(run / "mesh.bdf") + " --ref " + q(run / "model.stl")).exit_code == 0);

  // The same size given by the user meshes too: "from" --size, nothing said.
  const fs::path run2 = dir.path() / "run2";
  const auto given = test::run_command("(" + bin + " mesh " + q(part) + " --size 3.16267 -o " + q(run2) + " 2>" + q(err) + ")");
  INFO(test::read_bytes(err));
  REQUIRE(given.exit_code == 0);
  CHECK_THAT(test::read_bytes(err), !Catch::Contains("too coarse"));
  const auto report2 = nlohmann::json::parse(std::ifstream(run2 / "report.json"));
  CHECK(report2.at("size") == nlohmann::json({{"used", 3.16267}, {"from", "--size"}}));
}
