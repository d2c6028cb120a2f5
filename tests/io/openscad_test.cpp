// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/openscad.h"

#include <stdlib.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <fstream>
#include <iterator>
#include <optional>

#include "kernel/error.h"
#include "tests/support/test_paths.h"

namespace {

using vtm::io::load_model;
using vtm::io::Override;
using vtm::io::parse_override;

std::filesystem::path write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Reference FNV-1a 64, written out independently of the implementation under test.
std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// Points TMPDIR at `dir` for the scope; restores it after.
class ScopedTmpdir {
 public:
  explicit ScopedTmpdir(const std::filesystem::path& dir) {
    if (const char* old = ::getenv("TMPDIR")) old_ = old;
    ::setenv("TMPDIR", dir.c_str(), 1);
  }
  ~ScopedTmpdir() {
    if (old_) {
      ::setenv("TMPDIR", old_->c_str(), 1);
    } else {
      ::unsetenv("TMPDIR");
    }
  }
  ScopedTmpdir(const ScopedTmpdir&) = delete;
  ScopedTmpdir& operator=(const ScopedTmpdir&) = delete;

 private:
  std::optional<std::string> old_;
};

const std::filesystem::path l_bracket = vtm::test::models_dir() / "l_bracket.scad";

}  // namespace

TEST_CASE("io/openscad: parse_override", "[io][unit]") {
  CHECK(parse_override("t=6") == Override{"t", "6"});
  CHECK(parse_override(" label = \"a=b\" ") == Override{"label", "\"a=b\""});
  CHECK(parse_override("$fn=64") == Override{"$fn", "64"});
  CHECK(parse_override("v=[1, 2]") == Override{"v", "[1, 2]"});
  for (const char* bad : {"t", "=6", "t=", "t==6", "2t=1", "a b=1", "t-x=1", ""}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_override(bad), vtm::InputError);
  }
  CHECK_THROWS_WITH(parse_override("thickness"),
                    Catch::Contains("thickness") && Catch::Contains("NAME=VALUE"));
}

TEST_CASE("io/openscad: the L-bracket evaluates to its CSG tree", "[io][unit]") {
  const auto m = load_model(l_bracket, {});
  CHECK(m.path == l_bracket);
  CHECK(m.overrides.empty());
  CHECK(m.warnings.empty());
  CHECK(m.csg_text.find("difference()") != std::string::npos);
  CHECK(m.csg_text.find("cube(size = [100, 40, 5], center = false);") != std::string::npos);
  CHECK(m.csg_text.find("cube(size = [5, 40, 80], center = false);") != std::string::npos);
  CHECK(m.csg_text.find(
            "cylinder($fn = 32, $fa = 12, $fs = 2, h = 7, r1 = 5, r2 = 5, center = false);") !=
        std::string::npos);
  CHECK(m.source_hash == fnv1a64(read_bytes(l_bracket)));
  CHECK(load_model(l_bracket, {}).source_hash == m.source_hash);  // stable

  const auto thick = load_model(l_bracket, {{"t", "6"}, {"hole", "false"}});
  CHECK(thick.csg_text.find("cube(size = [100, 40, 6], center = false);") != std::string::npos);
  CHECK(thick.csg_text.find("cylinder(") == std::string::npos);
  CHECK(thick.source_hash == fnv1a64(read_bytes(l_bracket) + "hole=false" + "t=6"));
  CHECK(thick.source_hash != m.source_hash);
  CHECK(thick.overrides == std::vector<Override>{{"t", "6"}, {"hole", "false"}});
  // The order of the -D options does not change the hash; their values do.
  CHECK(load_model(l_bracket, {{"hole", "false"}, {"t", "6"}}).source_hash == thick.source_hash);
  CHECK(load_model(l_bracket, {{"t", "6.5"}, {"hole", "false"}}).source_hash != thick.source_hash);
}

TEST_CASE("io/openscad: string overrides and special variables pass through", "[io][unit]") {
  vtm::test::TempDir tmp;
  const auto scad = write_file(tmp.path() / "shape.scad",
                               "shape = \"cube\"; // [cube, sphere]\n"
                               "if (shape == \"cube\") cube(2); else sphere(1);\n");
  CHECK(load_model(scad, {}).csg_text.find("cube(size = [2, 2, 2]") != std::string::npos);
  const auto sphere = load_model(scad, {{"shape", "\"sphere\""}, {"$fn", "12"}});
  CHECK(sphere.csg_text.find("sphere($fn = 12, $fa = 12, $fs = 2, r = 1);") != std::string::npos);
  // Unquoted, OpenSCAD would read the value as an (unknown) variable, warn, and mesh another
  // part: the value must be a quoted string like the default (io::check_value).
  CHECK_THROWS_AS(load_model(scad, {{"shape", "sphere"}}), vtm::InputError);
  CHECK_THROWS_WITH(load_model(scad, {{"shape", "sphere"}}),
                    Catch::Contains(scad.string()) && Catch::Contains("'shape' is a string") &&
                        Catch::Contains("quoted string"));
  // Not among the Customizer options: allowed, with a warning naming them.
  const auto other = load_model(scad, {{"shape", "\"cylinder\""}});
  REQUIRE_FALSE(other.warnings.empty());
  CHECK_THAT(other.warnings[0], Catch::Contains("not among the Customizer options [cube, sphere]"));
}

TEST_CASE("io/openscad: a -D value must fit its parameter's kind, out of range warns", "[io][unit]") {
  vtm::test::TempDir tmp;
  const auto scad = write_file(tmp.path() / "kinds.scad",
                               "t = 5; // [2:0.5:10]\nholes = true;\nsize = [1, 2];\nk = 2 * 3;\n"
                               "cube([t, size[1], k]);\n");
  vtm::test::TempDir scratch;
  {
    const ScopedTmpdir scoped(scratch.path());  // refused before OpenSCAD runs
    CHECK_THROWS_WITH(load_model(scad, {{"t", "abc"}}),
                      Catch::Contains(scad.string()) && Catch::Contains("-D t=abc") && Catch::Contains("a number"));
    CHECK_THROWS_WITH(load_model(scad, {{"holes", "1"}}), Catch::Contains("true or false"));
    CHECK_THROWS_WITH(load_model(scad, {{"size", "3"}}), Catch::Contains("a vector"));
    CHECK_THROWS_WITH(load_model(scad, {{"t", "\"5\""}}), Catch::Contains("'t' is a number"));
  }
  CHECK(std::filesystem::is_empty(scratch.path()));
  CHECK(load_model(scad, {{"t", "6"}, {"holes", "false"}, {"size", "[3, 4]"}, {"k", "t + 1"}}).warnings.empty());
  const auto big = load_model(scad, {{"t", "12"}});
  REQUIRE(big.warnings.size() == 1);
  CHECK_THAT(big.warnings[0], Catch::Contains("t=12") && Catch::Contains("outside the Customizer range [2:0.5:10]"));
  CHECK(load_model(scad, {{"t", "-3"}}).warnings.size() == 1);
}

TEST_CASE("io/openscad: an unknown override lists the names the model assigns", "[io][unit]") {
  vtm::test::TempDir tmp;
  {
    const ScopedTmpdir scoped(tmp.path());  // no OpenSCAD run: not even a temporary folder
    CHECK_THROWS_AS(load_model(l_bracket, {{"thickness", "6"}}), vtm::InputError);
    CHECK_THROWS_WITH(
        load_model(l_bracket, {{"thickness", "6"}}),
        Catch::Contains(l_bracket.string()) && Catch::Contains("thickness") &&
            Catch::Contains("it assigns: leg1, leg2, width, t, hole, hole_d, fn, eps"));
    CHECK_THROWS_WITH(load_model(l_bracket, {{"t", "6"}, {"t", "7"}}),
                      Catch::Contains("given twice"));
  }
  CHECK(std::filesystem::is_empty(tmp.path()));
  const auto none = write_file(tmp.path() / "none.scad", "cube(1);\n");
  CHECK_THROWS_WITH(load_model(none, {{"a", "1"}}), Catch::Contains("it assigns none"));
}

TEST_CASE("io/openscad: OpenSCAD's errors are passed on with the file name", "[io][unit]") {
  vtm::test::TempDir tmp;
  const auto broken = write_file(tmp.path() / "broken.scad", "a = 1;\ncube(a\n");
  CHECK_THROWS_AS(load_model(broken, {}), vtm::InputError);
  CHECK_THROWS_WITH(load_model(broken, {}),
                    Catch::StartsWith(broken.string() + ": OpenSCAD failed: ") &&
                        Catch::Contains("Parser error: syntax error") && Catch::Contains("line 4"));

  // A bad -D value of an expression parameter is a syntax error past the end of the file.
  const auto ok = write_file(tmp.path() / "ok.scad", "a = 1 + 0;\ncube(a);\n");
  CHECK_THROWS_WITH(load_model(ok, {{"a", "1+"}}),
                    Catch::Contains("syntax error") && Catch::Contains("past the end of the file"));

  // Runtime errors exit 0 in OpenSCAD 2021; they still fail the load.
  const auto assert_fails =
      write_file(tmp.path() / "assert.scad", "a = 1;\nassert(a > 2, \"a too small\");\ncube(a);\n");
  CHECK_THROWS_WITH(load_model(assert_fails, {}),
                    Catch::Contains("OpenSCAD failed") && Catch::Contains("a too small"));

  const auto empty = write_file(tmp.path() / "empty.scad", "a = 1;\nif (a > 2) cube(a);\n");
  CHECK_THROWS_WITH(load_model(empty, {}),
                    Catch::Contains(empty.string()) && Catch::Contains("no top-level geometry"));
  const auto empty_module = write_file(tmp.path() / "empty_module.scad", "module m() {}\nm();\n");
  CHECK_THROWS_WITH(load_model(empty_module, {}), Catch::Contains("no top-level geometry"));
}

TEST_CASE("io/openscad: .csg input, missing files and other extensions", "[io][unit]") {
  vtm::test::TempDir tmp;
  const auto csg = write_file(tmp.path() / "a.csg", "cube(size = [1, 2, 3], center = false);\n");
  const auto m = load_model(csg, {});
  CHECK(m.csg_text == "cube(size = [1, 2, 3], center = false);\n");
  CHECK(m.source_hash == fnv1a64(m.csg_text));
  CHECK(m.warnings.empty());
  // FNV-1a 64 test vectors.
  CHECK(vtm::io::model_source_hash("", {}) == "cbf29ce484222325");
  CHECK(vtm::io::model_source_hash("a", {}) == "af63dc4c8601ec8c");
  CHECK(vtm::io::model_source_hash("foo", {{"b", "ar"}}) == fnv1a64("foob=ar"));
  CHECK_THROWS_WITH(
      load_model(csg, {{"t", "1"}}),
      Catch::Contains(csg.string()) && Catch::Contains(".csg file is already evaluated"));

  const auto missing = tmp.path() / "missing.scad";
  CHECK_THROWS_AS(load_model(missing, {}), vtm::InputError);
  CHECK_THROWS_WITH(load_model(missing, {}),
                    Catch::Contains(missing.string()) && Catch::Contains("no such file"));
  std::filesystem::create_directory(tmp.path() / "dir.scad");
  CHECK_THROWS_WITH(load_model(tmp.path() / "dir.scad", {}), Catch::Contains("is a directory"));
  const auto stl = write_file(tmp.path() / "part.stl", "solid x\nendsolid x\n");
  CHECK_THROWS_WITH(load_model(stl, {}),
                    Catch::Contains(stl.string()) && Catch::Contains("'.stl'"));
  const auto blank = write_file(tmp.path() / "blank.csg", "\n");
  CHECK_THROWS_WITH(load_model(blank, {}), Catch::Contains("no top-level geometry"));
}

TEST_CASE("io/openscad: a missing openscad is an IoError that points to setup", "[io][unit]") {
  const vtm::io::LoadOptions options{.openscad = "vtm-no-such-openscad"};
  CHECK_THROWS_AS(load_model(l_bracket, {}, options), vtm::IoError);
  CHECK_THROWS_WITH(load_model(l_bracket, {}, options),
                    Catch::Contains("not found on PATH") && Catch::Contains("scripts/setup"));
}

TEST_CASE("io/openscad: the temporary folder is removed on success and failure", "[io][unit]") {
  vtm::test::TempDir tmp;
  vtm::test::TempDir models;
  const auto broken = write_file(models.path() / "broken.scad", "cube(\n");
  {
    const ScopedTmpdir scoped(tmp.path());
    REQUIRE(std::filesystem::temp_directory_path() == tmp.path());
    CHECK_NOTHROW(load_model(l_bracket, {{"hole", "false"}}));
    CHECK_THROWS_AS(load_model(broken, {}), vtm::InputError);
    CHECK_THROWS_AS(load_model(l_bracket, {}, {.openscad = "vtm-no-such-openscad"}), vtm::IoError);
  }
  CHECK(std::filesystem::is_empty(tmp.path()));
}

TEST_CASE("io/openscad: every model of the corpus evaluates without warnings", "[io][golden]") {
  std::vector<std::filesystem::path> models;
  for (const auto& entry : std::filesystem::directory_iterator(vtm::test::models_dir())) {
    if (entry.path().extension() == ".scad") models.push_back(entry.path());
  }
  std::sort(models.begin(), models.end());
  REQUIRE(models.size() >= 8);
  for (const auto& scad : models) {
    INFO(scad.string());
    const auto m = load_model(scad, {});
    CHECK(m.warnings.empty());
    // A solid primitive in the CSG (the stepped shaft has no cube).
    CHECK((m.csg_text.find("cube(") != std::string::npos || m.csg_text.find("cylinder(") != std::string::npos));
  }
}
