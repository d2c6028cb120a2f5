// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/bdf_diff.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

#include "io/bdf.h"
#include "kernel/error.h"
#include "tests/support/mesh_fixtures.h"
#include "tests/support/test_paths.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;
using hexmesh::Element;
using hexmesh::ElementType;
using hexmesh::Mesh;

// The old deck of every case: 3 x 2 x 2 unit hexes, PIDs 1..3 (one per x slab, 4 hexes
// each), 36 GRIDs, bounding-box diagonal sqrt(17) (default tol 4.1e-6).
Mesh old_mesh() { return test::structured_block(3, 2, 2); }

std::uint32_t node_id(int i, int j, int k) { return static_cast<std::uint32_t>(1 + i + 4 * (j + 3 * k)); }

fs::path write(const fs::path& dir, const std::string& name, Mesh mesh) {
  std::sort(mesh.nodes.begin(), mesh.nodes.end(), [](auto& a, auto& b) { return a.id < b.id; });
  std::sort(mesh.elements.begin(), mesh.elements.end(), [](auto& a, auto& b) { return a.id < b.id; });
  const fs::path file = dir / name;
  write_bdf(file, mesh, test::properties_for(mesh));
  return file;
}

Element& element(Mesh& m, std::uint32_t id) {
  return *std::find_if(m.elements.begin(), m.elements.end(), [&](const Element& e) { return e.id == id; });
}

// PID 3 (the slab 2 <= x <= 3) re-meshed with two hexes along x per old hex: new GRIDs 1001..
// at x = 2.5, new hexes 101..108; the GRIDs at x = 2 and x = 3 keep their ids.
Mesh remesh_pid3(Mesh m) {
  std::erase_if(m.elements, [](const Element& e) { return e.property == 3; });
  auto mid = [](int j, int k) { return static_cast<std::uint32_t>(1001 + j + 3 * k); };
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 2; ++j) m.nodes.push_back({mid(j, k), {2.5, double(j), double(k)}});
  std::uint32_t id = 101;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j) {
      const std::uint32_t a0 = node_id(2, j, k), a1 = node_id(2, j + 1, k), a2 = node_id(2, j + 1, k + 1),
                          a3 = node_id(2, j, k + 1), c0 = node_id(3, j, k), c1 = node_id(3, j + 1, k),
                          c2 = node_id(3, j + 1, k + 1), c3 = node_id(3, j, k + 1);
      const std::uint32_t m0 = mid(j, k), m1 = mid(j + 1, k), m2 = mid(j + 1, k + 1), m3 = mid(j, k + 1);
      m.elements.push_back({id++, ElementType::Hex8, 3, {a0, m0, m1, a1, a3, m3, m2, a2}});
      m.elements.push_back({id++, ElementType::Hex8, 3, {m0, c0, c1, m1, m3, c3, c2, m2}});
    }
  return m;
}

}  // namespace

TEST_CASE("io/bdf_diff: a deck against itself keeps everything", "[io][unit]") {
  test::TempDir dir;
  const fs::path deck = write(dir.path(), "a.bdf", old_mesh());
  const BdfDiff d = diff_bdf(deck, deck);
  CHECK(d.tol == Approx(1e-6 * std::sqrt(17.0)));
  CHECK(d.nodes.old_count == 36);
  CHECK(d.nodes.kept == 36);
  CHECK(d.nodes.moved + d.nodes.removed + d.nodes.added == 0);
  CHECK(d.elements.kept == 12);
  CHECK(d.elements.changed() + d.elements.removed + d.elements.added == 0);
  REQUIRE(d.pids.size() == 3);
  for (const auto& [pid, p] : d.pids) {
    INFO("PID " << pid);
    CHECK(p.untouched());
    CHECK(p.old_count == 4);
    CHECK(p.nodes_kept == 18);  // 2 x 3 x 3 corners of a slab
  }
}

TEST_CASE("io/bdf_diff: one PID re-meshed leaves the others untouched", "[io][unit]") {
  test::TempDir dir;
  const BdfDiff d = diff_bdf(write(dir.path(), "old.bdf", old_mesh()),
                             write(dir.path(), "new.bdf", remesh_pid3(old_mesh())));
  CHECK(d.nodes.kept == 36);
  CHECK(d.nodes.added == 9);
  CHECK(d.nodes.new_count == 45);
  CHECK(d.nodes.moved + d.nodes.removed == 0);
  CHECK(d.elements.kept == 8);
  CHECK(d.elements.removed == 4);
  CHECK(d.elements.added == 8);
  CHECK(d.elements.new_count == 16);
  CHECK(d.pids.at(1).untouched());
  CHECK(d.pids.at(2).untouched());
  const PidDiff& p3 = d.pids.at(3);
  CHECK_FALSE(p3.untouched());
  CHECK(p3.old_count == 4);
  CHECK(p3.new_count == 8);
  CHECK(p3.removed == 4);
  CHECK(p3.added == 8);
  CHECK(p3.nodes_kept == 18);
  CHECK(p3.nodes_added == 9);
}

TEST_CASE("io/bdf_diff: moved nodes move the elements that use them", "[io][unit]") {
  test::TempDir dir;
  Mesh moved = old_mesh();
  moved.nodes[0].point.x -= 1.0;   // GRID 1: a corner of hex 1 only
  moved.nodes[1].point.x += 1e-9;  // GRID 2: within the default tolerance
  const fs::path a = write(dir.path(), "old.bdf", old_mesh()), b = write(dir.path(), "new.bdf", moved);
  const BdfDiff d = diff_bdf(a, b);
  CHECK(d.nodes.moved == 1);
  CHECK(d.nodes.kept == 35);
  CHECK(d.nodes.moved_examples == std::vector<std::uint32_t>{1});
  CHECK(d.nodes.max_move == Approx(1.0));
  CHECK(d.elements.moved == 1);
  CHECK(d.elements.moved_examples == std::vector<std::uint32_t>{1});
  CHECK(d.elements.kept == 11);
  CHECK_FALSE(d.pids.at(1).untouched());
  CHECK(d.pids.at(1).nodes_moved == 1);
  CHECK(d.pids.at(2).untouched());
  SECTION("a larger tolerance keeps them") {
    const BdfDiff loose = diff_bdf(a, b, {.tol = 2.0});
    CHECK(loose.tol == 2.0);
    CHECK(loose.nodes.kept == 36);
    CHECK(loose.elements.kept == 12);
  }
}

TEST_CASE("io/bdf_diff: reused ids and changed PIDs are told apart", "[io][unit]") {
  test::TempDir dir;
  Mesh m = old_mesh();
  Element& e2 = element(m, 2);
  std::rotate(e2.nodes.begin(), e2.nodes.begin() + 1, e2.nodes.begin() + 4);  // other connectivity
  element(m, 3).property = 7;                                                // same nodes, other PID
  Element& e6 = element(m, 6);
  e6.type = ElementType::Tet4;  // another card on the first four nodes
  std::fill(e6.nodes.begin() + 4, e6.nodes.end(), 0u);
  const BdfDiff d = diff_bdf(write(dir.path(), "old.bdf", old_mesh()), write(dir.path(), "new.bdf", m));
  CHECK(d.elements.reused_id == 2);
  CHECK(d.elements.reused_examples == std::vector<std::uint32_t>{2, 6});
  CHECK(d.elements.pid_changed == 1);
  CHECK(d.elements.pid_changed_examples == std::vector<std::uint32_t>{3});
  CHECK(d.elements.kept == 9);
  CHECK(d.elements.changed() == 3);
  CHECK(d.elements.removed + d.elements.added == 0);
  CHECK(d.nodes.kept == 36);
  CHECK(d.pids.at(7).pid_changed_in == 1);
  CHECK(d.pids.at(7).new_count == 1);
  CHECK(d.pids.at(7).old_count == 0);
  CHECK_FALSE(d.pids.at(7).untouched());
  // Hex 3 (i = 2, j = 0) was in PID 3, hexes 2 and 6 in PIDs 2 and 3.
  CHECK(d.pids.at(3).pid_changed_out == 1);
  CHECK(d.pids.at(3).reused_id == 1);
  CHECK(d.pids.at(2).reused_id == 1);
  CHECK(d.pids.at(1).untouched());
}

TEST_CASE("io/bdf_diff: removed and added GRIDs and elements", "[io][unit]") {
  test::TempDir dir;
  Mesh m = old_mesh();
  std::erase_if(m.elements, [](const Element& e) { return e.id == 12; });
  std::erase_if(m.nodes, [](const hexmesh::Node& n) { return n.id == node_id(3, 2, 2); });
  m.nodes.push_back({100, {10, 10, 10}});
  m.elements.push_back({50, ElementType::Tet4, 9, {1, 2, 5, 100}});
  const BdfDiff d = diff_bdf(write(dir.path(), "old.bdf", old_mesh()), write(dir.path(), "new.bdf", m));
  CHECK(d.nodes.removed == 1);
  CHECK(d.nodes.added == 1);
  CHECK(d.nodes.kept == 35);
  CHECK(d.elements.removed == 1);
  CHECK(d.elements.added == 1);
  CHECK(d.elements.kept == 11);
  CHECK(d.pids.at(3).removed == 1);
  CHECK(d.pids.at(3).nodes_removed == 1);
  CHECK(d.pids.at(9).added == 1);
  CHECK(d.pids.at(9).nodes_added == 1);
  CHECK(d.pids.at(1).untouched());  // the tet uses GRIDs of PID 1, but is not in it
  CHECK(d.pids.at(2).untouched());
}

TEST_CASE("io/bdf_diff: a new deck in free field with a GRID twice is refused", "[io][unit]") {
  test::TempDir dir;
  const fs::path old = write(dir.path(), "old.bdf", test::structured_block(1, 1, 1));
  const fs::path bad = dir.path() / "new.bdf";
  std::ofstream(bad) << "BEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,1,,0.,0.,1.\nENDDATA\n";
  CHECK_THROWS_WITH(diff_bdf(old, bad),
                    Catch::Contains("new.bdf") && Catch::Contains("line 4") && Catch::Contains("GRID 1"));
  std::ofstream(bad) << "BEGIN BULK\nGRID,900,,0.,0.,0.\nGRID,900,,1.,0.,0.\nENDDATA\n";
  CHECK_THROWS_WITH(diff_bdf(old, bad), Catch::Contains("line 3") && Catch::Contains("GRID 900"));
  std::ofstream(bad) << "BEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.,x\nENDDATA\n";
  CHECK_NOTHROW(diff_bdf(old, bad));  // the extra field is CD, not read
  std::ofstream(bad) << "BEGIN BULK\nGRID,1,,0.,zero,0.\nENDDATA\n";
  CHECK_THROWS_AS(diff_bdf(old, bad), InputError);
  CHECK_THROWS_AS(diff_bdf(dir.path() / "missing.bdf", old), IoError);
}

}  // namespace vtm::io
