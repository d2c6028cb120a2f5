// SPDX-License-Identifier: AGPL-3.0-or-later
// vtmesh update on the paper's kinds of design change (§4, Figures 5, 6, 8 and 16), each on a
// part written here: a plate with a rib along it, a slot across the plate's top away from the
// rib, a notch in its edge and a through hole. Each change is updated locally (some cells keep
// their mesh), the updated deck passes `vtmesh check` against the variant's surface, its
// element count is within 10 % of a fresh mesh of the variant, and the classification counts
// are those the change must give.
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

constexpr const char* kPart = R"(// A plate with a rib along x, an optional slot across the plate's top (away from the rib),
// an optional notch in the plate's edge and a through hole.
slot = false;
slot_x = 20; // [10:1:100]
notch = false;
hole_x = 90; // [60:1:118]
hole_r = 4; // [2:0.5:8]
difference() {
  union() {
    cube([120, 60, 4]);
    translate([0, 28, 4]) cube([120, 4, 20]);
  }
  if (slot) translate([slot_x, -1, 2]) cube([6, 24, 3]);
  if (notch) translate([50, -1, -1]) cube([10, 8, 6]);
  translate([hole_x, 45, -1]) cylinder(r = hole_r, h = 6, $fn = 16);
}
)";

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }
std::string vtmesh(const std::string& args) { return quoted(test::vtmesh_binary()) + " " + args + " 2>&1"; }

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

/// Meshes the part with `from`, updates it to `to`, and checks what every local update must
/// show; returns the update's report.
nlohmann::json update(const test::TempDir& dir, const std::string& from, const std::string& to) {
  const fs::path part = dir.path() / "part.scad", run = dir.path() / "run", fresh = dir.path() / "fresh";
  std::ofstream(part) << kPart;
  fs::remove_all(run);
  fs::remove_all(fresh);
  REQUIRE(test::run_command(vtmesh("mesh " + quoted(part) + " " + from + " -o " + quoted(run))).exit_code == 0);
  const auto r = test::run_command(vtmesh("update " + quoted(run) + " " + quoted(part) + " " + to));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json report = read_json(run / "report.json");
  INFO(report["update"].dump(2));
  CHECK(report["update"]["fallback"].is_null());
  CHECK(report["update"]["cells_meshed"].get<std::size_t>() < report["cells"].size());
  CHECK(report["update"]["elements_kept"].get<std::size_t>() > 0);
  const auto check = test::run_command(vtmesh("check " + quoted(run / "mesh.bdf") + " --ref " + quoted(run / "model.stl")));
  INFO(check.output);
  CHECK(check.exit_code == 0);
  const auto diff = test::run_command(vtmesh("diff " + quoted(run / "previous" / "mesh.bdf") + " " + quoted(run / "mesh.bdf") +
                                             " --json " + quoted(dir.path() / "diff.json")));
  REQUIRE(diff.exit_code == 0);
  CHECK(read_json(dir.path() / "diff.json")["elements"]["reused_id"] == 0);
  REQUIRE(test::run_command(vtmesh("mesh " + quoted(part) + " " + to + " -o " + quoted(fresh))).exit_code == 0);
  const double n = report["elements"]["CHEXA"].get<double>(), f = read_json(fresh / "report.json")["elements"]["CHEXA"].get<double>();
  CHECK(std::abs(n - f) <= 0.1 * f);
  return report["update"];
}

}  // namespace

TEST_CASE("app/update_figures: Figure 5(c), a hole's radius: only the plate's cell round it", "[app][update]") {
  test::TempDir dir;
  const auto u = update(dir, "", "-D hole_r=6");
  const auto& c = u["classification"];
  CHECK(u["correspondence"] == "by index");
  CHECK(u["cells_meshed"] == 1);
  CHECK(c["vertices"]["modified"] == 2);
  CHECK(c["edges"]["modified"] == 2);
  CHECK(c["faces"]["modified"] == 3);
  CHECK(c["faces"]["new"] == 0);
  CHECK(c["cells"]["original"] == 3);
  CHECK(c["cells"]["modified"] == 1);
}

TEST_CASE("app/update_figures: a slot added on the plate's top, the cells away from it kept", "[app][update]") {
  test::TempDir dir;
  const auto u = update(dir, "", "-D slot=true");
  const auto& c = u["classification"];
  CHECK(u["correspondence"] == "by geometry");
  CHECK(c["vertices"]["new"] == 8);
  CHECK(c["edges"]["new"] == 12);
  CHECK(c["faces"]["new"] == 4);
  CHECK(c["faces"]["deprecated"] == 0);
  CHECK(c["cells"]["original"].get<int>() >= 1);
}

TEST_CASE("app/update_figures: the slot removed, its faces deprecated, the cells away from it kept", "[app][update]") {
  test::TempDir dir;
  const auto u = update(dir, "-D slot=true", "");
  const auto& c = u["classification"];
  CHECK(c["vertices"]["deprecated"] == 8);
  CHECK(c["edges"]["deprecated"] == 12);
  CHECK(c["faces"]["deprecated"] == 4);
  CHECK(c["faces"]["new"] == 0);
  CHECK(c["cells"]["original"].get<int>() >= 1);
}

TEST_CASE("app/update_figures: Figure 6, a notch splits the face that hosts the plate's sheets", "[app][update]") {
  test::TempDir dir;
  const auto u = update(dir, "", "-D notch=true");
  const auto& c = u["classification"];
  CHECK(u["cells_meshed"] == 1);
  CHECK(c["faces"]["new"] == 4);
  CHECK(c["faces"]["split"] == 1);  // the plate's side at y = 0, cut in two by the notch
  CHECK(c["faces"]["deprecated"] == 0);
  CHECK(c["cells"]["original"] == 3);
  CHECK(c["cells"]["new"] == 1);
  CHECK(c["cells"]["deprecated"] == 1);
}

TEST_CASE("app/update_figures: Figures 8 and 16, the hole moved onto the edge: splits and merges, its loop absorbed", "[app][update]") {
  test::TempDir dir;
  const auto u = update(dir, "", "-D hole_x=118");
  const auto& c = u["classification"];
  CHECK(u["cells_meshed"] == 1);
  CHECK(c["faces"]["deprecated"] == 1);  // the hole's side: its loop now runs into the plate's outer one
  CHECK(c["faces"]["new"] == 2);
  CHECK(c["faces"]["split"] == 3);       // faces the moved hole cut (Figure 8)
  CHECK(c["faces"]["merged"] == 2);      // ... and faces it joined, in the same change
  CHECK(c["cells"]["original"] == 3);
}
