// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/scad_params.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "kernel/error.h"
#include "tests/support/test_paths.h"

namespace {

using vtm::io::ModelParameter;
using vtm::io::parse_parameters;
using vtm::io::Range;

std::vector<std::string> names_of(const std::vector<ModelParameter>& params) {
  std::vector<std::string> names;
  for (const ModelParameter& p : params) names.push_back(p.name);
  return names;
}

const ModelParameter& find(const std::vector<ModelParameter>& params, const std::string& name) {
  for (const ModelParameter& p : params) {
    if (p.name == name) return p;
  }
  FAIL("no parameter " << name);
  throw;
}

// One line of a model's expected parameter table.
struct Row {
  std::string name, value, kind, group;
  std::optional<Range> range;
};

void check_table(const std::string& model, const std::vector<Row>& rows) {
  INFO(model);
  const auto params = vtm::io::read_parameters(vtm::test::models_dir() / (model + ".scad"));
  REQUIRE(params.size() == rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    INFO(rows[i].name);
    CHECK(params[i].name == rows[i].name);
    CHECK(params[i].default_value == rows[i].value);
    CHECK(params[i].kind == rows[i].kind);
    CHECK(params[i].group == rows[i].group);
    CHECK(params[i].range == rows[i].range);
    CHECK(params[i].options.empty());
    if (params[i].group != "Hidden") CHECK_FALSE(params[i].description.empty());
  }
}

}  // namespace

TEST_CASE("io/scad_params: ranges, options, groups and descriptions", "[io][unit]") {
  const auto params = parse_parameters(
      "// Header comment, not a description: a blank line follows.\n"
      "\n"
      "// Wall thickness\n"
      "t = 5; // [2:0.5:10]\n"
      "len = 100; // [50:200]\n"
      "maxonly = 3; // [50]\n"
      "/* [Options] */\n"
      "size = 10; // [10:Small, 20:Large]\n"
      "shape = \"box\"; // [box, disc, ring]\n"
      "flag = true; // [true, false]\n"
      "plain = -2.5e1; // just a note\n"
      "/* [ Hidden ] */\n"
      "eps = 1;\n");
  REQUIRE(names_of(params) ==
          std::vector<std::string>{"t", "len", "maxonly", "size", "shape", "flag", "plain", "eps"});
  const auto& t = find(params, "t");
  CHECK(t.range == Range{2, 0.5, 10});
  CHECK(t.kind == "number");
  CHECK(t.default_value == "5");
  CHECK(t.description == "Wall thickness");
  CHECK(t.group.empty());
  CHECK(t.line == 4);
  CHECK(find(params, "len").range == Range{50, 0, 200});
  CHECK(find(params, "len").description.empty());
  CHECK(find(params, "maxonly").range == Range{0, 0, 50});
  CHECK(find(params, "size").options == std::vector<std::string>{"10", "20"});
  CHECK_FALSE(find(params, "size").range.has_value());
  CHECK(find(params, "size").group == "Options");
  CHECK(find(params, "shape").options == std::vector<std::string>{"box", "disc", "ring"});
  CHECK(find(params, "shape").kind == "string");
  CHECK(find(params, "flag").kind == "bool");
  CHECK(find(params, "flag").options == std::vector<std::string>{"true", "false"});
  CHECK(find(params, "plain").kind == "number");
  CHECK(find(params, "plain").default_value == "-2.5e1");
  CHECK_FALSE(find(params, "plain").range.has_value());
  CHECK(find(params, "plain").options.empty());
  CHECK(find(params, "eps").group == "Hidden");
  CHECK(find(params, "eps").line == 13);
}

TEST_CASE("io/scad_params: only top-level assignments count", "[io][unit]") {
  const auto params = parse_parameters(
      "include <MCAD/units.scad>\n"
      "use <lib//odd.scad>\n"
      "a = 1;\n"
      "module m(x = 2) { b = 3; cube(x); }\n"
      "module n() cube(c = 4);\n"
      "function f(x) = x * 2;\n"
      "function g(y) = let(z = y) z;\n"
      "s = \"semi; {brace} // not a comment \\\" still = string\";\n"
      "/* d = 5; */\n"
      "// e = 6;\n"
      "if (a == 1) { h = 7; translate([0, 0, 1]) cube(1); } else { i = 8; }\n"
      "for (j = [0:2]) translate([j, 0, 0]) cube(1);\n"
      "v = [1,\n"
      "     2, /* two */ 3];\n"
      "w = a == 1 ? f(a) : 0;\n"
      "$fn = 32;\n"
      "k = function (x) x + 1;\n");
  CHECK(names_of(params) == std::vector<std::string>{"a", "s", "v", "w", "$fn", "k"});
  CHECK(find(params, "s").kind == "string");
  CHECK(find(params, "s").default_value ==
        "\"semi; {brace} // not a comment \\\" still = string\"");
  CHECK(find(params, "v").kind == "vector");
  CHECK(find(params, "v").default_value == "[1, 2, 3]");
  CHECK(find(params, "v").line == 13);
  CHECK(find(params, "w").kind == "expression");
  CHECK(find(params, "w").default_value == "a == 1 ? f(a) : 0");
  CHECK(find(params, "k").kind == "expression");
}

TEST_CASE("io/scad_params: kinds, reassignment and broken input", "[io][unit]") {
  const auto params = parse_parameters(
      "n = 3;\nb = false;\nstr = \"x\";\nvec = [1, [2, 3]];\nnot_vec = [1] + [2];\n"
      "expr = PI * 2;\nn = 4; // [1:1:8]\nunterminated = (1 + \n");
  REQUIRE(names_of(params) ==
          std::vector<std::string>{"n", "b", "str", "vec", "not_vec", "expr", "unterminated"});
  CHECK(find(params, "b").kind == "bool");
  CHECK(find(params, "str").kind == "string");
  CHECK(find(params, "vec").kind == "vector");
  CHECK(find(params, "not_vec").kind == "expression");
  CHECK(find(params, "expr").kind == "expression");
  // The last assignment wins, at the first one's position (as OpenSCAD evaluates it).
  CHECK(find(params, "n").default_value == "4");
  CHECK(find(params, "n").line == 7);
  CHECK(find(params, "n").range == Range{1, 1, 8});
  CHECK(find(params, "unterminated").default_value == "(1 +");
  CHECK(parse_parameters("").empty());
  CHECK(parse_parameters("/* never closed\na = 1;").empty());
  CHECK(parse_parameters("cube(1);\n").empty());
}

TEST_CASE("io/scad_params: value_kind and check_value", "[io][unit]") {
  using vtm::io::check_value;
  using vtm::io::value_kind;
  CHECK(value_kind("5") == "number");
  CHECK(value_kind("-2.5e3") == "number");
  CHECK(value_kind("true") == "bool");
  CHECK(value_kind("\"a;b\"") == "string");
  CHECK(value_kind("[1, [2, 3]]") == "vector");
  CHECK(value_kind("abc") == "expression");
  CHECK(value_kind("1; cube(3)") == "expression");  // not one value
  const auto params = parse_parameters("t = 5; // [2:0.5:10]\nn = 3; // [2, 3, 4]\ne = t * 2;\ns = \"x\";\n");
  CHECK(check_value(find(params, "t"), "7").error.empty());
  CHECK(check_value(find(params, "t"), "7").warning.empty());
  CHECK_THAT(check_value(find(params, "t"), "abc").error, Catch::Contains("'t' is a number") && Catch::Contains("-D t=5"));
  CHECK_THAT(check_value(find(params, "t"), "10.5").warning, Catch::Contains("[2:0.5:10]"));
  CHECK_THAT(check_value(find(params, "t"), "- 1").warning, Catch::Contains("outside"));
  CHECK(check_value(find(params, "n"), "4").warning.empty());
  CHECK(check_value(find(params, "n"), "4.0").warning.empty());
  CHECK_THAT(check_value(find(params, "n"), "5").warning, Catch::Contains("options [2, 3, 4]"));
  CHECK(check_value(find(params, "e"), "whatever(1)").error.empty());  // an expression takes anything
  CHECK_THAT(check_value(find(params, "s"), "x").error, Catch::Contains("quoted string"));
}

TEST_CASE("io/scad_params: read_parameters names the file it cannot read", "[io][unit]") {
  vtm::test::TempDir tmp;
  const auto missing = tmp.path() / "nope.scad";
  CHECK_THROWS_AS(vtm::io::read_parameters(missing), vtm::InputError);
  CHECK_THROWS_WITH(vtm::io::read_parameters(missing),
                    Catch::Contains(missing.string()) && Catch::Contains("no such file"));
  CHECK_THROWS_WITH(vtm::io::read_parameters(tmp.path()), Catch::Contains("is a directory"));
  std::ofstream(tmp.path() / "empty.scad").flush();
  CHECK(vtm::io::read_parameters(tmp.path() / "empty.scad").empty());
}

TEST_CASE("io/scad_params: parameter tables of the model corpus", "[io][unit]") {
  const std::string H = "Hidden";
  const std::optional<Range> none;
  check_table("l_bracket", {{"leg1", "100", "number", "Legs", Range{50, 1, 200}},
                            {"leg2", "80", "number", "Legs", Range{30, 1, 150}},
                            {"width", "40", "number", "Legs", Range{20, 1, 80}},
                            {"t", "5", "number", "Legs", Range{2, 0.5, 10}},
                            {"hole", "true", "bool", "Hole", none},
                            {"hole_d", "10", "number", "Hole", Range{4, 0.5, 12}},
                            {"fn", "32", "number", H, none},
                            {"eps", "1", "number", H, none}});
  check_table("t_section",
              {{"length", "200", "number", "Section", Range{100, 10, 400}},
               {"flange_w", "60", "number", "Section", Range{30, 1, 120}},
               {"flange_t", "5", "number", "Section", Range{2, 0.5, 10}},
               {"web_h", "60", "number", "Section", Range{20, 1, 120}},
               {"web_t", "5", "number", "Section", Range{2, 0.5, 10}},
               {"flange_holes", "false", "bool", "Holes", none},
               {"hole_count", "3", "number", "Holes", Range{1, 1, 6}},
               {"hole_d", "8", "number", "Holes", Range{3, 0.5, 8}},
               {"fn", "32", "number", H, none},
               {"eps", "1", "number", H, none},
               {"overhang", "(flange_w - web_t) / 2", "expression", H, none},
               {"row_y", "[overhang / 2, flange_w - overhang / 2]", "vector", H, none}});
  check_table("u_channel",
              {{"length", "150", "number", "Channel", Range{120, 5, 300}},
               {"width", "60", "number", "Channel", Range{50, 1, 120}},
               {"height", "40", "number", "Channel", Range{20, 1, 80}},
               {"t", "5", "number", "Channel", Range{3, 0.5, 8}},
               {"pocket", "true", "bool", "Pocket", none},
               {"pocket_through", "false", "bool", "Pocket", none},
               {"pocket_l", "80", "number", "Pocket", Range{20, 1, 100}},
               {"pocket_w", "24", "number", "Pocket", Range{10, 1, 28}},
               {"pocket_depth", "2", "number", "Pocket", Range{1, 0.5, 2.5}},
               {"eps", "1", "number", H, none},
               {"depth", "pocket_through ? t + eps : pocket_depth", "expression", H, none}});
  check_table("plate_bosses", {{"length", "120", "number", "Plate", Range{80, 5, 200}},
                               {"width", "80", "number", "Plate", Range{40, 5, 150}},
                               {"t", "5", "number", "Plate", Range{3, 0.5, 10}},
                               {"boss_count", "4", "number", "Bosses", Range{1, 1, 6}},
                               {"boss_d", "12", "number", "Bosses", Range{8, 1, 12}},
                               {"boss_h", "10", "number", "Bosses", Range{3, 1, 25}},
                               {"boss_hole", "true", "bool", "Bosses", none},
                               {"hole_d", "5", "number", "Bosses", Range{2, 0.5, 6}},
                               {"fn", "32", "number", H, none},
                               {"eps", "1", "number", H, none}});
}

TEST_CASE("io/scad_params: expected.json lists each model's visible parameters", "[io][unit]") {
  for (const char* model : {"l_bracket", "t_section", "u_channel", "plate_bosses", "rib",
                            "z_section", "box_stiffened", "angle_gusset"}) {
    INFO(model);
    std::ifstream in(vtm::test::models_dir() / (std::string(model) + ".expected.json"));
    REQUIRE(in);
    const auto expected = nlohmann::json::parse(in);
    std::map<std::string, std::string> from_json, from_scad;
    for (const auto& [name, value] : expected.at("parameters").items())
      from_json[name] = value.dump();
    for (const auto& p :
         vtm::io::read_parameters(vtm::test::models_dir() / (std::string(model) + ".scad"))) {
      if (p.group == "Hidden") continue;
      CHECK((p.range.has_value() || p.kind == "bool"));
      from_scad[p.name] = p.default_value;
    }
    CHECK(from_json == from_scad);
  }
}
