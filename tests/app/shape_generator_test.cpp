// SPDX-License-Identifier: AGPL-3.0-or-later
// The random part generator (tests/support/shape_generator.h): deterministic, varied, and
// writing parts that OpenSCAD and vtmesh read as one solid.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "tests/support/shape_generator.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

TEST_CASE("app/shape_generator: a seed gives one text, other seeds others", "[app][unit]") {
  CHECK(test::random_part(42).to_scad() == test::random_part(42).to_scad());
  std::set<std::string> texts;
  for (std::uint64_t s = 1; s <= 200; ++s) texts.insert(test::random_part(s).to_scad());
  CHECK(texts.size() == 200);
  CHECK(test::campaign_seed(7, 3) == 7000024);
  // The mapping of mt19937_64 to ranges is ours: these values hold on every platform (a
  // std:: distribution, or any change of the drawing order, changes them).
  const auto p = test::random_part(1);
  CHECK(fmt::format("{:.2f} {:.2f} {:.2f} {}", p.length, p.width, p.thickness, p.normal) == "120.23 31.14 3.65 z");
  CHECK_THROWS(test::random_part(1, {.max_features = 0}));
}

TEST_CASE("app/shape_generator: every feature kind and relation appears over 200 seeds", "[app][unit]") {
  std::map<std::string, int> seen;
  for (std::uint64_t s = 1; s <= 200; ++s)
    for (const std::string& t : test::random_part(s).tags) ++seen[t];
  std::vector<std::string> wanted = test::feature_kinds();
  for (const auto& r : test::feature_relations()) wanted.push_back(r);
  for (const char* n : {"normal_x", "normal_y", "normal_z"}) wanted.emplace_back(n);
  for (const std::string& w : wanted) {
    INFO(w);
    CHECK(seen[w] > 0);
  }
  for (const auto& [tag, n] : seen) {
    INFO(tag);
    CHECK(std::find(wanted.begin(), wanted.end(), tag) != wanted.end());  // no tag outside the catalogue
  }
}

TEST_CASE("app/shape_generator: the text uses the allowed statements and two-decimal numbers", "[app][unit]") {
  const std::regex word(R"(([A-Za-z_]+)\s*\()");
  const std::regex number(R"((^|[^\w.$])(-?\d+(\.\d+)?))");
  const std::set<std::string> allowed = {"union", "difference", "translate", "rotate", "cube", "cylinder",
                                         "linear_extrude", "polygon"};
  for (std::uint64_t s = 1; s <= 100; ++s) {
    const std::string text = test::random_part(s).to_scad();
    INFO("seed " << s << "\n" << text);
    int depth = 0;
    for (char c : text) depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    CHECK(depth == 0);
    CHECK(text.find("-0.00") == std::string::npos);
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      const std::string code = line.substr(0, line.find("//"));
      for (std::sregex_iterator it(code.begin(), code.end(), word), end; it != end; ++it)
        CHECK(allowed.count((*it)[1].str()) == 1);
      for (std::sregex_iterator it(code.begin(), code.end(), number), end; it != end; ++it) {
        const std::string n = (*it)[2].str();
        const bool integer_slot = code.find("$fn = " + n) != std::string::npos || code.find("rotate([") != std::string::npos;
        if (!integer_slot) CHECK(std::regex_match(n, std::regex(R"(-?\d+\.\d\d)")));
      }
    }
  }
}

TEST_CASE("app/shape_generator: parts are one solid of one shell (vtmesh inspect)", "[app][property]") {
  test::TempDir tmp("vtm-shapes");
  for (std::uint64_t s = 1; s <= 40; ++s) {
    const fs::path file = tmp.path() / fmt::format("part_{}.scad", s);
    const std::string text = test::random_part(s).to_scad();
    std::ofstream(file) << text;
    const auto r = test::run_command("'" + test::vtmesh_binary().string() + "' inspect '" + file.string() + "' --json");
    INFO("seed " << s << "\n" << text << "\n" << r.output.substr(0, 400));
    REQUIRE(r.exit_code == 0);
    const auto begin = r.output.find('{'), end = r.output.rfind('}');
    REQUIRE(begin < end);
    const auto topo = nlohmann::json::parse(r.output.substr(begin, end - begin + 1)).at("design_topology");
    CHECK(topo.at("bodies") == 1);
    CHECK(topo.at("shells") == 1);
  }
}
