// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/cds_store.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <functional>
#include <iterator>

#include "kernel/error.h"
#include "tests/support/fixtures.h"
#include "tests/support/test_paths.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;
using vt::EntityId;

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// Runs SQL on a database with Debian's python3 (an independent SQLite client).
void run_sql(const fs::path& db, const std::string& sql) {
  REQUIRE_FALSE(test::python3().empty());
  const fs::path script = db.parent_path() / "run_sql.py";
  const fs::path sql_file = db.parent_path() / "run_sql.sql";
  write_bytes(script,
              "import sqlite3, sys\n"
              "c = sqlite3.connect(sys.argv[1], isolation_level=None)\n"
              "c.executescript(open(sys.argv[2]).read())\n"
              "c.close()\n");
  write_bytes(sql_file, sql);
  const auto r = test::run_command(test::python3() + " '" + script.string() + "' '" +
                                   db.string() + "' '" + sql_file.string() + "'");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
}

vt::Entity analysis_face(std::uint32_t id, std::string name) {
  vt::FaceGeometry g{0.5, {1, 0.25, 0.5}, kernel::Plane{{1, 0, 0}, {1, 0, 0}}, {"cube0:xmax"},
                     {{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}}, {{0, 1, 2}}}};
  return {EntityId(id), vt::EntityType::Face, std::move(name), vt::Kind::Subset,
          vt::Origin::Analysis, g};
}

// make_cds of the unit cube plus a row in every relation: a face split by a parasite edge,
// an orphan edge, every surface kind, typed recipe values, collectors and awkward numbers.
vt::Cds sample_cds() {
  vt::Cds cds = vt::make_cds(test::unit_cube_model(), "sha256:0123abcd");
  cds.parameters = {{"t", "5"}, {"$fn", "32"}};
  cds.reasoners = {"thin_sheet", "long_slender"};
  auto& e = cds.entities;
  std::get<vt::VertexGeometry>(e[0].geometry).point = {0.1, 4.9e-324, -1e300};
  std::get<vt::FaceGeometry>(e[27].geometry).surface = kernel::Cylinder{{0, 0, 0}, {0, 0, 1}, 2.5};
  std::get<vt::FaceGeometry>(e[28].geometry).surface = kernel::Cone{{0, 0, 1}, {0, 0, -1}, 0.3};
  std::get<vt::FaceGeometry>(e[29].geometry).surface = kernel::Sphere{{0.5, 0.5, 0.5}, 1.0 / 3};
  std::get<vt::FaceGeometry>(e[30].geometry).surface = kernel::Torus{{0, 0, 0}, {0, 1, 0}, 4, 1};
  std::get<vt::FaceGeometry>(e[31].geometry).surface = kernel::FreeForm{};
  e[33].name = "würfel 'cube0'";
  e.push_back({EntityId(35), vt::EntityType::Edge, "split:xmax", vt::Kind::Parasite,
               vt::Origin::Analysis,
               vt::EdgeGeometry{EntityId(2), EntityId(8), {1, 0.5, 0.5}, 1.4142135623730951,
                                {{1, 0, 0}, {1, 0.5, 0.5}, {1, 1, 1}}}});
  e.push_back(analysis_face(36, "cube0:xmax#1"));
  e.push_back(analysis_face(37, "cube0:xmax#2"));
  e.push_back({EntityId(38), vt::EntityType::Edge, "", vt::Kind::Orphan, vt::Origin::Analysis,
               vt::EdgeGeometry{EntityId(1), EntityId(8), {0.5, 0.5, 0.5}, 1.7320508075688772,
                                {}}});
  // Analysis indices after the cube's 12 edges and 6 faces; ids 39 and 40 were issued to
  // entities that are gone since: they are never given out again.
  e[34].analysis_index = 12;
  e[35].analysis_index = 6;
  e[36].analysis_index = 7;
  e[37].analysis_index = 13;
  cds.last_id = 40;
  cds.analysis_topology.push_back({EntityId(35), EntityId(2), -1, vt::Role::Start, 0});
  cds.analysis_topology.push_back({EntityId(35), EntityId(8), +1, vt::Role::End, 1});
  cds.analysis_topology.push_back({EntityId(38), EntityId(1), -1, vt::Role::Start, 0});
  cds.analysis_topology.push_back({EntityId(38), EntityId(8), +1, vt::Role::End, 1});
  cds.vt_relation = {{1, vt::VtOperation::SplitFace, EntityId(35), EntityId(28), +1},
                     {1, vt::VtOperation::SplitFace, EntityId(36), EntityId(28), +1},
                     {1, vt::VtOperation::SplitFace, EntityId(37), EntityId(28), -1},
                     {2, vt::VtOperation::SplitBody, EntityId(38), EntityId(), +1}};
  cds.recipe = {{EntityId(9), "divisions", std::int64_t{8}},
                {EntityId(9), "goal", std::string("hard")},
                {EntityId(34), "strategy", std::string("sweep")},
                {EntityId(34), "target_size", 0.25},
                {EntityId(35), "divisions", std::int64_t{1} << 40},
                {EntityId(35), "weight", 3.0}};
  cds.collectors = {{EntityId(34), 1, 1, 100, 100, {1, 2, 7, 4000000000u}}, {EntityId(36), 2, 0, 0, 0, {}}};
  cds.bands = {{EntityId(34), 0, 0, 0.1, 1}, {EntityId(34), 1, 0.1, 1.0 / 3, 7}};
  cds.size = 0.1 + 0.2;  // not a short decimal: it must read back exactly
  cds.files = {{"interfaces.bdf", "0123456789abcdef"}, {"mesh.bdf", "fedcba9876543210"}};
  return vt::sorted(std::move(cds));
}

void check_same(const vt::Cds& a, const vt::Cds& b) {
  CHECK(a.schema_version == b.schema_version);
  CHECK(a.source_hash == b.source_hash);
  CHECK(a.last_id == b.last_id);
  CHECK(a.parameters == b.parameters);
  CHECK(a.reasoners == b.reasoners);
  CHECK(a.entities == b.entities);
  CHECK(a.design_topology == b.design_topology);
  CHECK(a.analysis_topology == b.analysis_topology);
  CHECK(a.vt_relation == b.vt_relation);
  CHECK(a.recipe == b.recipe);
  CHECK(a.collectors == b.collectors);
  CHECK(a.files == b.files);
  CHECK(a == b);
}

template <class Error>
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  FAIL("no exception of the expected type was thrown");
  return {};
}

}  // namespace

TEST_CASE("io/cds_store: write then read is the identity", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const vt::Cds sample = sample_cds();
  INFO(joined(vt::check_valid(sample)));
  REQUIRE(vt::check_valid(sample).empty());
  for (const vt::Cds& cds : {sample, vt::make_cds(test::unit_cube_model(), ""), vt::Cds{}}) {
    const fs::path file = dir.path() / "cds.sqlite";
    write_cds(file, cds);
    check_same(read_cds(file), cds);
  }
  CHECK_FALSE(fs::exists(dir.path() / "cds.sqlite.tmp"));
}

TEST_CASE("io/cds_store: recipe values keep their type", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const fs::path file = dir.path() / "cds.sqlite";
  write_cds(file, sample_cds());
  const vt::Cds back = read_cds(file);
  REQUIRE(back.recipe.size() == 6);
  CHECK(std::get<std::int64_t>(back.recipe[0].value) == 8);
  CHECK(std::get<std::string>(back.recipe[1].value) == "hard");
  CHECK(std::get<double>(back.recipe[3].value) == 0.25);
  CHECK(std::get<double>(back.recipe[5].value) == 3.0);  // integral, still a real
  CHECK_FALSE(back.vt_relation.back().host.valid());     // the orphan has no host
}

TEST_CASE("io/cds_store: the same CDS gives a byte-identical file", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const vt::Cds cds = sample_cds();
  write_cds(dir.path() / "a.sqlite", cds);
  write_cds(dir.path() / "b.sqlite", cds);
  const std::string a = read_bytes(dir.path() / "a.sqlite");
  REQUIRE(a.size() > 100);
  CHECK(a == read_bytes(dir.path() / "b.sqlite"));
  write_cds(dir.path() / "c.sqlite", read_cds(dir.path() / "a.sqlite"));
  CHECK(a == read_bytes(dir.path() / "c.sqlite"));
  // The SQLite header: magic, user_version (offset 60) and application_id (offset 68).
  CHECK(a.substr(0, 16) == std::string("SQLite format 3\0", 16));
  CHECK(a.substr(60, 4) == std::string("\0\0\0\2", 4));
  CHECK(a.substr(68, 4) == "VTMC");
}

TEST_CASE("io/cds_store: a missing file is an input error naming it", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const fs::path file = dir.path() / "nothing.sqlite";
  const std::string m = message_of<InputError>([&] { read_cds(file); });
  CHECK_THAT(m, Catch::Contains(file.string()) && Catch::Contains("no such file"));
  CHECK_FALSE(fs::exists(file));  // reading never creates it
}

TEST_CASE("io/cds_store: corrupt bytes are an input error", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const fs::path file = dir.path() / "cds.sqlite";
  SECTION("not a SQLite database") {
    write_bytes(file, std::string(2048, 'x') + "this is not a database");
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains(file.string()) && Catch::Contains("not a SQLite database"));
  }
  SECTION("a CDS cut in half") {
    write_cds(file, sample_cds());
    const std::string bytes = read_bytes(file);
    write_bytes(file, bytes.substr(0, bytes.size() / 2));
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains(file.string()));
  }
  SECTION("an empty file") {
    write_bytes(file, "");
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains(file.string()) && Catch::Contains("not a vtmesh CDS"));
  }
}

TEST_CASE("io/cds_store: a foreign SQLite database is an input error", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const fs::path file = dir.path() / "cds.sqlite";
  SECTION("another application's database") {
    run_sql(file, "CREATE TABLE customer(id INTEGER PRIMARY KEY, name TEXT);");
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains(file.string()) && Catch::Contains("not a vtmesh CDS") &&
                      Catch::Contains("application_id 0"));
  }
  SECTION("our application id but no tables") {
    run_sql(file, "PRAGMA application_id = 1448365379; PRAGMA user_version = 2;"
                  "CREATE TABLE meta(key TEXT, value TEXT);");
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains("table 'analysis_topology' is missing"));
  }
  SECTION("a CDS with a table dropped") {
    write_cds(file, sample_cds());
    run_sql(file, "DROP TABLE recipe;");
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains(file.string()) && Catch::Contains("table 'recipe' is missing"));
  }
  SECTION("a CDS whose meta names another application") {
    write_cds(file, sample_cds());
    run_sql(file, "UPDATE meta SET value = 'other' WHERE key = 'application';");
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains("meta 'application' is 'other'"));
  }
}

TEST_CASE("io/cds_store: an unknown schema version is an input error", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const fs::path file = dir.path() / "cds.sqlite";
  write_cds(file, sample_cds());
  SECTION("written by a newer build") {
    run_sql(file, "PRAGMA user_version = 3;"
                  "UPDATE meta SET value = '3' WHERE key = 'schema_version';");
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains(file.string()) && Catch::Contains("schema version 3") &&
                      Catch::Contains("reads version 2"));
  }
  SECTION("written by an older build, before persistent ids") {
    run_sql(file, "PRAGMA user_version = 1;"
                  "UPDATE meta SET value = '1' WHERE key = 'schema_version';");
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains(file.string()) && Catch::Contains("schema version 1") &&
                      Catch::Contains("older vtmesh") && Catch::Contains("vtmesh mesh"));
  }
  SECTION("header and meta disagree") {
    run_sql(file, "UPDATE meta SET value = '7' WHERE key = 'schema_version';");
    const std::string m = message_of<InputError>([&] { read_cds(file); });
    CHECK_THAT(m, Catch::Contains("meta 'schema_version' is '7'"));
  }
}

TEST_CASE("io/cds_store: tampered rows are input errors", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const fs::path file = dir.path() / "cds.sqlite";
  write_cds(file, sample_cds());
  std::string sql, expected;
  SECTION("an unknown enum word") {
    sql = "UPDATE entity SET type = 'solid' WHERE id = 1;";
    expected = "invalid value 'solid'";
  }
  SECTION("a NULL attribute") {
    sql = "UPDATE entity SET length = NULL WHERE id = 9;";
    expected = "column 'length' holds NULL, expected REAL";
  }
  SECTION("a dangling id") {
    sql = "UPDATE design_topology SET bounding = 999 WHERE bounded = 9 AND position = 0;";
    expected = "missing entity 999";
  }
  SECTION("a blob of the wrong length") {
    sql = "UPDATE entity SET polyline = x'0102' WHERE id = 9;";
    expected = "column 'polyline' holds the invalid value";
  }
  SECTION("an id above the last one issued") {
    sql = "UPDATE meta SET value = '37' WHERE key = 'last_id';";
    expected = "has an id above last_id 37";
  }
  SECTION("a last id that is not a number") {
    sql = "UPDATE meta SET value = '4x' WHERE key = 'last_id';";
    expected = "meta 'last_id' is '4x'";
  }
  SECTION("two entities at one analysis index") {
    sql = "UPDATE entity SET analysis_index = 6 WHERE id = 37;";
    expected = "repeats analysis index 6";
  }
  SECTION("a design entity without its design index") {
    sql = "UPDATE entity SET design_index = NULL WHERE id = 3;";
    expected = "is a design entity without a design index";
  }
  run_sql(file, sql);
  const std::string m = message_of<InputError>([&] { read_cds(file); });
  CHECK_THAT(m, Catch::Contains(file.string()) && Catch::Contains(expected));
}

TEST_CASE("io/cds_store: a failed write leaves the destination untouched", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const fs::path file = dir.path() / "cds.sqlite";
  const fs::path tmp = dir.path() / "cds.sqlite.tmp";
  const vt::Cds old_cds = vt::make_cds(test::unit_cube_model(), "old");
  write_cds(file, old_cds);
  const std::string old_bytes = read_bytes(file);
  const vt::Cds new_cds = sample_cds();
  SECTION("the temporary path is taken by a folder") {
    fs::create_directory(tmp);
    CHECK_THROWS_AS(write_cds(file, new_cds), IoError);
    CHECK(fs::is_directory(tmp));
  }
  SECTION("the CDS is invalid") {
    vt::Cds bad = new_cds;
    bad.design_topology[0].bounding = EntityId(999);
    CHECK_THROWS_AS(write_cds(file, bad), ContractError);
    CHECK_FALSE(fs::exists(tmp));
  }
  SECTION("the rename fails: the destination is a folder") {
    const fs::path folder = dir.path() / "taken";
    fs::create_directories(folder / "inside");
    const std::string m = message_of<IoError>([&] { write_cds(folder, new_cds); });
    CHECK_THAT(m, Catch::Contains(folder.string()) && Catch::Contains("cannot rename"));
    CHECK(fs::is_directory(folder / "inside"));
    CHECK_FALSE(fs::exists(dir.path() / "taken.tmp"));
  }
  SECTION("the folder does not exist") {
    const fs::path nowhere = dir.path() / "no" / "cds.sqlite";
    const std::string m = message_of<IoError>([&] { write_cds(nowhere, new_cds); });
    CHECK_THAT(m, Catch::Contains("does not exist"));
    CHECK_FALSE(fs::exists(dir.path() / "no"));
  }
  CHECK(read_bytes(file) == old_bytes);
  CHECK(read_cds(file) == old_cds);
}

TEST_CASE("io/cds_store: a write replaces the old file and stale temporaries", "[io][unit]") {
  test::TempDir dir("vtm-cds");
  const fs::path file = dir.path() / "cds.sqlite";
  write_cds(file, vt::make_cds(test::unit_cube_model(), "old"));
  // What a crash in the middle of an earlier write would leave behind.
  write_bytes(dir.path() / "cds.sqlite.tmp", "half a database");
  write_bytes(dir.path() / "cds.sqlite.tmp-journal", "stale journal");
  const vt::Cds cds = sample_cds();
  write_cds(file, cds);
  CHECK(read_cds(file) == cds);
  CHECK_FALSE(fs::exists(dir.path() / "cds.sqlite.tmp"));
  CHECK_FALSE(fs::exists(dir.path() / "cds.sqlite.tmp-journal"));
  write_cds(dir.path() / "fresh.sqlite", cds);
  CHECK(read_bytes(file) == read_bytes(dir.path() / "fresh.sqlite"));
}

}  // namespace vtm::io
