// SPDX-License-Identifier: AGPL-3.0-or-later
// Polygon booleans and the boundary-preserving triangulation of kernel/planar_geometry.h.
//
//   booleans:  A = [0,4]x[0,2], B = [2,6]x[1,3]       triangulation: square with holes
//              +-------+ B                            +---------------+
//          +---|---+   |                              |   ( )   ( )   |  outer 40 points,
//          | A |///|   |   A∩B = [2,4]x[1,2]          |               |  holes 24 points
//          |   +---|---+                              +---------------+
//          +-------+
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

#include "kernel/error.h"
#include "kernel/planar_geometry.h"

using namespace vtm::kernel;

namespace {

Loop2 rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

Loop2 circle(double cx, double cy, double r, int n, bool ccw = true) {
  Loop2 ring;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n * (ccw ? 1 : -1);
    ring.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return ring;
}

double ngon_area(double r, int n) { return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n); }

double total_area(const std::vector<Polygon2>& ps) {
  double a = 0;
  for (const auto& p : ps) a += area(p);
  return a;
}

/// Outer CCW, holes CW, rings start at their smallest vertex.
void check_canonical(const std::vector<Polygon2>& ps) {
  for (const auto& p : ps) {
    CHECK(signed_area(p.outer) > 0);
    CHECK(p.outer.front() == *std::min_element(p.outer.begin(), p.outer.end()));
    for (const auto& h : p.holes) {
      CHECK(signed_area(h) < 0);
      CHECK(h.front() == *std::min_element(h.begin(), h.end()));
    }
  }
}

/// Points on an axis-aligned rectangle boundary, n_x per horizontal side, n_y per vertical side.
Loop2 rectangle_nodes(double w, double h, int n_x, int n_y) {
  Loop2 r;
  for (int i = 0; i < n_x; ++i) r.push_back({w * i / n_x, 0});
  for (int i = 0; i < n_y; ++i) r.push_back({w, h * i / n_y});
  for (int i = 0; i < n_x; ++i) r.push_back({w - w * i / n_x, h});
  for (int i = 0; i < n_y; ++i) r.push_back({0, h - h * i / n_y});
  return r;
}

double tri_area(const Triangulation2& t, const std::array<std::uint32_t, 3>& tri) {
  const auto &a = t.points[tri[0]], &b = t.points[tri[1]], &c = t.points[tri[2]];
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

double min_angle_deg(const Triangulation2& t, const std::array<std::uint32_t, 3>& tri) {
  double m = 180;
  for (int i = 0; i < 3; ++i) {
    const auto &a = t.points[tri[i]], &b = t.points[tri[(i + 1) % 3]], &c = t.points[tri[(i + 2) % 3]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
    m = std::min(m, std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 / std::numbers::pi);
  }
  return m;
}

/// Area of the part of `ring` (simple, any orientation) with x >= c: one Sutherland-Hodgman clip.
double area_right_of(const Loop2& ring, double c) {
  Loop2 clipped;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 a = ring[i], b = ring[(i + 1) % ring.size()];
    if (a[0] >= c) clipped.push_back(a);
    if ((a[0] >= c) != (b[0] >= c)) clipped.push_back({c, a[1] + (b[1] - a[1]) * (c - a[0]) / (b[0] - a[0])});
  }
  return std::abs(signed_area(clipped));
}

// Part 3 of issue 8 (a through hole cutting the edge of a blind pocket): the two faces the
// thin-sheet reasoner intersected, in the pair's frame, as vtmesh decompose built them. The
// top face piece has the 24-gon as a hole (its edges sampled); the bottom face piece's ring
// runs up the pocket's side edge (8.38, 54.41 -> 66.999) and back down a split edge a few ulps
// beside it (8.3767800203987193 vs ...7122): a spike.
const Loop2 kPart3TopOuter{
    {-28.493219979601285, 66.998784488682503}, {-28.493219979601285, -95.031215511317498},
    {28.506780020398715, -95.031215511317498}, {28.506780020398715, 66.998784488682503},
    {8.3767800203987193, 66.998784488682503}, {-14.903219979601285, 66.998784488682503}
};
const Loop2 kPart3TopHole{
    {1.1767800203987164, 56.348784488682497}, {2.160641718106838, 56.219256638898642},
    {2.3388775329090343, 56.195791448720414}, {3.2556906818266782, 55.816035008276742},
    {3.4217800203987174, 55.747238551674627}, {4.2090653195325061, 55.143133294410177},
    {4.3516894679263132, 55.033693936210092}, {4.9557947251907635, 54.2464086370763},
    {5.0652340833908482, 54.103784488682493}, {5.4449905238345266, 53.186971339764852},
    {5.5137869804366346, 53.020882001192817}, {5.6433148302204827, 52.037020303484695},
    {5.6667800203987184, 51.858784488682495}, {5.5372521706148703, 50.874922790974367},
    {5.5137869804366346, 50.696686976172174}, {5.1340305399929562, 49.779873827254534},
    {5.0652340833908482, 49.613784488682498}, {4.4611288261263908, 48.826499189548699},
    {4.3516894679263132, 48.683875041154899}, {3.5644041687925139, 48.079769783890441},
    {3.4217800203987174, 47.970330425690364}, {2.5049668714810736, 47.590573985246692},
    {2.3388775329090343, 47.521777528644577}, {1.3550158352009092, 47.392249678860722},
    {1.1767800203987164, 47.368784488682493}, {0.19291832269059483, 47.498312338466349},
    {0.014682507888398533, 47.521777528644577}, {-0.90213064102924534, 47.901533969088248},
    {-1.0682199796012846, 47.970330425690364}, {-1.8555052787350803, 48.574435682954814},
    {-1.9981294271288839, 48.683875041154899}, {-2.6022346843933306, 49.471160340288691},
    {-2.7116740425934118, 49.613784488682498}, {-3.0914304830370867, 50.530597637600138},
    {-3.1602269396392018, 50.696686976172174}, {-3.2897547894230499, 51.680548673880295},
    {-3.3132199796012856, 51.858784488682495}, {-3.1836921298174374, 52.842646186390624},
    {-3.1602269396392018, 53.020882001192817}, {-2.7804704991955234, 53.937695150110457},
    {-2.7116740425934118, 54.103784488682493}, {-2.1075687853289651, 54.891069787816292},
    {-1.9981294271288839, 55.033693936210092}, {-1.2108441279950881, 55.637799193474549},
    {-1.0682199796012846, 55.747238551674627}, {-0.15140683068364069, 56.126994992118298},
    {0.014682507888398533, 56.195791448720414}, {0.99854420559652368, 56.325319298504269}
};
const Loop2 kPart3Bottom{
    {8.3767800203987122, -95.031215511317498}, {-28.493219979601285, -95.031215511317498},
    {-28.493219979601285, 66.998784488682503}, {-14.903219979601285, 66.998784488682503},
    {-14.903219979601285, 58.270747678866556}, {-14.903219979601285, 54.4087844886825},
    {-2.4776393112598285, 54.4087844886825}, {-2.6022346843933306, 54.2464086370763},
    {-2.7116740425934118, 54.103784488682493}, {-3.0914304830370867, 53.186971339764852},
    {-3.1602269396392018, 53.020882001192817}, {-3.2897547894230499, 52.037020303484695},
    {-3.3132199796012856, 51.858784488682495}, {-3.1836921298174374, 50.874922790974367},
    {-3.1602269396392018, 50.696686976172174}, {-2.7804704991955234, 49.779873827254534},
    {-2.7116740425934118, 49.613784488682498}, {-2.1075687853289651, 48.826499189548699},
    {-1.9981294271288839, 48.683875041154899}, {-1.2108441279950881, 48.079769783890441},
    {-1.0682199796012846, 47.970330425690364}, {-0.15140683068364069, 47.590573985246692},
    {-0.12304434732532599, 47.578825859977101}, {0.014682507888398533, 47.521777528644577},
    {0.99854420559652368, 47.392249678860722}, {1.1767800203987164, 47.368784488682493},
    {2.160641718106838, 47.498312338466349}, {2.3388775329090343, 47.521777528644577},
    {3.2556906818266782, 47.901533969088248}, {3.4217800203987174, 47.970330425690364},
    {4.2090653195325061, 48.574435682954814}, {4.3516894679263132, 48.683875041154899},
    {4.9557947251907635, 49.471160340288691}, {5.0652340833908482, 49.613784488682498},
    {5.4449905238345266, 50.530597637600138}, {5.5137869804366346, 50.696686976172174},
    {5.6433148302204827, 51.680548673880295}, {5.6667800203987184, 51.858784488682495},
    {5.5372521706148703, 52.842646186390624}, {5.5137869804366346, 53.020882001192817},
    {5.1340305399929562, 53.937695150110457}, {5.0652340833908482, 54.103784488682493},
    {4.8311993520572614, 54.4087844886825}, {8.3767800203987193, 54.4087844886825},
    {8.3767800203987193, 58.270747678866556}, {8.3767800203987193, 66.998784488682503}
};


}  // namespace

TEST_CASE("kernel/planar_geometry: square minus a circle polygon", "[kernel][unit]") {
  const Polygon2 square{rectangle(0, 0, 10, 10), {}};
  const Polygon2 disk{circle(5, 5, 3, 64), {}};
  const auto diff = polygon_boolean({square}, {disk}, BooleanOp::Difference);
  REQUIRE(diff.size() == 1);
  REQUIRE(diff[0].holes.size() == 1);
  CHECK(diff[0].outer.size() == 4);
  CHECK(diff[0].holes[0].size() == 64);
  CHECK(area(diff[0]) == Approx(100 - ngon_area(3, 64)).epsilon(1e-12));
  CHECK(diff[0].outer == Loop2{{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  check_canonical(diff);
  const auto inter = polygon_boolean({square}, {disk}, BooleanOp::Intersection);
  REQUIRE(inter.size() == 1);
  CHECK(area(inter[0]) == Approx(ngon_area(3, 64)).epsilon(1e-12));
}

TEST_CASE("kernel/planar_geometry: two overlapping rectangles", "[kernel][unit]") {
  const Polygon2 a{rectangle(0, 0, 4, 2), {}}, b{rectangle(2, 1, 6, 3), {}};
  const auto inter = polygon_boolean({a}, {b}, BooleanOp::Intersection);
  REQUIRE(inter.size() == 1);
  CHECK(inter[0].outer == Loop2{{2, 1}, {4, 1}, {4, 2}, {2, 2}});
  CHECK(total_area(polygon_boolean({a}, {b}, BooleanOp::Difference)) == 6);
  CHECK(total_area(polygon_boolean({b}, {a}, BooleanOp::Difference)) == 6);
  const auto uni = polygon_boolean({a}, {b}, BooleanOp::Union);
  REQUIRE(uni.size() == 1);
  CHECK(uni[0].holes.empty());
  CHECK(area(uni[0]) == 14);
  check_canonical(uni);
  // Overlapping polygons on one side are united first.
  CHECK(total_area(polygon_boolean({a, b}, {}, BooleanOp::Union)) == 14);
  CHECK(polygon_boolean({a}, {Polygon2{rectangle(5, 5, 6, 6), {}}}, BooleanOp::Intersection).empty());
}

TEST_CASE("kernel/planar_geometry: L-shape booleans", "[kernel][unit]") {
  //  +--+      L = [0,2]^2 minus [1,2]x[1,2]; strip S = [0.5,1.5]x[-1,3]
  //  |  |
  //  |  +--+
  //  +-----+
  const Polygon2 l{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, {}};
  const Polygon2 strip{rectangle(0.5, -1, 1.5, 3), {}};
  CHECK(total_area(polygon_boolean({l}, {strip}, BooleanOp::Intersection)) == 1.5);
  const auto pieces = polygon_boolean({l}, {strip}, BooleanOp::Difference);
  REQUIRE(pieces.size() == 2);  // sorted by the first outer vertex: the left piece first
  CHECK(pieces[0].outer.front() == Point2{0, 0});
  CHECK(pieces[1].outer.front() == Point2{1.5, 0});
  CHECK(area(pieces[0]) == 1);
  CHECK(area(pieces[1]) == 0.5);
  const auto filled = polygon_boolean({l}, {Polygon2{rectangle(1, 1, 2, 2), {}}}, BooleanOp::Union);
  REQUIRE(filled.size() == 1);
  CHECK(area(filled[0]) == 4);
  // A ring around a hole, split by the strip: the result keeps no hole.
  const Polygon2 frame{rectangle(0, 0, 3, 3), {rectangle(1, 1, 2, 2)}};
  const auto cut = polygon_boolean({frame}, {Polygon2{rectangle(1.2, -1, 1.8, 4), {}}}, BooleanOp::Difference);
  REQUIRE(cut.size() == 2);
  CHECK(cut[0].holes.empty());
  CHECK(total_area(cut) == Approx(9 - 1 - 0.6 * 2).epsilon(1e-12));
}

TEST_CASE("kernel/planar_geometry: booleans are deterministic and canonical", "[kernel][unit]") {
  const Polygon2 square{rectangle(0, 0, 10, 10), {circle(3, 3, 1, 16)}};
  const Polygon2 disk{circle(6, 6, 4.5, 48), {}};
  // The same operands given with another orientation and start vertex.
  Polygon2 square2 = square;
  std::reverse(square2.outer.begin(), square2.outer.end());
  std::rotate(square2.holes[0].begin(), square2.holes[0].begin() + 5, square2.holes[0].end());
  Polygon2 disk2 = disk;
  std::reverse(disk2.outer.begin(), disk2.outer.end());
  for (auto op : {BooleanOp::Intersection, BooleanOp::Difference, BooleanOp::Union}) {
    const auto r1 = polygon_boolean({square}, {disk}, op);
    const auto r2 = polygon_boolean({square}, {disk}, op);
    const auto r3 = polygon_boolean({square2}, {disk2}, op);
    CHECK(r1 == r2);
    CHECK(r1 == r3);
    check_canonical(r1);
  }
  CHECK_THROWS_AS(polygon_boolean({Polygon2{{{0, 0}, {2, 2}}, {}}}, {square}, BooleanOp::Union), vtm::ContractError);
  CHECK_THROWS_AS(polygon_boolean({square}, {Polygon2{rectangle(0, 0, 1, 1), {{{0.2, 0.2}, {0.5, std::numeric_limits<double>::quiet_NaN()}, {0.8, 0.2}}}}},
                                  BooleanOp::Union),
                  vtm::ContractError);
}

TEST_CASE("kernel/planar_geometry: clean_ring drops zero-length edges and spikes", "[kernel][unit]") {
  // (0,0) (1,0) (1,0) (2,0) (2,1) (2,3) (2,1) (2,2) (0,2): a repeated point, a spike up to (2,3)
  const Loop2 ring{{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 3}, {2, 1}, {2, 2}, {0, 2}};
  CHECK(clean_ring(ring) == Loop2{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {0, 2}});
  // A spike that rounding made a sliver (its return 2e-15 off the way out) goes too; a real
  // notch of width 1e-3 stays.
  CHECK(clean_ring({{0, 0}, {2 + 2e-15, 0}, {2, 3}, {2, 2.5}, {2, 2}, {0, 2}}) ==
        Loop2{{0, 0}, {2 + 2e-15, 0}, {2, 2}, {0, 2}});
  const Loop2 notch{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 1.001}, {2, 1.001}, {2, 2}, {0, 2}};
  CHECK(clean_ring(notch) == notch);
  // Spikes at the ring's start and a ring that is nothing but a spike.
  CHECK(clean_ring({{2, 3}, {2, 1}, {2, 2}, {0, 2}, {0, 0}, {2, 0}, {2, 1}}) ==
        Loop2{{2, 2}, {0, 2}, {0, 0}, {2, 0}, {2, 1}});
  CHECK(clean_ring({{0, 0}, {1, 0}, {2, 0}, {1, 0}}).size() < 3);
}

TEST_CASE("kernel/planar_geometry: booleans accept self-touching and touching rings", "[kernel][unit]") {
  const std::vector<Polygon2> none;
  // A diamond hole touching the square's bottom edge at (2,0), given three ways: as a hole, as
  // a pinched outer ring (the ring passes twice through (2,0)), and that ring reversed and
  // rotated. The result keeps the diamond as a hole sharing the vertex (2,0) with the outer ring.
  //   +-------+
  //   |  /\   |
  //   |  \/   |
  //   +--*----+
  const Loop2 diamond{{2, 0}, {1, 1}, {2, 2}, {3, 1}};
  const Loop2 pinched{{0, 0}, {2, 0}, {1, 1}, {2, 2}, {3, 1}, {2, 0}, {4, 0}, {4, 4}, {0, 4}};
  const Polygon2 expected{{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {2, 2}, {3, 1}, {2, 0}}}};
  Loop2 reversed = pinched;
  std::reverse(reversed.begin(), reversed.end());
  std::rotate(reversed.begin(), reversed.begin() + 3, reversed.end());
  for (const Polygon2& p : {Polygon2{rectangle(0, 0, 4, 4), {diamond}}, Polygon2{pinched, {}}, Polygon2{reversed, {}}}) {
    const auto r = polygon_boolean({p}, none, BooleanOp::Union);
    REQUIRE(r.size() == 1);
    CHECK(r[0] == expected);
    CHECK(area(r[0]) == 14);
    CHECK(contains(r[0], {0.5, 0.5}));
    CHECK_FALSE(contains(r[0], {2, 1}));  // inside the diamond
    CHECK(distance_to_loop(r[0].holes[0], {2, 1}) == Approx(std::sqrt(0.5)));
    CHECK(canonical(r[0]) == r[0]);
    // The result works as an operand again (its hole touches its outer ring), unchanged.
    CHECK(polygon_boolean(r, none, BooleanOp::Union) == r);
    CHECK(polygon_boolean({p}, {Polygon2{rectangle(0, 0, 4, 4), {}}}, BooleanOp::Intersection) == r);
    CHECK(polygon_boolean({Polygon2{rectangle(0, 0, 4, 4), {}}}, {Polygon2{diamond, {}}}, BooleanOp::Difference) == r);
  }
  // A hole meeting the outer ring at a corner.
  const auto corner = polygon_boolean({Polygon2{rectangle(0, 0, 4, 4), {{{0, 0}, {1, 2}, {2, 1}}}}}, none,
                                      BooleanOp::Union);
  REQUIRE(corner.size() == 1);
  CHECK(corner[0] == Polygon2{rectangle(0, 0, 4, 4), {{{0, 0}, {1, 2}, {2, 1}}}});
  CHECK(area(corner[0]) == 14.5);
  // A hole along a run of the left edge: a notch, no hole.
  const auto notch = polygon_boolean({Polygon2{rectangle(0, 0, 4, 4), {rectangle(0, 1, 1, 2)}}}, none, BooleanOp::Union);
  REQUIRE(notch.size() == 1);
  CHECK(notch[0] == Polygon2{{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 2}, {1, 2}, {1, 1}, {0, 1}}, {}});
  CHECK(area(notch[0]) == 15);
  // Two holes touching at (2,2) stay two holes.
  const auto holes = polygon_boolean({Polygon2{rectangle(0, 0, 4, 4), {rectangle(1, 1, 2, 2), rectangle(2, 2, 3, 3)}}},
                                     none, BooleanOp::Union);
  REQUIRE(holes.size() == 1);
  CHECK(holes[0].holes == std::vector<Loop2>{{{1, 1}, {1, 2}, {2, 2}, {2, 1}}, {{2, 2}, {2, 3}, {3, 3}, {3, 2}}});
  CHECK(area(holes[0]) == 14);
  CHECK_FALSE(contains(holes[0], {2.5, 2.5}));
  CHECK(contains(holes[0], {1.5, 2.5}));
  // A hole touching the outer ring at (0,2) and (4,2) splits the square: one polygon, two pieces.
  const auto split = polygon_boolean({Polygon2{rectangle(0, 0, 4, 4), {{{0, 2}, {2, 1}, {4, 2}, {2, 3}}}}}, none,
                                     BooleanOp::Union);
  REQUIRE(split.size() == 1);
  CHECK(split[0] == Polygon2{{{0, 0}, {4, 0}, {4, 2}, {4, 4}, {0, 4}, {0, 2}}, {{{0, 2}, {2, 3}, {4, 2}, {2, 1}}}});
  CHECK(area(split[0]) == 12);
}

TEST_CASE("kernel/planar_geometry: booleans accept rings that share vertices or edges", "[kernel][unit]") {
  const std::vector<Polygon2> none;
  // A figure eight through (1,1): two squares meeting at a vertex, as one ring or two polygons.
  const Loop2 eight{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}};
  const auto apart = polygon_boolean({Polygon2{rectangle(0, 0, 1, 1), {}}, Polygon2{rectangle(1, 1, 2, 2), {}}}, none,
                                     BooleanOp::Union);
  REQUIRE(apart.size() == 1);  // one polygon, its outer ring pinched at (1,1)
  CHECK(apart[0] == Polygon2{eight, {}});
  CHECK(area(apart[0]) == 2);
  CHECK(contains(apart[0], {0.5, 0.5}));
  CHECK(contains(apart[0], {1.5, 1.5}));
  CHECK_FALSE(contains(apart[0], {1.5, 0.5}));
  CHECK(polygon_boolean({Polygon2{eight, {}}}, none, BooleanOp::Union) == apart);
  Loop2 eight2 = eight;
  std::rotate(eight2.begin(), eight2.begin() + 3, eight2.end());
  CHECK(canonical(Polygon2{eight2, {}}) == apart[0]);
  // Two rectangles sharing an edge unite into one; the shared edge's ends stay as vertices.
  const auto shared = polygon_boolean({Polygon2{rectangle(0, 0, 2, 1), {}}, Polygon2{rectangle(0, 1, 2, 2), {}}}, none,
                                      BooleanOp::Union);
  REQUIRE(shared.size() == 1);
  CHECK(shared[0].outer == Loop2{{0, 0}, {2, 0}, {2, 1}, {2, 2}, {0, 2}, {0, 1}});
  // A bow tie (a ring crossing itself at (1,1)): its even-odd region, two triangles.
  const auto bow = polygon_boolean({Polygon2{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, {}}}, none, BooleanOp::Union);
  REQUIRE(bow.size() == 1);
  CHECK(bow[0] == Polygon2{{{0, 0}, {1, 1}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}, {}});
  CHECK(area(bow[0]) == 2);
  // Overlapping holes remove their union; a hole outside its outer ring removes nothing.
  const auto overlap = polygon_boolean({Polygon2{rectangle(0, 0, 4, 4), {rectangle(1, 1, 2, 2), rectangle(1.5, 1.5, 3, 3)}}},
                                       none, BooleanOp::Union);
  REQUIRE(overlap.size() == 1);
  REQUIRE(overlap[0].holes.size() == 1);
  CHECK(overlap[0].holes[0].size() == 8);
  CHECK(area(overlap[0]) == 13);
  const auto outside = polygon_boolean({Polygon2{rectangle(0, 0, 1, 1), {rectangle(2, 2, 3, 3)}}}, none, BooleanOp::Union);
  REQUIRE(outside.size() == 1);
  CHECK(outside[0] == Polygon2{rectangle(0, 0, 1, 1), {}});
  // Zero-length edges, collinear runs and a spike on the outer ring: the square [0,2]^2.
  const Loop2 spiky{{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 3}, {2, 1}, {2, 2}, {0, 2}};
  const auto clean = polygon_boolean({Polygon2{spiky, {}}}, {Polygon2{rectangle(1, -1, 3, 1), {}}}, BooleanOp::Difference);
  REQUIRE(clean.size() == 1);
  CHECK(clean[0].outer == Loop2{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {0, 2}});
  // A ring of nothing but a spike is empty.
  CHECK(polygon_boolean({Polygon2{{{0, 0}, {1, 0}, {2, 0}, {1, 0}}, {}}}, none, BooleanOp::Union).empty());
}

TEST_CASE("kernel/planar_geometry: the faces of issue 8 part 3", "[kernel][unit]") {
  // As built by vtmesh: the bottom ring's spike is dropped, the overlap is the bottom piece.
  const Polygon2 top{kPart3TopOuter, {kPart3TopHole}}, bottom{kPart3Bottom, {}};
  const auto r = polygon_boolean({top}, {bottom}, BooleanOp::Intersection);
  REQUIRE(r.size() == 1);
  CHECK(r[0].holes.empty());
  CHECK(area(r[0]) == Approx(std::abs(signed_area(clean_ring(kPart3Bottom)))).epsilon(1e-12));
  for (const Point2& q : r[0].outer) CHECK((q[0] < 8 || q[1] < 54.41));  // nothing left of the spike
  CHECK(polygon_boolean({top}, {bottom}, BooleanOp::Intersection) == r);
  CHECK(polygon_boolean({bottom}, {top}, BooleanOp::Intersection) == r);
  check_canonical(r);

  // By hand: the plate's bottom face as the 190.66 x 57 rectangle with two holes that overlap,
  // the pocket (12.59 x 23.28 at (28.63, 13.59)) and the 24-gon of radius 4.49 at
  // (43.77, 29.67) that cuts the pocket's edge x = 41.22; the top face has the 24-gon alone.
  const Loop2 plate = rectangle(0, 0, 190.66, 57), pocket = rectangle(28.63, 13.59, 28.63 + 12.59, 13.59 + 23.28);
  const Loop2 hole = circle(43.77, 29.67, 4.49, 24);
  const Polygon2 bottom_face{plate, {pocket, hole}}, top_face{plate, {hole}};
  const double expected = 190.66 * 57 - 12.59 * 23.28 - area_right_of(hole, 28.63 + 12.59);
  for (const auto& [x, y] : {std::pair{top_face, bottom_face}, std::pair{bottom_face, top_face}}) {
    const auto overlap = polygon_boolean({x}, {y}, BooleanOp::Intersection);
    REQUIRE(overlap.size() == 1);
    CHECK(overlap[0].outer == plate);
    REQUIRE(overlap[0].holes.size() == 1);
    // The pocket's 4 corners, the 2 points where the 24-gon crosses x = 41.22, 17 of its vertices.
    CHECK(overlap[0].holes[0].size() == 23);
    CHECK(area(overlap[0]) == Approx(expected).epsilon(1e-13));
    check_canonical(overlap);
  }
  // The same face as one pinch-free ring set given the other way: the union of the openings.
  const auto openings = polygon_boolean({Polygon2{pocket, {}}}, {Polygon2{hole, {}}}, BooleanOp::Union);
  REQUIRE(openings.size() == 1);
  const auto bottom2 = polygon_boolean({Polygon2{plate, {}}}, openings, BooleanOp::Difference);
  CHECK(bottom2 == polygon_boolean({bottom_face}, {}, BooleanOp::Union));
}

TEST_CASE("kernel/planar_geometry: triangulation keeps the boundary points", "[kernel][unit]") {
  const std::vector<Loop2> loops{rectangle_nodes(10, 5, 12, 8), circle(3, 2.5, 1.2, 24, false), circle(7, 2.5, 1, 24)};
  const auto t = triangulate_region(loops, 0.5);
  REQUIRE(t.has_value());
  const Triangulation2& tri = t.value();
  std::size_t n_boundary = 0;
  for (const auto& loop : loops)
    for (const auto& p : loop) CHECK(tri.points[n_boundary++] == p);  // bit for bit, input order
  CHECK(tri.points.size() > n_boundary + 50);
  double sum = 0, worst_angle = 180;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& f : tri.triangles) {
    CHECK(tri_area(tri, f) > 0);
    sum += tri_area(tri, f);
    worst_angle = std::min(worst_angle, min_angle_deg(tri, f));
    for (int i = 0; i < 3; ++i) ++edges[std::minmax(f[i], f[(i + 1) % 3])];
  }
  const double region = 50 - ngon_area(1.2, 24) - ngon_area(1, 24);
  CHECK(sum == Approx(region).epsilon(1e-12));
  // Every boundary edge is in one triangle (no Steiner point on it), every other edge in two.
  std::size_t first = 0, n_boundary_edges = 0;
  for (const auto& loop : loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const auto a = static_cast<std::uint32_t>(first + i), b = static_cast<std::uint32_t>(first + (i + 1) % loop.size());
      const std::pair<std::uint32_t, std::uint32_t> key{std::min(a, b), std::max(a, b)};
      CHECK(edges[key] == 1);
      ++n_boundary_edges;
    }
    first += loop.size();
  }
  std::size_t n_single = 0;
  for (const auto& [e, count] : edges) n_single += count == 1;
  CHECK(n_single == n_boundary_edges);
  INFO("worst angle " << worst_angle);
  CHECK(worst_angle > 15);
  CHECK(triangulate_region(loops, 0.5).value() == tri);
}

TEST_CASE("kernel/planar_geometry: triangulation reports invalid regions", "[kernel][unit]") {
  const Loop2 square = rectangle(0, 0, 4, 4);
  CHECK(triangulate_region({{{0, 0}, {2, 2}, {2, 0}, {0, 1}}}, 0.5).error().code == "self_intersection");
  CHECK(triangulate_region({square, rectangle(5, 1, 6, 2)}, 0.5).error().code == "bad_nesting");
  CHECK(triangulate_region({square, rectangle(1, 1, 3, 3), rectangle(1.5, 1.5, 2, 2)}, 0.5).error().code ==
        "bad_nesting");
  // A hole sharing a corner and two runs of edges with the outer loop.
  CHECK(triangulate_region({square, rectangle(0, 0, 1, 1)}, 0.5).error().code == "self_intersection");
  CHECK(triangulate_region({{{0, 0}, {4, 0}, {4, 0}, {4, 4}, {0, 4}}}, 0.5).error().code == "duplicate_point");
  CHECK(triangulate_region({{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}}}, 0.5).error().code == "duplicate_point");
  CHECK(triangulate_region({square, rectangle(2, 0, 3, 1)}, 0.5).error().code == "self_intersection");
  CHECK(triangulate_region({{{0, 0}, {1, 0}}}, 0.5).error().code == "bad_loop");
  CHECK(triangulate_region({}, 0.5).error().code == "bad_loop");
  CHECK_THROWS_AS(triangulate_region({square}, 0), vtm::ContractError);
  // No interior point is needed for a coarse size: the boundary alone is triangulated.
  const auto coarse = triangulate_region({square}, 100, TriangulateOptions{.smoothing_iterations = 0});
  REQUIRE(coarse.has_value());
  CHECK(coarse.value().points.size() == 4);
  CHECK(coarse.value().triangles.size() == 2);
}

TEST_CASE("kernel/planar_geometry: triangulation of a region pinched at a vertex", "[kernel][unit]") {
  // A diamond hole touching the outer loop at (2,0), the outer loop's second point:
  //   +-------+
  //   |  /\   |
  //   |  \/   |
  //   +--*----+
  const std::vector<Loop2> loops{{{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}}, {{2, 0}, {1, 1}, {2, 2}, {3, 1}}};
  for (const double size : {100.0, 0.4}) {
    INFO("target size " << size);
    const auto t = triangulate_region(loops, size);
    REQUIRE(t.has_value());
    const Triangulation2& tri = t.value();
    CHECK(tri.points[5] == Point2{2, 0});  // the hole's copy of the pinch point ...
    double sum = 0;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const auto& f : tri.triangles) {
      CHECK(tri_area(tri, f) > 0);
      sum += tri_area(tri, f);
      for (int i = 0; i < 3; ++i) {
        CHECK(f[i] != 5);  // ... is in no triangle: they use index 1
        ++edges[std::minmax(f[i], f[(i + 1) % 3])];
      }
      const Point2 c{(tri.points[f[0]][0] + tri.points[f[1]][0] + tri.points[f[2]][0]) / 3,
                     (tri.points[f[0]][1] + tri.points[f[1]][1] + tri.points[f[2]][1]) / 3};
      CHECK(contains(Polygon2{loops[0], {loops[1]}}, c));
    }
    CHECK(sum == Approx(14).epsilon(1e-12));
    // Every boundary edge is one triangle edge; the hole's edges at the pinch use index 1.
    for (const auto& [a, b] : {std::pair{0u, 1u}, {1u, 2u}, {2u, 3u}, {3u, 4u}, {0u, 4u}, {1u, 6u}, {6u, 7u}, {7u, 8u}, {1u, 8u}})
      CHECK(edges[{a, b}] == 1);
    CHECK(triangulate_region(loops, size).value() == tri);
  }
  // No interior point: the 9 boundary edges bound one polygon walked through (2,0) twice, so
  // 9 - 2 triangles (Euler: 8 vertices - 16 edges + 7 triangles = 0 for a disc pinched once).
  const auto coarse = triangulate_region(loops, 100, TriangulateOptions{.smoothing_iterations = 0});
  REQUIRE(coarse.has_value());
  CHECK(coarse.value().points.size() == 9);
  CHECK(coarse.value().triangles.size() == 7);
  // Invalid pinches: a "hole" outside touching the outer loop, the hole folded into the outer
  // loop as one self-touching loop, a hole vertex inside an outer edge (no shared vertex).
  CHECK(triangulate_region({loops[0], {{2, 0}, {3, -1}, {1, -1}}}, 1).error().code == "bad_nesting");
  CHECK(triangulate_region({{{0, 0}, {2, 0}, {1, 1}, {2, 2}, {3, 1}, {2, 0}, {4, 0}, {4, 4}, {0, 4}}}, 1).error().code ==
        "bad_nesting");
  CHECK(triangulate_region({rectangle(0, 0, 4, 4), loops[1]}, 1).error().code == "self_intersection");
}
