// SPDX-License-Identifier: AGPL-3.0-or-later
// The node correspondence of two quad meshes of one structure (hexmesh/mesh_correspondence.h).
//
//   source  1---2---3        target  11--12--13   (the same grid, numbered apart; in the
//           | 0 | 1 |                |   |   |     wound section the target's quads run the
//           4---5---6                14--15--16    other way round)
#include <catch2/catch.hpp>

#include "hexmesh/mesh_correspondence.h"

using namespace vtm::hexmesh;

namespace {
const Quads kSource{{1, 2, 5, 4}, {2, 3, 6, 5}};
}

TEST_CASE("quad_correspondence maps a grid onto its copy from boundary seeds", "[correspondence]") {
  const Quads target{{11, 12, 15, 14}, {12, 13, 16, 15}};
  const auto m = quad_correspondence(kSource, target, {{1, 11}, {2, 12}, {3, 13}});
  REQUIRE(m.has_value());
  const std::map<std::uint32_t, std::uint32_t> want{{1, 11}, {2, 12}, {3, 13}, {4, 14}, {5, 15}, {6, 16}};
  CHECK(m.value() == want);
  SECTION("whatever the target's winding and quad order") {
    const Quads wound{{13, 16, 15, 12}, {11, 14, 15, 12}};
    const auto w = quad_correspondence(kSource, wound, {{1, 11}, {2, 12}, {3, 13}});
    REQUIRE(w.has_value());
    CHECK(w.value() == want);
  }
}

TEST_CASE("quad_correspondence refuses meshes of another structure", "[correspondence]") {
  SECTION("another quad count") {
    const auto m = quad_correspondence(kSource, {{11, 12, 15, 14}}, {{1, 11}});
    REQUIRE_FALSE(m.has_value());
    CHECK(m.error().code == "structure");
  }
  SECTION("seeds that twist the grid") {
    const Quads target{{11, 12, 15, 14}, {12, 13, 16, 15}};
    CHECK_FALSE(quad_correspondence(kSource, target, {{1, 11}, {2, 12}, {3, 16}}).has_value());
  }
  SECTION("no seed reaches the quads") {
    const Quads target{{11, 12, 15, 14}, {12, 13, 16, 15}};
    CHECK_FALSE(quad_correspondence(kSource, target, {}).has_value());
  }
}
