// SPDX-License-Identifier: AGPL-3.0-or-later
// `vtmesh mesh -o RUN` and the folders it may find (io/run_folder.h), through the real binary:
// a user's folder (RUN, RUN.tmp or RUN.old that is not a vtmesh run) is refused with exit 2
// and left byte for byte; an empty folder or an earlier run is replaced; what a crash leaves
// is cleaned up or put back.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>

#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// Every file below `dir` with its bytes (and every folder, as ""): what must survive.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  if (!fs::is_directory(dir)) return {{dir.string(), test::read_bytes(dir)}};
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out[e.path().string()] = e.is_regular_file() ? test::read_bytes(e.path()) : "";
  return out;
}

/// A plate that meshes in well under a second.
fs::path plate(const fs::path& dir) {
  write_file(dir / "plate.scad", "cube([20, 12, 2]);\n");
  return dir / "plate.scad";
}

test::CommandResult mesh(const fs::path& model, const fs::path& run) {
  return test::run_command("'" + test::vtmesh_binary().string() + "' mesh " + q(model) + " -o " + q(run) + " 2>&1");
}

void require_run(const fs::path& run) {
  for (const char* f : {".vtmesh-run", "mesh.bdf", "interfaces.bdf", "mesh.vtu", "model.stl", "cds.sqlite",
                        "report.json", "timings.json"})
    CHECK(fs::is_regular_file(run / f));
}

/// A user's folder: files and a subfolder of their own.
void fill_user_folder(const fs::path& dir) {
  write_file(dir / "notes.txt", "my notes\n");
  write_file(dir / "report.json", "{\"mine\": true}\n");
  write_file(dir / "data" / "results.bin", std::string("\0\1\2binary", 9));
}

}  // namespace

TEST_CASE("app/run_folder: a user's folder named by -o is refused and left as it was", "[app][unit]") {
  test::TempDir dir;
  const fs::path model = plate(dir.path());
  const fs::path run = dir.path() / "out";
  fill_user_folder(run);
  const auto before = snapshot(dir.path());
  const auto r = mesh(model, run);
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Catch::Contains(run.string()) && Catch::Contains("not a vtmesh run"));
  CHECK(snapshot(dir.path()) == before);
  // A run folder with a user's file added to it is a user's folder too.
  fs::remove_all(run);
  REQUIRE(mesh(model, run).exit_code == 0);
  write_file(run / "my_notes.txt", "keep me\n");
  const auto with_notes = snapshot(dir.path());
  CHECK(mesh(model, run).exit_code == 2);
  CHECK(snapshot(dir.path()) == with_notes);
  // A file named RUN.
  fs::remove_all(run);
  write_file(run, "a file, not a folder\n");
  const auto file_before = snapshot(dir.path());
  CHECK(mesh(model, run).exit_code == 2);
  CHECK(snapshot(dir.path()) == file_before);
}

TEST_CASE("app/run_folder: an empty folder is used, an earlier run is replaced and says so", "[app][unit]") {
  test::TempDir dir;
  const fs::path model = plate(dir.path());
  const fs::path run = dir.path() / "out";
  fs::create_directories(run);
  auto r = mesh(model, run);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  require_run(run);
  CHECK_THAT(r.output, !Catch::Contains("replaced"));
  r = mesh(model, run);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("replaced the earlier run"));
  require_run(run);
  CHECK_FALSE(fs::exists(dir.path() / "out.tmp"));
  CHECK_FALSE(fs::exists(dir.path() / "out.old"));
  // A run written before the marker existed (report.json of vtmesh, known names only).
  fs::remove(run / ".vtmesh-run");
  r = mesh(model, run);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("replaced the earlier run"));
  // Bad input leaves the earlier run byte for byte, and no temporary folder.
  const auto before = snapshot(dir.path());
  write_file(dir.path() / "broken.scad", "cube([1, 2, 3]) \n sphere(;\n");
  CHECK(mesh(dir.path() / "broken.scad", run).exit_code == 1);
  fs::remove(dir.path() / "broken.scad");
  CHECK(snapshot(dir.path()) == before);
}

TEST_CASE("app/run_folder: what a crash left beside RUN", "[app][unit]") {
  test::TempDir dir;
  const fs::path model = plate(dir.path());
  const fs::path run = dir.path() / "out", tmp = dir.path() / "out.tmp", old = dir.path() / "out.old";
  REQUIRE(mesh(model, run).exit_code == 0);
  const std::string report = test::read_bytes(run / "report.json");
  SECTION("an unfinished RUN.tmp of ours is removed") {
    fs::copy(run, tmp);
    fs::rename(tmp / "mesh.bdf", tmp / "mesh.bdf.tmp");
    fs::remove(tmp / "report.json");
    CHECK(mesh(model, run).exit_code == 0);
    CHECK_FALSE(fs::exists(tmp));
    require_run(run);
  }
  SECTION("RUN.old of ours without RUN (killed between the renames) is put back, then replaced") {
    fs::rename(run, old);
    const auto r = mesh(model, run);
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.output, Catch::Contains("replaced the earlier run"));
    CHECK_FALSE(fs::exists(old));
    CHECK(test::read_bytes(run / "report.json") == report);
  }
  SECTION("RUN.old of ours beside RUN (killed before removing it) is removed") {
    fs::copy(run, old);
    CHECK(mesh(model, run).exit_code == 0);
    CHECK_FALSE(fs::exists(old));
  }
  SECTION("a user's RUN.tmp or RUN.old is refused and left as it was") {
    for (const fs::path& p : {tmp, old}) {
      INFO(p);
      fill_user_folder(p);
      const auto before = snapshot(dir.path());
      const auto r = mesh(model, run);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.output, Catch::Contains(p.string()));
      CHECK(snapshot(dir.path()) == before);
      fs::remove_all(p);
      // An empty one is not known to be ours either.
      fs::create_directories(p);
      CHECK(mesh(model, run).exit_code == 2);
      CHECK(fs::is_directory(p));
      fs::remove_all(p);
    }
  }
}

TEST_CASE("app/run_folder: a run's previous/ folder of run files is part of the run, anything else in it is not", "[app][unit]") {
  test::TempDir dir;
  const fs::path model = plate(dir.path());
  const fs::path run = dir.path() / "run";
  REQUIRE(mesh(model, run).exit_code == 0);
  write_file(run / "previous" / "mesh.bdf", "an earlier deck\n");
  write_file(run / "previous" / "report.json", "{}\n");
  CHECK(mesh(model, run).exit_code == 0);  // still a run: replaced
  require_run(run);
  CHECK_FALSE(fs::exists(run / "previous"));  // a mesh run has no previous run
  write_file(run / "previous" / "notes.txt", "mine\n");
  const auto before = snapshot(dir.path());
  const auto r = mesh(model, run);
  CHECK(r.exit_code == 2);  // a user's file in previous/: the folder is not ours
  CHECK(snapshot(dir.path()) == before);
}
