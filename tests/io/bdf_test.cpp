// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/bdf.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include "kernel/error.h"
#include "tests/support/mesh_fixtures.h"
#include "tests/support/test_paths.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;
using hexmesh::Element;
using hexmesh::ElementType;
using hexmesh::Mesh;

// One unit hex (PID 1, "block") whose node 7 needs a large field, and one quad (PID 2).
Mesh small_mesh() {
  Mesh m = test::structured_block(1, 1, 1);
  m.nodes[6].point.z = 1.0000001;
  Element q;
  q.id = 2;
  q.type = ElementType::Quad4;
  q.property = 2;
  q.nodes = {1, 3, 4, 2};
  m.elements.push_back(q);
  return m;
}

const std::vector<BdfProperty> kSmallProperties = {{2, "PSHELL", "skin"}, {1, "PSOLID", "block"}};

}  // namespace

TEST_CASE("io/bdf: the deck has the documented layout", "[io][unit]") {
  test::TempDir dir("vtm-bdf");
  const fs::path deck = dir.path() / "small.bdf";
  write_bdf(deck, small_mesh(), kSmallProperties, {.title = "layout test"});
  CHECK(test::read_bytes(deck) ==
        "$ vtmesh bulk data: 8 GRID, 2 elements, 2 mesh collectors (one property id each)\n"
        "$ layout test\n"
        "BEGIN BULK\n"
        "MAT1           1 210000.             0.3\n"
        "$ PID 1: block\n"
        "PSOLID         1       1\n"
        "$ PID 2: skin\n"
        "PSHELL         2       1      1.\n"
        "GRID           1              0.      0.      0.\n"
        "GRID           2              1.      0.      0.\n"
        "GRID           3              0.      1.      0.\n"
        "GRID           4              1.      1.      0.\n"
        "GRID           5              0.      0.      1.\n"
        "GRID           6              1.      0.      1.\n"
        "GRID*                  7                              0.              1.*7\n"
        "*7             1.0000001\n"
        "GRID           8              1.      1.      1.\n"
        "$ Mesh collector PID 1: block\n"
        "CHEXA          1       1       1       2       4       3       5       6+1\n"
        "+1             8       7\n"
        "$ Mesh collector PID 2: skin\n"
        "CQUAD4         2       2       1       3       4       2\n"
        "ENDDATA\n");
}

TEST_CASE("io/bdf: write then read gives back mesh, properties and material", "[io][unit]") {
  test::TempDir dir("vtm-bdf");
  const Mesh zoo = test::element_zoo();
  const auto properties = test::properties_for(zoo);
  const fs::path deck = dir.path() / "zoo.bdf";
  const BdfWriteOptions options{.material = {7, 70000., 0.33}, .shell_thickness = 2.5, .title = {}};
  write_bdf(deck, zoo, properties, options);
  const BdfDeck back = read_bdf(deck);
  CHECK(back.mesh == zoo);
  CHECK(back.properties == properties);
  REQUIRE(back.materials.size() == 1);
  CHECK(back.materials[0] == options.material);
  CHECK(back.skipped_cards.empty());
  CHECK(test::read_bytes(deck).find("PSHELL         9       7     2.5\n") != std::string::npos);
}

TEST_CASE("io/bdf: the same mesh gives the same bytes", "[io][unit]") {
  test::TempDir dir("vtm-bdf");
  const Mesh zoo = test::element_zoo();
  auto properties = test::properties_for(zoo);
  write_bdf(dir.path() / "a.bdf", zoo, properties);
  std::reverse(properties.begin(), properties.end());  // the order given does not matter
  write_bdf(dir.path() / "b.bdf", zoo, properties);
  CHECK(test::read_bytes(dir.path() / "a.bdf") == test::read_bytes(dir.path() / "b.bdf"));
  CHECK(test::read_bytes(dir.path() / "a.bdf").find("$ Mesh collector PID 9: cell 9\n") != std::string::npos);
}

TEST_CASE("io/bdf: elements are grouped by PID, each group in id order", "[io][unit]") {
  test::TempDir dir("vtm-bdf");
  Mesh m = test::structured_block(3, 1, 1);  // PIDs 1 2 3 by slab
  m.elements[0].property = 3;                 // ids 1..3 now in PIDs 3, 2, 3
  write_bdf(dir.path() / "g.bdf", m, test::properties_for(m));
  const std::string text = test::read_bytes(dir.path() / "g.bdf");
  const auto at = [&](const std::string& s) { return text.find(s); };
  CHECK(at("CHEXA          2       2") < at("CHEXA          1       3"));
  CHECK(at("CHEXA          1       3") < at("CHEXA          3       3"));
  CHECK(read_bdf(dir.path() / "g.bdf").mesh == m);
}

TEST_CASE("io/bdf: 8-digit ids fill their fields and read back", "[io][unit]") {
  test::TempDir dir("vtm-bdf");
  Mesh m = test::structured_block(3, 2, 2, 99'999'950);  // ids up to 99,999,986
  for (Element& e : m.elements) e.property += 99'999'996;  // PIDs 99,999,997..99,999,999
  const fs::path deck = dir.path() / "big.bdf";
  write_bdf(deck, m, test::properties_for(m));
  CHECK(read_bdf(deck).mesh == m);
  const std::string text = test::read_bytes(deck);
  // EID PID G1..G6 leave no blank between the fields; the marker is "+" + base 36 of the EID.
  CHECK(text.find("\nCHEXA   9999995199999997999999519999995299999956999999559999996399999964"
                  "+1NJCGF\n+1NJCGF 9999996899999967\n") != std::string::npos);
  CHECK_THROWS_AS(write_bdf(dir.path() / "x.bdf", test::structured_block(1, 1, 1, 99'999'992),
                            test::properties_for(test::structured_block(1, 1, 1))),
                  ContractError);  // node 100,000,000 would need 9 characters
  CHECK_FALSE(fs::exists(dir.path() / "x.bdf"));
}

TEST_CASE("io/bdf: coordinates that need GRID* read back exactly as written", "[io][unit]") {
  test::TempDir dir("vtm-bdf");
  Mesh m = test::structured_block(1, 1, 1);
  const std::vector<kernel::Vec3> points = {
      {0.1 + 0.2, 1.0 / 3.0, 1e-20}, {123456.789012345, -1.5e-7, 1e300},
      {-1.0 / 3.0, 5e-324, 0.1234567}, {12345678., -0.0, 2.5}};
  for (std::size_t i = 0; i < points.size(); ++i) m.nodes[i].point = points[i];
  const fs::path deck = dir.path() / "large.bdf";
  write_bdf(deck, m, test::properties_for(m));
  const std::string text = test::read_bytes(deck);
  CHECK(text.find("GRID*                  1                             0.3.333333333333333"
                  "*1\n*1                 1.-20\n") != std::string::npos);
  CHECK(text.find("GRID*                  2                123456.789012345     -0.00000015"
                  "*2\n*2                1.+300\n") != std::string::npos);
  CHECK(text.find("GRID           5              0.      0.      1.\n") != std::string::npos);
  const BdfDeck back = read_bdf(deck);
  // Exact where 16 characters hold the shortest round trip, else the 16-character text.
  CHECK(back.mesh.nodes[0].point == kernel::Vec3{0.3, 0.333333333333333, 1e-20});
  CHECK(back.mesh.nodes[1].point == points[1]);
  CHECK(back.mesh.nodes[2].point == kernel::Vec3{-0.33333333333333, 5e-324, 0.1234567});
  CHECK(back.mesh.nodes[3].point == points[3]);
  CHECK(std::signbit(back.mesh.nodes[3].point.y));
  // Reading and writing again changes nothing: the written texts are fixed points.
  write_bdf(dir.path() / "again.bdf", back.mesh, back.properties);
  CHECK(test::read_bytes(dir.path() / "again.bdf") == text);
}

TEST_CASE("io/bdf: a failed write leaves the old deck and no temporary", "[io][unit]") {
  test::TempDir dir("vtm-bdf");
  const fs::path deck = dir.path() / "deck.bdf";
  std::ofstream(deck) << "old";
  fs::create_directory(dir.path() / "deck.bdf.tmp");  // the temporary cannot be created
  const Mesh m = test::structured_block(1, 1, 1);
  CHECK_THROWS_AS(write_bdf(deck, m, test::properties_for(m)), IoError);
  CHECK(test::read_bytes(deck) == "old");
  fs::remove(dir.path() / "deck.bdf.tmp");
  const fs::path nowhere = dir.path() / "no-such-folder" / "deck.bdf";
  CHECK_THROWS_WITH(write_bdf(nowhere, m, test::properties_for(m)),
                    Catch::Matchers::Contains(nowhere.string()));
  CHECK_THROWS_AS(write_bdf(nowhere, m, test::properties_for(m)), IoError);
}

TEST_CASE("io/bdf: broken preconditions throw ContractError and write nothing", "[io][unit]") {
  test::TempDir dir("vtm-bdf");
  const fs::path deck = dir.path() / "deck.bdf";
  const Mesh good = test::element_zoo();
  const auto properties = test::properties_for(good);
  const auto fails = [&](const Mesh& m, const std::vector<BdfProperty>& p, const std::string& why) {
    INFO(why);
    CHECK_THROWS_WITH(write_bdf(deck, m, p), Catch::Matchers::Contains(why));
    CHECK_THROWS_AS(write_bdf(deck, m, p), ContractError);
    CHECK_FALSE(fs::exists(deck));
  };
  Mesh m = good;
  m.elements[3].nodes[2] = 555;
  fails(m, properties, "element 4 uses node 555, which the mesh lacks");
  m = good;
  std::swap(m.nodes[0], m.nodes[1]);
  fails(m, properties, "node 1: nodes not strictly ascending by id");
  m = good;
  m.nodes[2].point.y = std::nan("");
  fails(m, properties, "node 3: coordinate not finite");
  auto p = properties;
  p.pop_back();  // PID 9, the shells
  fails(good, p, "no property 9");
  p = properties;
  p.back().kind = "PSOLID";
  fails(good, p, "(CQUAD4) is in property 9, a PSOLID");
  p = properties;
  p.push_back(p.front());
  fails(good, p, "property 1 listed twice");
  p = properties;
  p.front().kind = "PBAR";
  fails(good, p, "kind 'PBAR' is not PSOLID or PSHELL");
  m = good;
  m.elements.back().id = 100'000'000;
  fails(m, properties, "id outside 1..99999999");
}

TEST_CASE("io/bdf: a million hexes write and read in seconds", "[io][slow]") {
  test::TempDir dir("vtm-bdf");
  const Mesh block = test::structured_block(100, 100, 100);
  const auto properties = test::properties_for(block);
  const fs::path deck = dir.path() / "million.bdf";
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  write_bdf(deck, block, properties);
  const auto t1 = Clock::now();
  const BdfDeck back = read_bdf(deck);
  const auto t2 = Clock::now();
  CHECK(back.mesh == block);
  const double write_s = std::chrono::duration<double>(t1 - t0).count();
  const double read_s = std::chrono::duration<double>(t2 - t1).count();
  INFO("write " << write_s << " s, read " << read_s << " s, " << fs::file_size(deck) << " bytes");
  CHECK(fs::file_size(deck) > 100'000'000);
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  // Generous: the machine is shared (measured about 1 s each when quiet).
  CHECK(write_s < 10.0);
  CHECK(read_s < 10.0);
#endif
}

}  // namespace vtm::io

TEST_CASE("io/bdf: as_written gives the GRID coordinates a reader of the deck gets", "[io]") {
  vtm::test::TempDir dir;
  const std::filesystem::path deck = dir.path() / "g.bdf";
  vtm::hexmesh::Mesh m;
  const std::vector<vtm::kernel::Vec3> pts{{0.5, 1.25, 2}, {1.0 / 3, 2.0 / 3, -123.456789012345678}, {1e-20, 7, 0.1}};
  for (std::uint32_t i = 0; i < pts.size(); ++i) m.nodes.push_back({i + 1, pts[i]});
  vtm::io::write_bdf(deck, m, {});
  const auto back = vtm::io::read_bdf(deck);
  REQUIRE(back.mesh.nodes.size() == pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) CHECK(back.mesh.nodes[i].point == vtm::io::as_written(pts[i]));
  CHECK(vtm::io::as_written(pts[0]) == pts[0]);    // exact in 8 characters
  CHECK_FALSE(vtm::io::as_written(pts[1]) == pts[1]);  // 17 digits do not fit 16 characters
}
