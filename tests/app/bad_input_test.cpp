// SPDX-License-Identifier: AGPL-3.0-or-later
// Bad option values through the real binary: --size out of its domain (exit 2), -D values of
// the wrong kind (exit 1) or outside their range (a warning), sizes so fine the mesh would not
// fit (exit 1, a message naming the size it needs), and never a file written on the way; a
// coarse size is no bad input (the rib meshes at --size 1e300).
#include <catch2/catch.hpp>

#include <fstream>

#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

test::CommandResult vtmesh(const std::string& args) {
  return test::run_command("'" + test::vtmesh_binary().string() + "' " + args + " 2>&1");
}

fs::path model(const std::string& name) { return test::models_dir() / (name + ".scad"); }

}  // namespace

TEST_CASE("app/bad_input: --size must be a positive finite length", "[app][unit]") {
  test::TempDir dir;
  for (const std::string cmd : {"mesh", "decompose"})
    for (const char* size : {"-1", "0", "nan", "inf", "-inf", "abc", "1e999", "3mm", ""}) {
      INFO("vtmesh " << cmd << " --size=" << size);
      const std::string out = cmd == "mesh" ? " -o " + q(dir.path() / "run") : "";
      const auto r = vtmesh(cmd + " " + q(model("l_bracket")) + " --size=" + q(size) + out);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.output, Catch::Contains("--size"));
    }
  const auto r = vtmesh("mesh " + q(model("l_bracket")) + " --size -1 -o " + q(dir.path() / "run"));
  CHECK(r.exit_code == 2);  // a negative number after a space, too
  CHECK(fs::is_empty(dir.path()));
  CHECK(vtmesh("decompose " + q(model("l_bracket")) + " --size 2.5").exit_code == 0);
}

TEST_CASE("app/bad_input: a -D value must fit its parameter, out of range warns", "[app][unit]") {
  test::TempDir dir;
  const fs::path run = dir.path() / "run";
  auto r = vtmesh("mesh " + q(model("rib")) + " -D web_t=abc -o " + q(run));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("web_t") && Catch::Contains("number"));
  r = vtmesh("mesh " + q(model("rib")) + " -D holes=1 -o " + q(run));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.output, Catch::Contains("holes") && Catch::Contains("true or false"));
  CHECK(fs::is_empty(dir.path()));
  r = vtmesh("decompose " + q(model("rib")) + " -D web_t=9");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("web_t=9 is outside the Customizer range [2:0.5:8]"));
}

TEST_CASE("app/bad_input: a coarse --size is no bad input: the rib's web is recombined", "[app][unit]") {
  // The web, where the holes are, had no quad mesh from the paver's triangle splitting at
  // these sizes (refused as too coarse, with a size that meshes); the paver's recombination
  // (hexmesh/quad_recombination.h) meshes it at the size given.
  test::TempDir dir;
  for (const char* size : {"100", "200", "1e300"}) {
    INFO("--size " << size);
    const fs::path run = dir.path() / (std::string("run") + size);
    const auto r = vtmesh("mesh " + q(model("rib")) + " --size " + size + " -o " + q(run));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("hexes") && !Catch::Contains("too coarse") && !Catch::Contains("internal error"));
    CHECK(vtmesh("check " + q(run / "mesh.bdf") + " --ref " + q(run / "model.stl")).exit_code == 0);
  }
}

TEST_CASE("app/bad_input: a size that would give more than 1e8 hexes is refused up front", "[app][unit]") {
  test::TempDir dir;
  for (const char* size : {"0.05", "1e-6", "1e-300"}) {
    INFO("--size " << size);
    for (const std::string cmd : {"mesh", "decompose"}) {
      const auto r = vtmesh(cmd + " " + q(model("rib")) + " --size " + size +
                            (cmd == "mesh" ? " -o " + q(dir.path() / "run") : std::string()));
      INFO(r.output);
      CHECK(r.exit_code == 1);
      CHECK_THAT(r.output, Catch::Contains("more than vtmesh meshes") && Catch::Contains("or larger"));
    }
  }
  CHECK(fs::is_empty(dir.path()));
}

TEST_CASE("app/bad_input: box_stiffened's cut along its hole's ring is made, not refused", "[app][unit]") {
  // box_stiffened: the thin-sheet reasoner splits a face along a chord of its hole's ring.
  // split_face once refused such a chord and the reasoner declined the pair with a note; it
  // now closes off the piece beside the hole, and every cell is claimed without a note.
  const auto r = vtmesh("decompose " + q(model("box_stiffened")));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("0 residual") && !Catch::Contains("note:"));
}
