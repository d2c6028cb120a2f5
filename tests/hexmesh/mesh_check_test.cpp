// SPDX-License-Identifier: AGPL-3.0-or-later
// Each check of hexmesh::check_mesh passes on good meshes and fails on the broken one it is for.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "hexmesh/mesh_check.h"
#include "tests/support/broken_meshes.h"
#include "tests/support/mesh_fixtures.h"

namespace vtm::hexmesh {
namespace {

using kernel::Vec3;
using test::cracked_blocks;
using test::hanging_nodes;
using test::hex_against_tets;
using test::sort_mesh;

std::vector<std::string> failed(const MeshCheck& mc) {
  std::vector<std::string> out;
  for (const auto& c : mc.checks)
    if (!c.ok()) out.push_back(c.name);
  return out;
}

MeshCheck check(const Mesh& m) { return check_mesh(m, {}); }

}  // namespace

TEST_CASE("hexmesh/mesh_check: good meshes pass every check", "[hexmesh][unit]") {
  for (const Mesh& m : {test::structured_block(3, 2, 2), test::pyramid_tet_cube(), test::element_zoo()}) {
    const MeshCheck mc = check(m);
    INFO(failed(mc).size());
    CHECK(failed(mc).empty());
    CHECK(mc.valid());
    CHECK(mc.checks.size() == 12);
    CHECK(mc.checks.front().name == "parse");
    CHECK(mc.checks.back().name == "coincident_boundary_faces");
  }
  const MeshCheck zoo = check(test::element_zoo());
  CHECK(zoo.elements == std::array<std::size_t, 6>{2, 1, 1, 10, 14, 12});
  CHECK(zoo.volume == Approx(3.5));
  CHECK(zoo.used_nodes == zoo.nodes);
}

TEST_CASE("hexmesh/mesh_check: soft figures of a block", "[hexmesh][unit]") {
  const MeshCheck mc = check(test::structured_block(3, 2, 2));
  CHECK(mc.volume == Approx(12));
  CHECK(mc.hex_volume == Approx(12));
  CHECK(mc.boundary_area == Approx(2 * (6 + 6 + 4)));
  CHECK(mc.boundary_quads == 32);
  CHECK(mc.nodes == 4 * 3 * 3);
  CHECK(mc.properties.size() == 3);  // one PID per x slab
  CHECK(mc.properties[0].volume == Approx(4));
  CHECK(mc.tol == Approx(1e-6 * std::sqrt(9 + 4 + 4)));
  CHECK(mc.hex_scaled_jacobian.min == Approx(1));
}

TEST_CASE("hexmesh/mesh_check: the parse check counts the reader's problems", "[hexmesh][unit]") {
  const MeshCheck mc = check_mesh(test::structured_block(1, 1, 1), {"line 3: GRID 2: X1 'x' is not a real"});
  CHECK(failed(mc) == std::vector<std::string>{"parse"});
  CHECK(mc.check("parse").examples.front().find("line 3") != std::string::npos);
}

TEST_CASE("hexmesh/mesh_check: duplicate ids, missing and repeated nodes", "[hexmesh][unit]") {
  Mesh m = test::structured_block(2, 1, 1);
  m.nodes.push_back(m.nodes[3]);  // GRID 4 twice (same coordinates)
  m.elements.push_back(m.elements[1]);
  sort_mesh(m);
  MeshCheck mc = check(m);
  CHECK(mc.check("duplicate_grid_ids").failures == 1);
  CHECK(mc.check("duplicate_element_ids").failures == 1);
  CHECK(mc.check("duplicate_element_ids").examples.front() == "CHEXA 2");

  Mesh dangling = test::structured_block(2, 1, 1);
  dangling.elements[1].nodes[2] = 999;
  mc = check(dangling);
  CHECK(mc.check("node_references").failures == 1);
  CHECK(mc.check("node_references").examples.front() == "CHEXA 2 (PID 2) -> GRID 999");
  CHECK(mc.elements[0] == 1);  // left out

  Mesh collapsed = test::structured_block(2, 1, 1);
  collapsed.elements[0].nodes[1] = collapsed.elements[0].nodes[0];
  mc = check(collapsed);
  CHECK(mc.check("repeated_nodes").failures == 1);
  CHECK(mc.check("element_validity").failures == 1);
}

TEST_CASE("hexmesh/mesh_check: an inverted hex fails element_validity", "[hexmesh][unit]") {
  Mesh m = test::structured_block(3, 3, 3);
  Element& e = m.elements[13];  // the centre hex, mirrored: bottom and top swapped
  std::swap_ranges(e.nodes.begin(), e.nodes.begin() + 4, e.nodes.begin() + 4);
  const MeshCheck mc = check(m);
  CHECK(mc.check("element_validity").failures == 1);
  CHECK(mc.check("element_validity").examples.front() == "CHEXA 14 (PID 2) (inverted)");
  CHECK(mc.check("face_orientation").failures == 6);

  Mesh distorted = test::structured_block(1, 1, 1);
  distorted.nodes[6].point = {0.2, 0.2, 0.2};  // node 7 of the hex pushed through node 1
  CHECK(check(distorted).check("element_validity").failures == 1);
}

TEST_CASE("hexmesh/mesh_check: duplicated elements fail face_multiplicity and face_orientation", "[hexmesh][unit]") {
  Mesh m = test::structured_block(2, 1, 1);
  Element copy = m.elements[0];
  copy.id = 3;
  m.elements.push_back(copy);
  const MeshCheck mc = check(m);
  CHECK(mc.check("face_multiplicity").failures == 1);  // the face shared with hex 2
  CHECK(mc.check("face_orientation").failures == 5);
}

TEST_CASE("hexmesh/mesh_check: regions touching along an edge fail boundary_manifold", "[hexmesh][unit]") {
  Mesh m = test::structured_block(2, 2, 1);
  m.elements.erase(m.elements.begin() + 1, m.elements.begin() + 3);  // keep the diagonal pair
  const MeshCheck mc = check(m);
  CHECK(failed(mc) == std::vector<std::string>{"boundary_manifold"});
  CHECK(mc.check("boundary_manifold").failures == 1);
}

TEST_CASE("hexmesh/mesh_check: a crack fails coincident_nodes and coincident_boundary_faces", "[hexmesh][unit]") {
  const MeshCheck mc = check(cracked_blocks(2));
  CHECK(failed(mc) == std::vector<std::string>{"coincident_nodes", "coincident_boundary_faces"});
  CHECK(mc.check("coincident_nodes").failures == 9);           // the 3 x 3 interface nodes
  CHECK(mc.check("coincident_boundary_faces").failures == 8);  // 4 faces on each side
}

// Both sides are whole elements sharing the 4 corners: each side's boundary is closed on its
// own (the big face's edges and the small faces' half edges never meet), so only the
// geometric test sees the interface: 1 big face on 4 small ones and 4 small on the big one.
TEST_CASE("hexmesh/mesh_check: a 1:4 hanging-node interface fails coincident_boundary_faces", "[hexmesh][unit]") {
  const MeshCheck mc = check(hanging_nodes());
  CHECK(failed(mc) == std::vector<std::string>{"coincident_boundary_faces"});
  CHECK(mc.check("coincident_boundary_faces").failures == 5);
}

TEST_CASE("hexmesh/mesh_check: a hex against tets without a pyramid fails quad_tri_conformity", "[hexmesh][unit]") {
  const MeshCheck mc = check(hex_against_tets());
  CHECK(mc.check("element_validity").ok());
  CHECK(mc.check("quad_tri_conformity").failures == 1);
  CHECK(mc.check("coincident_boundary_faces").failures >= 1);
}

TEST_CASE("hexmesh/mesh_check: reference surface checks", "[hexmesh][unit]") {
  const Mesh block = test::structured_block(3, 2, 2);
  const test::Surface s = test::boundary_surface(block);
  const ReferenceSurface ref{s.points, s.triangles};
  MeshCheck mc = check_mesh(block, {}, {}, ref);
  CHECK(mc.valid());
  CHECK(mc.checks.size() == 15);
  REQUIRE(mc.reference);
  CHECK(mc.reference->volume == Approx(12));
  CHECK(mc.reference->closed);

  Mesh short_block = test::structured_block(2, 2, 2);  // 2/3 of the reference
  mc = check_mesh(short_block, {}, {}, ref);
  CHECK(failed(mc) == std::vector<std::string>{"ref_distance", "ref_volume", "ref_area"});
  CHECK(mc.check("ref_distance").failures == 4);  // the 4 faces at x = 2

  Mesh hollow = test::structured_block(3, 3, 3);
  hollow.elements.erase(hollow.elements.begin() + 13);  // a missing element: a cavity inside
  const test::Surface hs = test::boundary_surface(test::structured_block(3, 3, 3));
  mc = check_mesh(hollow, {}, {}, ReferenceSurface{hs.points, hs.triangles});
  CHECK(failed(mc) == std::vector<std::string>{"ref_distance", "ref_volume", "ref_area"});
}

TEST_CASE("hexmesh/mesh_check: close_pairs tolerance is exact", "[hexmesh][unit]") {
  Mesh m = test::structured_block(1, 1, 1);
  m.nodes.push_back({100, {1 + 0.9e-3, 1, 1}});
  m.elements.push_back({2, ElementType::Tet4, 2, {100, 3, 2, 6}});  // uses node 100 (valid or not)
  MeshCheckOptions o;
  o.tol = 1e-3;
  CHECK(check_mesh(m, {}, o).check("coincident_nodes").failures == 1);
  o.tol = 0.8e-3;
  CHECK(check_mesh(m, {}, o).check("coincident_nodes").failures == 0);
}

}  // namespace vtm::hexmesh

#include <random>

#include "hexmesh/coincidence.h"

namespace vtm::hexmesh {

TEST_CASE("hexmesh/mesh_check: close_pairs matches brute force", "[hexmesh][property]") {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    const auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::vector<Vec3> pts;
    for (int i = 0; i < 400; ++i) pts.push_back({unit() * 10, unit() * 10, unit() * 0.5});
    const double tol = 0.05;
    for (int i = 0; i < 100; ++i) {  // near copies, some across cell faces
      const Vec3 p = pts[static_cast<std::size_t>(rng() % pts.size())];
      pts.push_back(p + Vec3{(unit() - 0.5) * 0.06, (unit() - 0.5) * 0.06, (unit() - 0.5) * 0.06});
    }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> brute;
    for (std::uint32_t i = 0; i < pts.size(); ++i)
      for (std::uint32_t j = i + 1; j < pts.size(); ++j)
        if (kernel::distance(pts[i], pts[j]) <= tol) brute.emplace_back(i, j);
    const detail::ClosePairs cp = detail::close_pairs(pts, tol);
    CHECK_FALSE(cp.truncated);
    CHECK(cp.pairs == brute);
    CHECK(brute.size() > 50);
  }
}

}  // namespace vtm::hexmesh
