// SPDX-License-Identifier: AGPL-3.0-or-later
// vtmesh fuzz as a user runs it: samples, outcomes, fuzz.json, the campaign folder, and the
// process management (a crashing, a hanging and an invalid check step, through the hidden
// --check-command option and helper scripts written here).
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string vtmesh(const std::string& args) { return "'" + test::vtmesh_binary().string() + "' " + args; }
std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

nlohmann::json fuzz_json(const fs::path& dir) { return nlohmann::json::parse(test::read_bytes(dir / "fuzz.json")); }

// An executable shell script standing in for `vtmesh check DECK --ref STL --json FILE`.
fs::path script(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path file = dir / name;
  std::ofstream(file) << "#!/bin/sh\ntest -f \"$1\" || exit 2\n" << body << "\n";
  fs::permissions(file, fs::perms::owner_all);
  return file;
}

// A model every sample of which is refused (2D only), quickly: OpenSCAD runs, no meshing.
fs::path flat_model(const fs::path& dir) {
  const fs::path file = dir / "flat.scad";
  std::ofstream(file) << "a = 5; // [1:1:9]\nb = 2; // [0.5:3]\nflag = true;\n/* [Hidden] */\nh = 1; // [1:1:3]\n"
                         "square([a, flag ? b : 1]);\n";
  return file;
}

const fs::path kSection = test::models_dir() / "t_section.scad";

}  // namespace

TEST_CASE("app/fuzz: refused samples, the same seed gives the same samples", "[app][unit]") {
  test::TempDir tmp;
  const fs::path model = flat_model(tmp.path()), dir = tmp.path() / "campaign";
  const std::string cmd = "fuzz " + quoted(model) + " -n 5 --jobs 2 --seed 9 -o " + quoted(dir);
  const auto r = test::run_command(vtmesh(cmd));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);  // refused is an accepted outcome
  CHECK(r.output.find("refused      5") != std::string::npos);
  const auto j = fuzz_json(dir);
  CHECK(j.at("seed") == 9);
  CHECK(j.at("n") == 5);
  CHECK(j.at("summary").at("refused").at("count") == 5);
  REQUIRE(j.at("samples").size() == 5);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& s = j.at("samples")[i];
    CHECK(s.at("index") == i);  // by index, whatever finished first
    CHECK(s.at("outcome") == "refused");
    CHECK(s.at("exit_codes").at("mesh") == 1);
    CHECK(s.at("reason").get<std::string>().find("2D") != std::string::npos);
    CHECK(s.at("defines").size() == 3);  // a, b, flag; not the hidden h
    CHECK(fs::exists(dir / "samples" / fmt::format("{:04d}", i) / "mesh.log"));  // kept
    CHECK(s.at("command").get<std::string>().find(" mesh ") != std::string::npos);
  }
  SECTION("a rerun replaces the campaign and draws the same samples; other files stay") {
    std::ofstream(dir / "notes.txt") << "mine";
    const auto again = test::run_command(vtmesh(cmd));
    REQUIRE(again.exit_code == 0);
    CHECK(again.output.find("replacing") != std::string::npos);
    CHECK(test::read_bytes(dir / "notes.txt") == "mine");
    const auto k = fuzz_json(dir);
    for (std::size_t i = 0; i < 5; ++i) CHECK(k.at("samples")[i].at("defines") == j.at("samples")[i].at("defines"));
  }
  SECTION("a pin holds in every sample") {
    REQUIRE(test::run_command(vtmesh(cmd + " -D a=3")).exit_code == 0);
    for (const auto& s : fuzz_json(dir).at("samples")) CHECK(s.at("defines")[0] == "a=3");
  }
}

TEST_CASE("app/fuzz: bad pins, options and folders are refused, user files kept", "[app][unit]") {
  test::TempDir tmp;
  const fs::path model = flat_model(tmp.path());
  const auto pin = test::run_command(vtmesh("fuzz " + quoted(model) + " -D wdith=3 -o " + quoted(tmp.path() / "c")));
  CHECK(pin.exit_code == 1);
  CHECK(pin.output.find("wdith") != std::string::npos);
  CHECK_FALSE(fs::exists(tmp.path() / "c"));
  const fs::path user = tmp.path() / "user";
  fs::create_directories(user);
  std::ofstream(user / "thesis.tex") << "keep";
  const auto folder = test::run_command(vtmesh("fuzz " + quoted(model) + " -n 1 -o " + quoted(user)));
  CHECK(folder.exit_code == 2);
  CHECK(folder.output.find("not a vtmesh fuzz campaign") != std::string::npos);
  CHECK(test::read_bytes(user / "thesis.tex") == "keep");
  CHECK_FALSE(fs::exists(user / "samples"));
  for (const char* bad : {"--jobs 0", "--timeout 0", "--size -1", "--size nan", "-n -1"}) {
    INFO(bad);
    CHECK(test::run_command(vtmesh("fuzz " + quoted(model) + " " + bad + " -o " + quoted(tmp.path() / "d"))).exit_code == 2);
  }
}

TEST_CASE("app/fuzz: an environment failure stops the campaign with exit 3", "[app][unit]") {
  test::TempDir tmp;
  const fs::path model = flat_model(tmp.path()), dir = tmp.path() / "campaign";
  // Without openscad on PATH every `vtmesh mesh` exits 3.
  const auto r = test::run_command("PATH=/vtm-no-such-folder " + vtmesh("fuzz " + quoted(model) + " -n 6 -o " + quoted(dir)));
  INFO(r.output);
  CHECK(r.exit_code == 3);
  CHECK(r.output.find("campaign stopped") != std::string::npos);
  CHECK(r.output.find("openscad") != std::string::npos);
  const auto j = fuzz_json(dir);
  CHECK(j.at("status").get<std::string>().rfind("stopped", 0) == 0);
  CHECK(j.at("samples").size() == 1);  // one job: nothing after the first sample
}

TEST_CASE("app/fuzz: a crashing, a hanging and an invalid check step", "[app][unit]") {
  test::TempDir tmp;
  struct Case {
    std::string name, body, outcome, reason;
  };
  const std::vector<Case> cases = {
      {"segv.sh", "kill -SEGV $$", "crashed", "SIGSEGV"},
      {"hang.sh", "sleep 60", "crashed", "timeout"},
      {"invalid.sh", "echo '{\"valid\": false, \"checks\": {\"jacobian\": {\"ok\": true}, \"closed_boundary\": "
                     "{\"ok\": false}}, \"used_nodes\": 7}' > \"$5\"; exit 1",
       "invalid", "closed_boundary"},
      {"valid.sh", "echo '{\"valid\": true, \"checks\": {}, \"used_nodes\": 7}' > \"$5\"", "valid", ""},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const fs::path check = script(tmp.path(), c.name, c.body), dir = tmp.path() / ("campaign-" + c.name);
    const auto r = test::run_command(vtmesh("fuzz " + quoted(kSection) + " -n 1 --timeout 5 -D flange_holes=false"
                                            " --check-command " + quoted(check) + " -o " + quoted(dir)));
    INFO(r.output);
    CHECK(r.exit_code == (c.outcome == "valid" ? 0 : 1));
    const auto s = fuzz_json(dir).at("samples").at(0);
    CHECK(s.at("outcome") == c.outcome);
    CHECK(s.at("exit_codes").at("mesh") == 0);
    CHECK(s.at("reason").get<std::string>().find(c.reason) != std::string::npos);
    CHECK(s.at("counts").at("hexes").get<int>() > 0);
    if (c.outcome == "crashed") CHECK(s.at("exit_codes").at("check").is_null());
    if (c.name == "segv.sh") CHECK(s.at("signal") == "SIGSEGV");
    if (c.name == "hang.sh") CHECK(s.at("times_s").at("check").get<double>() < 6);
    if (c.outcome == "invalid") CHECK(s.at("failed_checks") == nlohmann::json::array({"closed_boundary"}));
    if (c.outcome != "valid") {
      CHECK(r.output.find("reproduce") != std::string::npos);
      CHECK(fs::exists(dir / "samples" / "0000" / "run" / "mesh.bdf"));  // kept to reproduce
    } else {
      CHECK_FALSE(fs::exists(dir / "samples" / "0000" / "run"));  // heavy files dropped
      CHECK(fs::exists(dir / "samples" / "0000" / "report.json"));
    }
  }
}

TEST_CASE("app/fuzz: the T-section end to end with vtmesh check", "[app][unit]") {
  test::TempDir tmp;
  const fs::path dir = tmp.path() / "campaign";
  const auto r = test::run_command(vtmesh("fuzz " + quoted(kSection) + " -n 4 --jobs 2 -o " + quoted(dir)));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  const auto j = fuzz_json(dir);
  CHECK(j.at("jobs") == 2);
  CHECK(j.at("timeout_s") == 600);
  CHECK(j.at("status") == "done");
  REQUIRE(j.at("samples").size() == 4);
  int valid = 0;
  for (const auto& s : j.at("samples")) {
    INFO(s.dump());
    CHECK((s.at("outcome") == "valid" || s.at("outcome") == "refused"));
    if (s.at("outcome") != "valid") continue;
    ++valid;
    CHECK(s.at("exit_codes").at("check") == 0);
    // The check's figures agree with the mesher's report.
    CHECK(s.at("counts").at("elements").at("CHEXA") == s.at("counts").at("hexes"));
    CHECK(s.at("counts").at("used_nodes") == s.at("counts").at("nodes"));
    const fs::path sample = dir / "samples" / fmt::format("{:04d}", s.at("index").get<int>());
    CHECK(nlohmann::json::parse(test::read_bytes(sample / "check.json")).at("valid") == true);
  }
  CHECK(valid + j.at("summary").at("refused").at("count").get<int>() == 4);
  CHECK(j.at("summary").at("valid").at("count") == valid);
}

namespace {

const fs::path kBracket = test::models_dir() / "l_bracket.scad";
// Every parameter of the L-bracket but hole_d at its default: an update re-meshes the base
// leg with the hole (cell 1) and keeps the upright leg and the corner.
const std::string kBracketPins = " -D leg1=100 -D leg2=80 -D width=40 -D t=5 -D hole=true";

}  // namespace

TEST_CASE("app/fuzz --update: the L-bracket's hole diameter, updated from the defaults", "[app][unit]") {
  test::TempDir tmp;
  const fs::path dir = tmp.path() / "campaign";
  const auto r = test::run_command(vtmesh("fuzz " + quoted(kBracket) + kBracketPins + " -n 3 --jobs 2 --seed 4 --update -o " +
                                          quoted(dir)));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("kept share median") != std::string::npos);
  CHECK(r.output.find("of 3 updated locally") != std::string::npos);
  CHECK(fs::exists(dir / "base" / "run" / "mesh.bdf"));  // the run every sample updated
  const auto j = fuzz_json(dir);
  CHECK(j.at("update") == true);
  CHECK(j.at("base").at("failure").is_null());
  REQUIRE(j.at("samples").size() == 3);
  int local = 0;
  std::vector<double> shares;
  for (const auto& s : j.at("samples")) {
    INFO(s.dump());
    REQUIRE(s.at("outcome") == "valid");
    CHECK(s.at("exit_codes") == nlohmann::json({{"update", 0}, {"check", 0}, {"diff", 0}}));
    CHECK(s.at("command").get<std::string>().find(" update ") != std::string::npos);
    const auto& u = s.at("update");
    const auto& e = u.at("elements");
    const double kept = e.at("kept"), added = e.at("added");
    CHECK(u.at("kept_share").get<double>() == Approx(kept + added > 0 ? kept / (kept + added) : 0));
    CHECK(u.at("cells") == 3);
    shares.push_back(u.at("kept_share"));
    const fs::path sample = dir / "samples" / fmt::format("{:04d}", s.at("index").get<int>());
    const auto diff = nlohmann::json::parse(test::read_bytes(sample / "diff.json"));
    CHECK(diff.at("elements").at("kept") == e.at("kept"));
    CHECK(diff.at("elements").at("reused_id") == 0);
    if (!u.at("fallback").is_null()) continue;
    ++local;
    // hole_d alone changed: the upright leg and the corner keep every element.
    CHECK(u.at("cells_meshed").get<int>() <= 1);
    CHECK(kept > 0);
  }
  const auto& sum = j.at("summary").at("update");
  CHECK(sum.at("updated") == 3);
  CHECK(sum.at("local") == local);
  CHECK(sum.at("fell_back") == 3 - local);
  std::sort(shares.begin(), shares.end());
  CHECK(sum.at("kept_share_median").get<double>() == Approx(shares[1]));
  SECTION("a rerun without --update replaces the base run too") {
    const auto again = test::run_command(vtmesh("fuzz " + quoted(kBracket) + kBracketPins + " -D hole_d=8 -n 1 -o " + quoted(dir)));
    INFO(again.output);
    CHECK(again.exit_code == 0);
    CHECK_FALSE(fs::exists(dir / "base"));
    CHECK(fuzz_json(dir).at("samples")[0].at("exit_codes").at("mesh") == 0);
  }
}

TEST_CASE("app/fuzz --update: a diff with a reused id or a touched kept cell is invalid", "[app][unit]") {
  test::TempDir tmp;
  struct Case {
    std::string name, edit, outcome, reason;
  };
  // Each script runs the real diff, then edits its JSON (written by `vtmesh diff --json` with
  // one figure a line). Sample 0 of seed 1 changes hole_d only: cell 1 (PID 1) is re-meshed,
  // cells 3 and 4 (PIDs 2 and 3) are kept.
  const std::vector<Case> cases = {
      {"reused.sh", "sed -i 's/\"reused_id\": 0/\"reused_id\": 3/' \"$4\"", "invalid", "3 element ids reused"},
      {"touched.sh", "sed -i '/\"untouched_properties\"/,/]/{/^  2,$/d}' \"$4\"", "invalid",
       "kept cell 3 (PID 2) is not untouched"},
      {"counts.sh", "sed -i '/\"elements\"/,/}/s/\"kept\": \\([0-9]*\\)/\"kept\": 1\\1/' \"$4\"", "invalid",
       "the diff counts 1"},
      {"agrees.sh", "true", "valid", ""},
      {"broken.sh", "exit 2", "crashed", "diff exited 2"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string body = "'" + test::vtmesh_binary().string() + "' diff \"$1\" \"$2\" --json \"$4\" > /dev/null || exit 2\n" + c.edit;
    const fs::path diff = script(tmp.path(), c.name, body), dir = tmp.path() / ("campaign-" + c.name);
    const auto r = test::run_command(vtmesh("fuzz " + quoted(kBracket) + kBracketPins + " -n 1 --update"
                                            " --diff-command " + quoted(diff) + " -o " + quoted(dir)));
    INFO(r.output);
    CHECK(r.exit_code == (c.outcome == "valid" ? 0 : 1));
    const auto s = fuzz_json(dir).at("samples").at(0);
    CHECK(s.at("defines").at(5) != "hole_d=10");
    CHECK(s.at("outcome") == c.outcome);
    CHECK(s.at("reason").get<std::string>().find(c.reason) != std::string::npos);
    const auto& u = s.at("update");
    CHECK(u.at("fallback").is_null());
    CHECK(u.at("cells_meshed") == 1);
    const double kept = u.at("elements").at("kept"), added = u.at("elements").at("added");
    CHECK(kept > 0);
    CHECK(u.at("kept_share").get<double>() == Approx(kept / (kept + added)));
    CHECK(fs::exists(dir / "samples" / "0000" / "run") == (c.outcome != "valid"));
    if (c.outcome == "invalid") CHECK(r.output.find("reproduce: [0000: update: ") != std::string::npos);
  }
}

TEST_CASE("app/fuzz --update: a base run that fails ends the campaign before any sample", "[app][unit]") {
  test::TempDir tmp;
  const fs::path model = flat_model(tmp.path()), dir = tmp.path() / "campaign";
  const auto r = test::run_command(vtmesh("fuzz " + quoted(model) + " -n 4 --update -o " + quoted(dir)));
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("meshing the model's defaults") != std::string::npos);
  CHECK(r.output.find("2D") != std::string::npos);  // the mesh step's own message
  CHECK(fs::exists(dir / "base" / "mesh.log"));
  CHECK(fs::is_empty(dir / "samples"));
  const auto j = fuzz_json(dir);
  CHECK(j.at("status").get<std::string>().rfind("stopped: base run failed", 0) == 0);
  CHECK_FALSE(j.contains("samples"));
  CHECK(j.at("base").at("failure").get<std::string>().find("exit 1") != std::string::npos);
}
