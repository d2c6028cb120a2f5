// SPDX-License-Identifier: AGPL-3.0-or-later
// vtmesh render as a user runs it: pictures of a meshed model under xvfb-run (Debian's VTK
// draws through X11), read back with VTK's PNG reader; no display, bad arguments and a
// missing run fail with their exit codes and write nothing.
#include <catch2/catch.hpp>

#include <fstream>

#include "io/vtk_render.h"
#include "kernel/error.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

std::string vtmesh(const std::string& args) { return q(test::vtmesh_binary()) + " " + args; }

/// A meshed L-bracket (about 3,000 hexes, 3 cells) in `dir`/run.
fs::path meshed_run(const fs::path& dir) {
  const fs::path run = dir / "run";
  const auto r = test::run_command(vtmesh("mesh " + q(test::models_dir() / "l_bracket.scad") + " -o " + q(run)));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return run;
}

}  // namespace

TEST_CASE("app/render: pictures of a meshed model have the size asked for and show the mesh", "[app][slow]") {
  test::TempDir dir("vtm-render");
  const fs::path run = meshed_run(dir.path());
  SECTION("cells, the default view and file") {
    const auto r = test::run_command("xvfb-run -a " + vtmesh("render " + q(run) + " --size 320x240"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const io::PictureInfo p = io::read_picture_info(run / "mesh.png");
    CHECK(p.width == 320);
    CHECK(p.height == 240);
    CHECK(p.colours > 50);  // background, three cells under two lights, edges, caption
  }
  SECTION("quality along z, into another file, the same bytes twice") {
    const fs::path a = dir.path() / "a.png", b = dir.path() / "b.png";
    for (const fs::path& png : {a, b}) {
      const auto r = test::run_command("xvfb-run -a " + vtmesh("render " + q(run) + " --color quality --view z --size 500x200 -o " + q(png)));
      INFO(r.output);
      REQUIRE(r.exit_code == 0);
    }
    const io::PictureInfo p = io::read_picture_info(a);
    CHECK(p.width == 500);
    CHECK(p.height == 200);
    CHECK(p.colours > 50);
    CHECK(test::read_bytes(a) == test::read_bytes(b));
    CHECK_FALSE(fs::exists(run / "mesh.png"));
  }
}

TEST_CASE("app/render: without an X display it exits 3 and says how to run it", "[app][unit]") {
  test::TempDir dir("vtm-render");
  const fs::path run = meshed_run(dir.path());
  const auto r = test::run_command("env -u DISPLAY " + vtmesh("render " + q(run)));
  CHECK(r.exit_code == 3);
  CHECK(r.output.find("vtmesh render needs an X display (Debian's VTK draws through X11); run it under xvfb-run -a") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(run / "mesh.png"));
}

TEST_CASE("app/render: a missing run or mesh.vtu exits 1 naming it, and bad options exit 2", "[app][unit]") {
  test::TempDir dir("vtm-render");
  const auto missing = test::run_command(vtmesh("render " + q(dir.path() / "nope")));
  CHECK(missing.exit_code == 1);
  CHECK(missing.output.find((dir.path() / "nope").string() + ": no such run folder") != std::string::npos);
  fs::create_directories(dir.path() / "empty");
  const auto no_vtu = test::run_command(vtmesh("render " + q(dir.path() / "empty")));
  CHECK(no_vtu.exit_code == 1);
  CHECK(no_vtu.output.find((dir.path() / "empty" / "mesh.vtu").string() + ": no such file") != std::string::npos);
  for (const char* bad : {"--size 0x100", "--size 100", "--size 100x", "--size x100", "--size 100x100x", "--size 9000x10",
                          "--size 12.5x100", "--view w", "--color red"}) {
    INFO(bad);
    const auto r = test::run_command(vtmesh("render " + q(dir.path() / "empty") + " " + bad));
    CHECK(r.exit_code == 2);
  }
  CHECK(fs::is_empty(dir.path() / "empty"));
}

TEST_CASE("app/render: read_picture_info refuses what is not a PNG", "[app][unit]") {
  test::TempDir dir("vtm-render");
  CHECK_THROWS_AS(io::read_picture_info(dir.path() / "none.png"), InputError);
  const fs::path text = dir.path() / "text.png";
  std::ofstream(text) << "not a picture";
  CHECK_THROWS_AS(io::read_picture_info(text), InputError);
}

TEST_CASE("app/render: --color strategy draws the hexes, the pyramids and the tets of a hex-dominant part", "[app][slow]") {
  test::TempDir dir("vtm-render");
  const fs::path run = dir.path() / "run", png = dir.path() / "strategy.png";
  REQUIRE(test::run_command(vtmesh("mesh " + q(test::models_dir() / "dome_plate.scad") + " -o " + q(run))).exit_code == 0);
  const auto r = test::run_command("xvfb-run -a " + vtmesh("render " + q(run) + " --color strategy --size 400x300 -o " + q(png)));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("hexes, pyramids and tets") != std::string::npos);
  const io::PictureInfo p = io::read_picture_info(png);
  CHECK(p.width == 400);
  CHECK(p.height == 300);
  CHECK(p.colours > 50);  // the blue plate and the green cap under two lights, edges, caption
  // No run folder: refused.
  const auto bad = test::run_command("xvfb-run -a " + vtmesh("render " + q(dir.path() / "nope") + " --color strategy"));
  CHECK(bad.exit_code != 0);
}
