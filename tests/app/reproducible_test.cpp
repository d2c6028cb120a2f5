// SPDX-License-Identifier: AGPL-3.0-or-later
// Reproducible runs and golden counts: every model in models/ meshed twice at its defaults,
// into two different folders, gives the same bytes in every file of the run folder but
// timings.json (the one file allowed to differ); report.json holds no absolute path; and the
// hex count, node count and minimum scaled Jacobian are exactly the golden values of
// models/<name>.expected.json ("mesh").
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/support/corpus.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

/// The names of the files of a run folder, sorted.
std::set<std::string> files_of(const fs::path& run) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(run)) out.insert(e.path().filename().string());
  return out;
}

}  // namespace

TEST_CASE("app/reproducible: every model meshes to the same bytes twice, with its golden counts", "[app][golden]") {
  const auto corpus = test::corpus();
  REQUIRE(corpus.size() == 11);
  for (const test::CorpusModel& cm : corpus) {
    INFO("model " << cm.name);
    test::TempDir dir;
    const fs::path a = dir.path() / "first", b = dir.path() / "second" / "run";
    for (const fs::path& run : {a, b}) {
      // The model as a user in models/ names it: no absolute path may end up in the run.
      const auto r = test::run_command("cd " + q(cm.scad.parent_path()) + " && '" + test::vtmesh_binary().string() +
                                       "' mesh " + q(cm.scad.filename()) + " -o " + q(run) + " 2>&1");
      INFO(r.output);
      REQUIRE(r.exit_code == 0);
    }
    const auto names = files_of(a);
    CHECK(names == files_of(b));
    CHECK(names.count("timings.json") == 1);
    CHECK(names.size() == 8);  // the marker, six outputs, timings.json
    for (const std::string& f : names) {
      if (f == "timings.json") continue;
      INFO("file " << f);
      const std::string bytes = test::read_bytes(a / f);
      CHECK_FALSE(bytes.empty());
      CHECK(bytes == test::read_bytes(b / f));
    }
    // No folder of this machine in any file (the model is named as given), no timings in the report.
    for (const std::string& f : names) {
      INFO("file " << f);
      const std::string bytes = test::read_bytes(a / f);
      CHECK(bytes.find(dir.path().string()) == std::string::npos);
      CHECK(bytes.find(cm.scad.parent_path().string()) == std::string::npos);
    }
    const std::string report_text = test::read_bytes(a / "report.json");
    const nlohmann::json report = nlohmann::json::parse(report_text);
    CHECK(report.at("model") == cm.scad.filename().string());
    CHECK_FALSE(report.contains("timings_s"));
    CHECK(nlohmann::json::parse(test::read_bytes(a / "timings.json")).at("total_s").get<double>() > 0);
    // Golden counts.
    const nlohmann::json golden =
        nlohmann::json::parse(std::ifstream(cm.scad.parent_path() / (cm.name + ".expected.json"))).at("mesh");
    CHECK(report.at("elements").at("CHEXA").get<long>() == golden.at("hexes").get<long>());
    // The general parts' residual cells: their pyramids and tets (none elsewhere).
    CHECK(report.at("elements").at("CPYRAM").get<long>() == golden.value("pyramids", 0L));
    CHECK(report.at("elements").at("CTETRA").get<long>() == golden.value("tets", 0L));
    CHECK(report.at("nodes").get<long>() == golden.at("nodes").get<long>());
    CHECK(std::abs(report.at("quality").at("scaled_jacobian_min").get<double>() -
                   golden.at("scaled_jacobian_min").get<double>()) <= 1e-6);
  }
}
