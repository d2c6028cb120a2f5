// SPDX-License-Identifier: AGPL-3.0-or-later
// Corners of polylines and closed polygons: the points where they turn, not the points the
// booleans leave on a straight run.
#include <catch2/catch.hpp>

#include <algorithm>

#include "kernel/error.h"
#include "kernel/polyline.h"

using namespace vtm;
using namespace vtm::kernel;

TEST_CASE("kernel/polyline: an open polyline turns at its interior corners only", "[kernel][unit]") {
  const std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {3, 3, 0}};
  CHECK(polyline_corners(p) == std::vector<std::size_t>{2, 4});
  CHECK(polyline_length(p) == Approx(4 + std::sqrt(2.0)));
}

TEST_CASE("kernel/polyline: a closed polygon's corners, its first point included, walked either way", "[kernel][unit]") {
  // A square with a point in the middle of each side, starting in the middle of the bottom
  // side: the start is no corner, the four corners are.
  const std::vector<Vec3> sq{{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}, {0, 2, 0}, {0, 1, 0}, {0, 0, 0}};
  CHECK(polygon_corners(sq) == std::vector<std::size_t>{1, 3, 5, 7});
  std::vector<Vec3> rev(sq.rbegin(), sq.rend());  // point i of sq is point 7 - i of rev
  std::vector<std::size_t> back;
  for (std::size_t i : polygon_corners(rev)) back.push_back(7 - i);
  std::sort(back.begin(), back.end());
  CHECK(back == polygon_corners(sq));
  // Starting at a corner: index 0 is one.
  std::vector<Vec3> rot(sq.begin() + 1, sq.end());
  rot.push_back(sq.front());
  CHECK(polygon_corners(rot) == std::vector<std::size_t>{0, 2, 4, 6});
}

TEST_CASE("kernel/polyline: coincident points and degenerate polygons", "[kernel][unit]") {
  // A doubled point at a corner is looked past: the corner is found once per copy that has
  // distinct neighbours, none on the straight runs.
  const std::vector<Vec3> tri{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const auto c = polygon_corners(tri);
  CHECK(std::find(c.begin(), c.end(), 0u) != c.end());
  CHECK(std::find(c.begin(), c.end(), 3u) != c.end());
  CHECK(polygon_corners({{0, 0, 0}, {1, 0, 0}}).empty());
}

TEST_CASE("kernel/polyline: the point at a fraction of the length", "[kernel][unit]") {
  const std::vector<Vec3> p{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}};
  CHECK(kernel::distance(polyline_point_at(p, 0), p[0]) == Approx(0).margin(1e-12));
  CHECK(kernel::distance(polyline_point_at(p, 0.25), {1, 0, 0}) == Approx(0).margin(1e-12));
  CHECK(kernel::distance(polyline_point_at(p, 0.75), {2, 1, 0}) == Approx(0).margin(1e-12));
  CHECK(kernel::distance(polyline_point_at(p, 1), p[2]) == Approx(0).margin(1e-12));
  CHECK_THROWS_AS(polyline_point_at({}, 0.5), ContractError);
}
