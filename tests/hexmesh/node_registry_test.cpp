// SPDX-License-Identifier: AGPL-3.0-or-later
// The node registry (hexmesh/node_registry.h): points within the tolerance share an id, also
// across the bin cells (side 4 * tol) and after the table has grown.
//
//   cell -1 | cell 0          p on the boundary x = 0 of two cells, q at x = -0.9 tol in
//        q  p                 the cell below: the same node.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "hexmesh/node_registry.h"
#include "kernel/error.h"

using vtm::hexmesh::NodeRegistry;
using vtm::kernel::Vec3;

TEST_CASE("hexmesh/node_registry: ids in registration order, points within tol shared", "[hexmesh][unit]") {
  const double tol = 1e-3;
  NodeRegistry r(tol);
  CHECK(r.at({0, 0, 0}) == 1);
  CHECK(r.at({1, 0, 0}) == 2);
  CHECK(r.at({-0.9 * tol, 0, 0}) == 1);                 // the cell below x = 0
  CHECK(r.at({1, 0.6 * tol, -0.6 * tol}) == 2);         // sqrt(0.72) tol: within
  CHECK(r.at({1 + 0.8 * tol, 0.8 * tol, 0}) == 3);      // sqrt(1.28) tol: a new node
  CHECK(r.at({0, 0, 1.5 * tol}) == 4);
  CHECK(r.at({0, 0, 0.75 * tol}) == 1);                 // within tol of 1 and of 4: the first
  REQUIRE(r.points().size() == 4);
  CHECK(r.points()[2] == Vec3{1 + 0.8 * tol, 0.8 * tol, 0});
  CHECK_THROWS_AS(NodeRegistry(0), vtm::ContractError);
}

TEST_CASE("hexmesh/node_registry: a 40^3 lattice found again after growing, jittered by < tol", "[hexmesh][unit]") {
  const double tol = 1e-7;
  NodeRegistry r(tol);
  const int n = 40;
  auto lattice = [&](int i, int j, int k) { return Vec3{0.31 * i - 5, 0.27 * j + 100, -0.23 * k}; };
  std::uint32_t expected = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) REQUIRE(r.at(lattice(i, j, k)) == ++expected);
  std::mt19937_64 rng(20240611);
  auto jitter = [&] { return (static_cast<double>(rng() >> 11) / 9007199254740992.0 * 2 - 1) * 0.57 * tol; };
  std::uint32_t id = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        ++id;
        const Vec3 p = lattice(i, j, k) + Vec3{jitter(), jitter(), jitter()};  // |offset| < tol
        INFO("lattice point " << i << " " << j << " " << k);
        REQUIRE(r.at(p) == id);
      }
  CHECK(r.points().size() == static_cast<std::size_t>(n * n * n));
  CHECK(r.at(lattice(0, 0, 0) + Vec3{0, 0, 2 * tol}) == id + 1);
}
