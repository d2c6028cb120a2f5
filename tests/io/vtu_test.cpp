// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/vtu.h"

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <array>
#include <fstream>
#include <regex>

#include "kernel/error.h"
#include "tests/support/external_tools.h"
#include "tests/support/mesh_fixtures.h"
#include "tests/support/test_paths.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;
using hexmesh::Mesh;

constexpr std::array kEncodings{VtuEncoding::RawAppended, VtuEncoding::RawAppendedZlib, VtuEncoding::RawAppendedLz4,
                                VtuEncoding::Base64Zlib};

// The values of the raw appended, uncompressed Int64 DataArray called `name`: its offset
// attribute counts from the byte after the `_` that opens the appended data, where a UInt64
// byte count comes first.
std::vector<std::int64_t> raw_int64s(const std::string& file, const std::string& name) {
  std::smatch m;
  REQUIRE(std::regex_search(file, m, std::regex("type=\"Int64\" Name=\"" + name + "\"[^>]*offset=\"([0-9]+)\"")));
  const std::size_t data = file.find("<AppendedData encoding=\"raw\">");
  REQUIRE(data != std::string::npos);
  const std::size_t at = file.find('_', data) + 1 + std::stoul(m[1]);
  const auto u64 = [&](std::size_t p) {
    std::uint64_t x = 0;
    for (int i = 0; i < 8; ++i) x |= std::uint64_t(static_cast<unsigned char>(file.at(p + i))) << (8 * i);
    return x;
  };
  std::vector<std::int64_t> v;
  for (std::uint64_t k = 0; k < u64(at) / 8; ++k) v.push_back(static_cast<std::int64_t>(u64(at + 8 + 8 * k)));
  return v;
}

struct ZooArrays {
  VtuDoubleArrays doubles;
  VtuIntArrays ints;
};

// A double per element that is not a short decimal, and a negative and a large int.
ZooArrays zoo_arrays(const Mesh& zoo) {
  std::vector<double> quality;
  std::vector<std::int64_t> cell, big;
  for (const auto& e : zoo.elements) {
    quality.push_back(1.0 / e.id);
    cell.push_back(static_cast<std::int64_t>(e.id) * 3);
    big.push_back((std::int64_t{1} << 60) + e.id - 1000);
  }
  return {{{"quality", quality}, {"tiny", std::vector<double>(quality.size(), 5e-324)}},
          {{"cell", cell}, {"big", big}}};
}

}  // namespace

TEST_CASE("io/vtu: VTK's reader gives back the mesh, ids and arrays exactly", "[io][unit]") {
  test::TempDir dir("vtm-vtu");
  const Mesh zoo = test::element_zoo();
  const ZooArrays arrays = zoo_arrays(zoo);
  for (VtuEncoding encoding : kEncodings) {
    INFO("encoding " << static_cast<int>(encoding));
    const fs::path file = dir.path() / "zoo.vtu";
    write_vtu(file, zoo, arrays.doubles, arrays.ints, {.encoding = encoding});
    const VtuContents back = read_vtu(file);
    CHECK(back.mesh == zoo);  // types, node order (wedge included), ids, PIDs, exact positions
    CHECK(back.double_arrays == arrays.doubles);
    CHECK(back.int_arrays == arrays.ints);
  }
}

TEST_CASE("io/vtu: the wedge is stored in VTK's order, the others as they are", "[io][unit]") {
  test::TempDir dir("vtm-vtu");
  const fs::path file = dir.path() / "wedge.vtu";
  const VtuOptions raw{.encoding = VtuEncoding::RawAppended};  // readable bytes
  write_vtu(file, test::single_wedge(), {{"quality", {0.5}}}, {{"cell", {42}}}, raw);
  const std::string bytes = test::read_bytes(file);
  CHECK(bytes.rfind("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                    "byte_order=\"LittleEndian\" header_type=\"UInt64\"", 0) == 0);
  CHECK(raw_int64s(bytes, "connectivity") == std::vector<std::int64_t>{0, 2, 1, 3, 5, 4});
  CHECK(raw_int64s(bytes, "offsets") == std::vector<std::int64_t>{6});
  CHECK(raw_int64s(bytes, "cell") == std::vector<std::int64_t>{42});
  Mesh hex = test::structured_block(1, 1, 1);
  write_vtu(file, hex, {}, {}, raw);
  CHECK(raw_int64s(test::read_bytes(file), "connectivity") == std::vector<std::int64_t>{0, 1, 3, 2, 4, 5, 7, 6});
}

TEST_CASE("io/vtu: the default is inline base64 of zlib blocks", "[io][unit]") {
  test::TempDir dir("vtm-vtu");
  const fs::path file = dir.path() / "zoo.vtu";
  write_vtu(file, test::element_zoo());
  const std::string bytes = test::read_bytes(file);
  CHECK(bytes.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
  CHECK(bytes.find("format=\"binary\"") != std::string::npos);
  CHECK(bytes.find("format=\"appended\"") == std::string::npos);
  CHECK(bytes.find("<AppendedData") == std::string::npos);
}

TEST_CASE("io/vtu: read_vtu refuses a missing or broken file, naming it", "[io][unit]") {
  test::TempDir dir("vtm-vtu");
  const fs::path missing = dir.path() / "none.vtu";
  CHECK_THROWS_WITH(read_vtu(missing), missing.string() + ": no such file");
  const fs::path junk = dir.path() / "junk.vtu";
  std::ofstream(junk) << "<VTKFile type=\"UnstructuredGrid\"><Unstruct";
  CHECK_THROWS_AS(read_vtu(junk), InputError);
  CHECK_THROWS_WITH(read_vtu(junk), Catch::StartsWith(junk.string() + ": not a readable"));
}

TEST_CASE("io/vtu: meshio reads types, order, ids and arrays", "[io][slow]") {
  test::TempDir dir("vtm-vtu");
  const Mesh zoo = test::element_zoo();
  std::vector<double> quality;
  std::vector<std::int64_t> cell;
  for (const auto& e : zoo.elements) {
    quality.push_back(1.0 / e.id);
    cell.push_back(static_cast<std::int64_t>(e.id) * 3);
  }
  // LZ4 is left out: Debian installs meshio without the Python lz4 module.
  for (auto encoding : {VtuEncoding::RawAppended, VtuEncoding::RawAppendedZlib, VtuEncoding::Base64Zlib}) {
    INFO("encoding " << static_cast<int>(encoding));
    const fs::path file = dir.path() / "zoo.vtu";
    write_vtu(file, zoo, {{"quality", quality}}, {{"cell", cell}}, {.encoding = encoding});
    // Every cell as meshio gives it (meshio turns VTK wedges back into the Nastran/Gmsh
    // order), as node ids, against the mesh.
    std::string expected = "expected = {";
    for (const auto& e : zoo.elements) {
      expected += std::to_string(e.id) + ": (" + std::to_string(e.property) + ", [";
      for (int i = 0; i < hexmesh::node_count(e.type); ++i) expected += std::to_string(e.nodes[i]) + ",";
      expected += "], " + fmt::format("float.fromhex('{:a}')", 1.0 / e.id) + "),";
    }
    expected += "}\n";
    const auto r = test::run_python(
        dir.path(),
        "import meshio\n" + expected + "m = meshio.read(" + test::shell_quoted(file) + ")\n" +
            "nid = m.point_data['node_id']\n"
            "got = {}\n"
            "vtk_type = {'hexahedron': 12, 'wedge': 13, 'pyramid': 14, 'tetra': 10, 'quad': 9, 'triangle': 5}\n"
            "for k, b in enumerate(m.cells):\n"
            "    assert all(t == vtk_type[b.type] for t in m.cell_data['element_type'][k]), b.type\n"
            "    for c, e, p, q, x in zip(b.data, m.cell_data['element_id'][k], m.cell_data['pid'][k],\n"
            "                             m.cell_data['quality'][k], m.cell_data['cell'][k]):\n"
            "        assert x == 3 * e\n"
            "        got[int(e)] = (int(p), [int(nid[i]) for i in c], float(q))\n"
            "assert got == expected, [(k, got.get(k), v) for k, v in expected.items() if got.get(k) != v]\n"
            "print('ok')\n");
    INFO(r.output);
    CHECK(r.exit_code == 0);
    auto counts = test::meshio_cell_counts(dir.path(), file);
    CHECK(counts["points"] == static_cast<long>(zoo.nodes.size()));
    counts.erase("points");
    CHECK(counts == std::map<std::string, long>{{"hexahedron", 2}, {"pyramid", 1}, {"quad", 14},
                                                {"tetra", 10}, {"triangle", 12}, {"wedge", 1}});
  }
}

TEST_CASE("io/vtu: the same mesh gives the same bytes, in every encoding", "[io][unit]") {
  test::TempDir dir("vtm-vtu");
  const Mesh zoo = test::element_zoo();
  const ZooArrays arrays = zoo_arrays(zoo);
  for (VtuEncoding encoding : kEncodings) {
    INFO("encoding " << static_cast<int>(encoding));
    fs::create_directories(dir.path() / "a");
    fs::create_directories(dir.path() / "other");
    write_vtu(dir.path() / "a" / "mesh.vtu", zoo, arrays.doubles, arrays.ints, {.encoding = encoding});
    write_vtu(dir.path() / "other" / "mesh.vtu", zoo, arrays.doubles, arrays.ints, {.encoding = encoding});
    const std::string a = test::read_bytes(dir.path() / "a" / "mesh.vtu");
    CHECK(a == test::read_bytes(dir.path() / "other" / "mesh.vtu"));  // no path, no time inside
    CHECK(a.find(dir.path().filename().string()) == std::string::npos);
  }
}

TEST_CASE("io/vtu: bad arrays are contract errors and write nothing", "[io][unit]") {
  test::TempDir dir("vtm-vtu");
  const fs::path file = dir.path() / "x.vtu";
  const Mesh wedge = test::single_wedge();
  CHECK_THROWS_WITH(write_vtu(file, wedge, {{"q", {1.0, 2.0}}}),
                    "write_vtu: array 'q' has 2 values for 1 elements");
  CHECK_THROWS_WITH(write_vtu(file, wedge, {{"q", {1.0}}}, {{"q", {1}}}),
                    "write_vtu: array name 'q' used twice");
  CHECK_THROWS_WITH(write_vtu(file, wedge, {{"pid", {1.0}}}), "write_vtu: array name 'pid' used twice");
  CHECK_THROWS_WITH(write_vtu(file, wedge, {}, {{"element_type", {1}}}),
                    "write_vtu: array name 'element_type' used twice");
  Mesh broken = wedge;
  broken.elements[0].nodes[5] = 77;
  CHECK_THROWS_WITH(write_vtu(file, broken), "write_vtu: element 1 uses node 77, which the mesh lacks");
  CHECK_FALSE(fs::exists(file));
  CHECK_THROWS_AS(write_vtu(dir.path() / "none" / "x.vtu", wedge), IoError);
}

}  // namespace vtm::io
