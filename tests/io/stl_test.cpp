// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/stl.h"

#include <catch2/catch.hpp>

#include <bit>
#include <cstring>
#include <fstream>

#include "io/bdf.h"
#include "kernel/error.h"
#include "tests/support/external_tools.h"
#include "tests/support/mesh_fixtures.h"
#include "tests/support/test_paths.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;
using kernel::Vec3;

std::uint32_t u32_at(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t(static_cast<unsigned char>(b[at + i])) << (8 * i);
  return v;
}

float f32_at(const std::string& b, std::size_t at) { return std::bit_cast<float>(u32_at(b, at)); }

const std::vector<Vec3> kPoints = {{0, 0, 0}, {2, 0, 0}, {0, 0.1, 0}, {0, 0, 1e-20}};
const std::vector<std::array<std::uint32_t, 3>> kTriangles = {{0, 1, 2}, {0, 3, 1}};

}  // namespace

TEST_CASE("io/stl: binary layout: header, count, normal, corners, attribute", "[io][unit]") {
  test::TempDir dir("vtm-stl");
  const fs::path file = dir.path() / "t.stl";
  write_stl(file, kPoints, kTriangles);
  const std::string b = test::read_bytes(file);
  REQUIRE(b.size() == 84 + 50 * kTriangles.size());
  CHECK(b.substr(0, 6) == "vtmesh");
  CHECK(b.substr(6, 74) == std::string(74, '\0'));
  CHECK(u32_at(b, 80) == 2);
  CHECK(f32_at(b, 84) == 0.0f);  // normal of triangle 0: +z
  CHECK(f32_at(b, 88) == 0.0f);
  CHECK(f32_at(b, 92) == 1.0f);
  CHECK(f32_at(b, 96 + 12) == 2.0f);       // corner 1, x
  CHECK(f32_at(b, 96 + 24 + 4) == 0.1f);   // corner 2, y rounded to float
  CHECK(b.substr(132, 2) == std::string(2, '\0'));
  // Triangle 1 is 1e-20 thin: its normal, computed in double, is still +y.
  CHECK(f32_at(b, 134) == 0.0f);
  CHECK(f32_at(b, 134 + 4) == 1.0f);
  CHECK(f32_at(b, 134 + 12 + 12 + 8) == 1e-20f);  // corner 1 (point 3), z
  write_stl(dir.path() / "again.stl", kPoints, kTriangles);
  CHECK(test::read_bytes(dir.path() / "again.stl") == b);
}

TEST_CASE("io/stl: ASCII keeps every double", "[io][unit]") {
  test::TempDir dir("vtm-stl");
  const fs::path file = dir.path() / "t.stl";
  write_stl(file, kPoints, {kTriangles[0]}, {.format = StlFormat::Ascii});
  CHECK(test::read_bytes(file) ==
        "solid vtmesh\n"
        "  facet normal 0 0 1\n"
        "    outer loop\n"
        "      vertex 0 0 0\n"
        "      vertex 2 0 0\n"
        "      vertex 0 0.1 0\n"
        "    endloop\n"
        "  endfacet\n"
        "endsolid vtmesh\n");
}

TEST_CASE("io/stl: meshio and vtmesh check read both formats of a closed surface", "[io][slow]") {
  test::TempDir dir("vtm-stl");
  const hexmesh::Mesh block = test::structured_block(3, 2, 2);
  const test::Surface s = test::boundary_surface(block);
  REQUIRE(s.triangles.size() == 2 * (2 * 6 + 2 * 6 + 2 * 4));
  write_bdf(dir.path() / "block.bdf", block, test::properties_for(block));
  for (StlFormat format : {StlFormat::Binary, StlFormat::Ascii}) {
    const fs::path file = dir.path() / (format == StlFormat::Binary ? "b.stl" : "a.stl");
    write_stl(file, s.points, s.triangles, {.format = format});
    auto counts = test::meshio_cell_counts(dir.path(), file);
    CHECK(counts["triangle"] == static_cast<long>(s.triangles.size()));
    const auto r = test::vtmesh_check(dir.path(), test::shell_quoted(dir.path() / "block.bdf") + " --ref " +
                                                      test::shell_quoted(file));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(r.json["reference"]["triangles"] == s.triangles.size());
  }
}

TEST_CASE("io/stl: a bad index is a contract error and writes nothing", "[io][unit]") {
  test::TempDir dir("vtm-stl");
  const fs::path file = dir.path() / "t.stl";
  CHECK_THROWS_WITH(write_stl(file, kPoints, {{0, 1, 4}}),
                    "write_stl: triangle 0 uses point 4 of 4");
  CHECK_FALSE(fs::exists(file));
  CHECK_THROWS_AS(write_stl(dir.path() / "none" / "t.stl", kPoints, kTriangles), IoError);
}


TEST_CASE("io/stl: read_stl reads back both formats, corners welded", "[io][unit]") {
  test::TempDir dir("vtm-stl");
  const test::Surface s = test::boundary_surface(test::structured_block(2, 1, 1));
  for (StlFormat format : {StlFormat::Binary, StlFormat::Ascii}) {
    const fs::path file = dir.path() / "s.stl";
    write_stl(file, s.points, s.triangles, {.format = format});
    const StlSurface r = read_stl(file);
    REQUIRE(r.triangles.size() == s.triangles.size());
    CHECK(r.points.size() == 12);  // the block's corner nodes, each once
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) CHECK(r.points[r.triangles[t][k]] == s.points[s.triangles[t][k]]);
  }
}

TEST_CASE("io/stl: read_stl names the file and the cause", "[io][unit]") {
  test::TempDir dir("vtm-stl");
  const fs::path file = dir.path() / "bad.stl";
  std::ofstream(file) << "solid x\n vertex 0 0 0\n vertex 1 0 0\nendsolid\n";
  CHECK_THROWS_WITH(read_stl(file), "read_stl: '" + file.string() + "': ASCII STL with 2 vertices (not a multiple of 3)");
  std::ofstream(file) << "solid x\n vertex 0 0 zero\n";
  CHECK_THROWS_WITH(read_stl(file), Catch::Contains("line 2: vertex coordinate 'zero'"));
  std::ofstream(file) << "nothing";
  CHECK_THROWS_WITH(read_stl(file), Catch::Contains("no triangle"));
  CHECK_THROWS_AS(read_stl(dir.path() / "missing.stl"), IoError);
}

}  // namespace vtm::io
