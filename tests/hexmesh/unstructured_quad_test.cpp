// SPDX-License-Identifier: AGPL-3.0-or-later
// All-quad meshes of planar faces with holes that keep the boundary nodes exactly
// (hexmesh/unstructured_quad.h).
//
//   plate with 1..3 holes (40 outer nodes, 24 per hole)     L-shape          T-shape
//   +---------------------------+                           +--+             +--------+
//   |   ( )      ( )      ( )   |                           |  |             +--+  +--+
//   +---------------------------+                           |  +-----+          |  |
//                                                           +--------+          +--+
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "hexmesh/unstructured_quad.h"
#include "kernel/error.h"
#include "tests/hexmesh/mesh_checks.h"
#include "tests/hexmesh/unpaved_faces.h"

using namespace vtm::hexmesh;
using vtm::kernel::Plane;
using vtm::kernel::Vec3;
using vtm::test::Loop;

namespace {

struct Plate {
  const char* name;
  std::vector<Loop> loops;
  double target_size;
};

std::vector<Plate> plates() {
  using vtm::test::circle_loop;
  using vtm::test::rectangle_loop;
  return {
      {"1 hole", {rectangle_loop(0, 0, 10, 6, 12, 8), circle_loop(5, 3, 2, 24)}, 0.7},
      {"2 holes", {rectangle_loop(0, 0, 14, 6, 13, 7), circle_loop(3.5, 3, 1.6, 24), circle_loop(10.5, 3, 1.6, 24)}, 0.7},
      {"3 holes",
       {rectangle_loop(0, 0, 18, 6, 13, 7), circle_loop(3, 3, 1.5, 24), circle_loop(9, 3, 1.5, 24),
        circle_loop(15, 3, 1.5, 24)},
       0.8},
  };
}

/// A polygon outline with `per_side[k]` equal segments on side k.
Loop polyline_loop(const std::vector<Vec3>& corners, const std::vector<int>& per_side) {
  Loop loop;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vec3 a = corners[k], b = corners[(k + 1) % corners.size()];
    for (int i = 0; i < per_side[k]; ++i) loop.push_back(a + (static_cast<double>(i) / per_side[k]) * (b - a));
  }
  return loop;
}

/// Shortest over longest edge, the worst over the quads: a scaled Jacobian does not see an edge
/// collapsing (a thin rectangle has right angles), this does.
double worst_edge_ratio(const QuadMesh& m) {
  double worst = 1;
  for (const auto& q : m.quads) {
    double lo = 1e300, hi = 0;
    for (int i = 0; i < 4; ++i) {
      const double l = distance(m.points[q[i]], m.points[q[(i + 1) % 4]]);
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
    worst = std::min(worst, lo / hi);
  }
  return worst;
}

double region_area(const std::vector<Loop>& loops, Vec3 normal) {
  double a = std::abs(vtm::test::loop_area(loops[0], normal));
  for (std::size_t l = 1; l < loops.size(); ++l) a -= std::abs(vtm::test::loop_area(loops[l], normal));
  return a;
}

/// Every invariant of the header's Post, and the quality goal.
void check_mesh(const QuadMesh& m, const std::vector<Loop>& loops, Vec3 normal, double min_quality,
                double min_edge_ratio = 0.05) {
  std::vector<std::size_t> sizes;
  std::size_t k = 0;
  for (const Loop& loop : loops) {
    sizes.push_back(loop.size());
    for (const Vec3& p : loop) CHECK(m.points[k++] == p);  // the input nodes, bit for bit
  }
  const auto violations = vtm::test::quad_conformity(m, sizes);
  for (const auto& v : violations) INFO(v);
  CHECK(violations.empty());
  double area = 0;
  for (const auto& q : m.quads) area += vtm::test::quad_area(m, q, normal);
  CHECK(area == Approx(region_area(loops, normal)).epsilon(1e-9));
  for (std::size_t v = m.n_boundary; v < m.points.size(); ++v)
    CHECK(std::abs(dot(m.points[v] - m.points[0], normalized(normal))) < 1e-9);
  const QualitySummary s = summarize(vtm::test::quad_jacobians(m, normal));
  const double ratio = worst_edge_ratio(m);
  std::cout << "  quads " << m.quads.size() << ", points " << m.points.size() << ": " << describe(s)
            << ", worst edge ratio " << ratio << "\n";
  CHECK(s.min >= min_quality);
  CHECK(ratio >= min_edge_ratio);
}

/// The Post that matters for a sweep, quality apart: the input nodes bit for bit, a conforming
/// mesh tiling the region, every quad positive at all four corners. Returns the worst scaled
/// Jacobian.
double check_valid(const QuadMesh& m, const std::vector<Loop>& loops, Vec3 normal) {
  std::vector<std::size_t> sizes;
  std::size_t k = 0;
  bool exact = true;
  for (const Loop& loop : loops) {
    sizes.push_back(loop.size());
    for (const Vec3& p : loop) exact = exact && k < m.points.size() && m.points[k++] == p;
  }
  CHECK(exact);
  const auto violations = vtm::test::quad_conformity(m, sizes);
  std::string text;
  for (const auto& v : violations) text += v + "; ";
  INFO(text);
  CHECK(violations.empty());
  double area = 0;
  for (const auto& q : m.quads) area += vtm::test::quad_area(m, q, normal);
  CHECK(area == Approx(region_area(loops, normal)).epsilon(1e-9));
  const double worst = summarize(vtm::test::quad_jacobians(m, normal)).min;
  CHECK(worst > 0);
  return worst;
}

}  // namespace

TEST_CASE("hexmesh/unstructured_quad: plates with circular holes", "[hexmesh][unit]") {
  for (const Plate& plate : plates()) {
    INFO(plate.name);
    const auto start = std::chrono::steady_clock::now();
    const auto m = unstructured_quad(plate.loops, Plane{{0, 0, 0}, {0, 0, 1}}, plate.target_size);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    INFO(m.error().message);
    REQUIRE(m.has_value());
    std::cout << "unstructured_quad " << plate.name << " (" << ms << " ms)\n";
    check_mesh(m.value(), plate.loops, {0, 0, 1}, 0.3);
    CHECK(unstructured_quad(plate.loops, Plane{{0, 0, 0}, {0, 0, 1}}, plate.target_size).value() == m.value());
  }
}

TEST_CASE("hexmesh/unstructured_quad: small bolt holes in a coarse plate, no collapsed edge", "[hexmesh][unit]") {
  // A flange-like plate: outer spacing ~ the target size, holes of radius 1.5 with 32 nodes
  // (spacing 0.3, 1/20 of the target). Maximising the scaled Jacobian alone drove interior
  // nodes onto each other here (shortest/longest edge of a quad ~0.003, nodes 1e-4 apart in
  // a flange of the t_section model), which the scaled Jacobian does not see.
  using vtm::test::circle_loop;
  const std::vector<Loop> loops{vtm::test::rectangle_loop(0, 0, 60, 25, 10, 4), circle_loop(15, 15, 1.5, 32),
                                circle_loop(45, 15, 1.5, 32)};
  const auto m = unstructured_quad(loops, Plane{{0, 0, 0}, {0, 0, 1}}, 5.75);
  INFO(m.error().message);
  REQUIRE(m.has_value());
  std::cout << "unstructured_quad bolt holes\n";
  check_mesh(m.value(), loops, {0, 0, 1}, 0.3);
}

TEST_CASE("hexmesh/unstructured_quad: L- and T-shapes, corners on either parity", "[hexmesh][unit]") {
  const std::vector<Vec3> l_corners{{0, 0, 0}, {6, 0, 0}, {6, 2, 0}, {2, 2, 0}, {2, 6, 0}, {0, 6, 0}};
  const std::vector<Vec3> t_corners{{2, 0, 0}, {4, 0, 0}, {4, 4, 0}, {6, 4, 0}, {6, 6, 0}, {0, 6, 0}, {0, 4, 0}, {2, 4, 0}};
  const std::vector<std::pair<const char*, Loop>> shapes{
      {"L even sides", polyline_loop(l_corners, {12, 4, 8, 8, 4, 12})},
      {"L odd sides", polyline_loop(l_corners, {9, 3, 6, 6, 3, 9})},
      {"T even sides", polyline_loop(t_corners, {4, 8, 4, 4, 12, 4, 4, 8})},
      {"T odd sides", polyline_loop(t_corners, {3, 7, 3, 3, 9, 3, 3, 7})},
  };
  for (const auto& [name, loop] : shapes) {
    INFO(name);
    std::cout << "unstructured_quad " << name << "\n";
    const auto m = unstructured_quad({loop}, Plane{{0, 0, 0}, {0, 0, 1}}, 0.5);
    INFO(m.error().message);
    REQUIRE(m.has_value());
    check_mesh(m.value(), {loop}, {0, 0, 1}, 0.3);
  }
}

TEST_CASE("hexmesh/unstructured_quad: tilted plane and clockwise input", "[hexmesh][unit]") {
  // The 1-hole plate rotated about the axis (1, 1, 0) by 30 degrees and moved; loops reversed.
  const Vec3 axis = normalized(Vec3{1, 1, 0}), shift{3, -2, 7};
  const double c = std::cos(0.5236), s = std::sin(0.5236);
  auto rotate = [&](Vec3 p) { return c * p + s * cross(axis, p) + (1 - c) * dot(axis, p) * axis + shift; };
  std::vector<Loop> loops = plates()[0].loops;
  for (Loop& loop : loops) {
    for (Vec3& p : loop) p = rotate(p);
    std::reverse(loop.begin(), loop.end());
  }
  const Vec3 normal = rotate(Vec3{0, 0, 1}) - rotate(Vec3{0, 0, 0});
  const auto m = unstructured_quad(loops, Plane{loops[0][3], normal}, 0.7);
  INFO(m.error().message);
  REQUIRE(m.has_value());
  check_mesh(m.value(), loops, normal, 0.3);
  // The quads face the plane's normal: the flipped normal gives the mirrored orientation.
  const auto flipped = unstructured_quad(loops, Plane{loops[0][3], -normal}, 0.7);
  REQUIRE(flipped.has_value());
  check_mesh(flipped.value(), loops, -normal, 0.3);
}

TEST_CASE("hexmesh/unstructured_quad: random plates with holes", "[hexmesh][property]") {
  // Rectangles with up to 3 circular holes; boundary spacings 0.7..1.4 times the target size,
  // gaps between loops of at least 2.8 target sizes (narrower gaps make quads span the gap).
  double worst = 1;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    auto uniform = [&](double a, double b) { return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    const double w = uniform(6, 20), h = uniform(4, 10), target = uniform(0.3, 1.0), gap = 2.8 * target;
    auto count = [&](double length) { return std::max(2, static_cast<int>(std::lround(length / (target * uniform(0.7, 1.4))))); };
    std::vector<Loop> loops{vtm::test::rectangle_loop(0, 0, w, h, count(w), count(h))};
    std::vector<std::array<double, 3>> holes;
    for (int attempt = 0; attempt < 20 && holes.size() < 3; ++attempt) {
      const double r = uniform(0.5, std::min(w, h) / 4), cx = uniform(r + gap, w - r - gap), cy = uniform(r + gap, h - r - gap);
      bool clear = cx > r + gap && cx < w - r - gap && cy > r + gap && cy < h - r - gap;
      for (const auto& o : holes) clear = clear && std::hypot(o[0] - cx, o[1] - cy) > o[2] + r + gap;
      if (!clear) continue;
      holes.push_back({cx, cy, r});
      loops.push_back(vtm::test::circle_loop(cx, cy, r, std::max(6, 2 * count(std::numbers::pi * r))));
    }
    const auto m = unstructured_quad(loops, Plane{{0, 0, 0}, {0, 0, 1}}, target);
    INFO(m.error().message);
    REQUIRE(m.has_value());
    std::vector<std::size_t> sizes;
    for (const Loop& loop : loops) sizes.push_back(loop.size());
    CHECK(vtm::test::quad_conformity(m.value(), sizes).empty());
    double area = 0;
    for (const auto& q : m.value().quads) area += vtm::test::quad_area(m.value(), q, {0, 0, 1});
    CHECK(area == Approx(region_area(loops, {0, 0, 1})).epsilon(1e-9));
    const double q = summarize(vtm::test::quad_jacobians(m.value(), {0, 0, 1})).min;
    CHECK(q >= 0.3);
    CHECK(worst_edge_ratio(m.value()) >= 0.05);
    worst = std::min(worst, q);
  }
  std::cout << "unstructured_quad random plates: worst min scaled Jacobian " << worst << "\n";
}

TEST_CASE("hexmesh/unstructured_quad: diagnostics", "[hexmesh][unit]") {
  using vtm::test::circle_loop;
  using vtm::test::rectangle_loop;
  const Plane xy{{0, 0, 0}, {0, 0, 1}};
  const Loop outer = rectangle_loop(0, 0, 10, 6, 12, 8);
  Loop odd = outer;
  odd.push_back({0, 0.5, 0});
  CHECK(unstructured_quad({odd}, xy, 0.7).error().code == "odd_loop");
  CHECK(unstructured_quad({outer, circle_loop(5, 3, 1, 23)}, xy, 0.7).error().code == "odd_loop");
  CHECK(unstructured_quad({outer, circle_loop(15, 3, 1, 24)}, xy, 0.7).error().code == "bad_nesting");
  CHECK(unstructured_quad({outer, {{4, 2, 0}, {6, 2, 0}, {5, 4, 0}}}, xy, 0.7).error().code == "bad_loop");
  CHECK(unstructured_quad({}, xy, 0.7).error().code == "bad_loop");
  Loop bent = outer;
  bent[5].z = 0.1;
  CHECK(unstructured_quad({bent}, xy, 0.7).error().code == "not_planar");
  const Loop bowtie{{0, 0, 0}, {2, 0, 0}, {4, 2, 0}, {4, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  CHECK(unstructured_quad({bowtie}, xy, 0.7).error().code == "self_intersection");
  CHECK_THROWS_AS(unstructured_quad({outer}, xy, 0), vtm::ContractError);
  // A single four-node loop is one quad, counter-clockwise w.r.t. the normal.
  const Loop quad{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
  const auto one = unstructured_quad({quad}, xy, 0.7);
  REQUIRE(one.has_value());
  CHECK(one.value().quads == std::vector<std::array<std::uint32_t, 4>>{{0, 3, 2, 1}});
  const Loop dart{{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}};
  CHECK(unstructured_quad({dart}, xy, 0.7).error().code == "inverted");
}

TEST_CASE("hexmesh/unstructured_quad: a triangle whose sides have 2, 3 and 1 segments", "[hexmesh][unit]") {
  // The face of a random part (a triangular web): every other node as the coarse boundary is
  // one coarse triangle whichever the parity, and one of its corners is a node in the middle
  // of a side; as the corner of a single quad its angle was 180 degrees ("quad 0 stays
  // non-positive" in both parities). The coarse triangle is split at its centroid instead.
  const Loop loop = polyline_loop({{0, 0, 0}, {0, 10.97, 0}, {7.89, 0, 0}}, {2, 3, 1});
  const auto m = unstructured_quad({loop}, Plane{{0, 0, 0}, {0, 0, 1}}, 5.35);
  INFO(m.error().message);
  REQUIRE(m.has_value());
  std::cout << "unstructured_quad triangle 2-3-1\n";
  check_mesh(m.value(), {loop}, {0, 0, 1}, 0.2);
}

TEST_CASE("hexmesh/unstructured_quad: a short edge of the input boundary is no collapsed edge", "[hexmesh][unit]") {
  // A plate with a jog of 0.05 in its left side (a random part's face): the quad on the jog's
  // edge has it as its shortest edge, 0.01 of its longest, which the boundary imposes (it was
  // refused as a collapsed edge). Only edges the mesher makes must stay >= 1/20 of their
  // quad's longest.
  const Loop loop = polyline_loop({{0, 0, 0}, {20, 0, 0}, {20, 20, 0}, {0.05, 20, 0}, {0.05, 10, 0}, {0, 10, 0}},
                                  {4, 4, 4, 2, 1, 3});
  const auto m = unstructured_quad({loop}, Plane{{0, 0, 0}, {0, 0, 1}}, 5);
  INFO(m.error().message);
  REQUIRE(m.has_value());
  std::cout << "unstructured_quad short input edge\n";
  check_mesh(m.value(), {loop}, {0, 0, 1}, 0.2, 0.05 / 5.1);
  // Every other edge of every quad stays >= 1/20 of the quad's longest.
  for (const auto& q : m.value().quads) {
    double hi = 0;
    for (int i = 0; i < 4; ++i) hi = std::max(hi, distance(m.value().points[q[i]], m.value().points[q[(i + 1) % 4]]));
    for (int i = 0; i < 4; ++i) {
      const double l = distance(m.value().points[q[i]], m.value().points[q[(i + 1) % 4]]);
      if (l < 0.06) continue;  // the jog's edge
      CHECK(l >= 0.05 * hi);
    }
  }
}

TEST_CASE("hexmesh/unstructured_quad: faces of random parts the splitting cannot mesh", "[hexmesh][unit]") {
  // Narrow bands, a ring whose hole nearly touches its rim, a bore notched into a side: every
  // other boundary node crosses itself, or the split quads stay folded, in both parities
  // (split_only fails, as it did in `vtmesh mesh`); the recombination meshes them.
  for (const vtm::test::PavedFace& face : vtm::test::unpaved_random_faces()) {
    INFO(face.name);
    UnstructuredQuadOptions split_only;
    split_only.method = PaveMethod::split_only;
    CHECK_FALSE(unstructured_quad(face.loops, face.plane, face.size, split_only).has_value());
    const auto start = std::chrono::steady_clock::now();
    const auto m = unstructured_quad(face.loops, face.plane, face.size);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    INFO(m.error().message);
    REQUIRE(m.has_value());
    const double worst = check_valid(m.value(), face.loops, face.plane.normal);
    std::cout << "unstructured_quad " << face.name << ": " << m.value().quads.size() << " quads, worst scaled Jacobian "
              << worst << " (" << ms << " ms)\n";
    CHECK(unstructured_quad(face.loops, face.plane, face.size).value() == m.value());
  }
}

TEST_CASE("hexmesh/unstructured_quad: four-node holes and a four-node outer loop with a hole", "[hexmesh][unit]") {
  // Their coarse boundary would have two nodes: only the recombination can mesh them.
  const Loop outer = vtm::test::rectangle_loop(0, 0, 10, 6, 12, 8);
  const Loop square_hole{{4, 2, 0}, {4, 4, 0}, {6, 4, 0}, {6, 2, 0}};
  const auto m = unstructured_quad({outer, square_hole}, Plane{{0, 0, 0}, {0, 0, 1}}, 0.7);
  INFO(m.error().message);
  REQUIRE(m.has_value());
  check_valid(m.value(), {outer, square_hole}, {0, 0, 1});
  UnstructuredQuadOptions split_only;
  split_only.method = PaveMethod::split_only;
  CHECK(unstructured_quad({outer, square_hole}, Plane{{0, 0, 0}, {0, 0, 1}}, 0.7, split_only).error().code == "bad_loop");
  const Loop big{{-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 10, 0}};
  const Loop hole = vtm::test::circle_loop(0, 0, 3, 12);
  const auto one = unstructured_quad({big, hole}, Plane{{0, 0, 0}, {0, 0, 1}}, 3);
  INFO(one.error().message);
  REQUIRE(one.has_value());
  check_valid(one.value(), {big, hole}, {0, 0, 1});
}

namespace {

/// A closed polygon through `corners` with about `spacing` (times a random factor 0.6..1.6
/// per side) between nodes; one more node on the longest side if the count is odd.
Loop random_outline(const std::vector<Vec3>& corners, double spacing, std::mt19937_64& rng) {
  auto uniform = [&](double a, double b) { return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  std::vector<int> per_side;
  std::size_t longest = 0;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const double l = distance(corners[k], corners[(k + 1) % corners.size()]);
    per_side.push_back(std::max(1, static_cast<int>(std::lround(l / (spacing * uniform(0.6, 1.6))))));
    if (l > distance(corners[longest], corners[(longest + 1) % corners.size()])) longest = k;
  }
  int total = 0;
  for (int n : per_side) total += n;
  if (total % 2 != 0) ++per_side[longest];
  return polyline_loop(corners, per_side);
}

/// Thin, C-shaped, comb-like and nearly pinched regions (kind = seed % 4), seeded.
std::vector<Loop> narrow_region(std::uint64_t seed, double& target) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double a, double b) { return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double pi = std::numbers::pi;
  std::vector<Vec3> c;
  switch (seed % 4) {
    case 0: {  // a thin strip, bent once
      const double w = uniform(5, 20), h = w * uniform(0.01, 0.15), bend = uniform(-0.5, 0.5) * w;
      c = {{0, 0, 0}, {w, 0, 0}, {w + bend, w, 0}, {w + bend - h, w, 0}, {w - h, h, 0}, {0, h, 0}};
      target = uniform(0.3, 1.5) * h * uniform(1, 8);
      break;
    }
    case 1: {  // a C: a thin annular sector of 180..340 degrees, arcs as polylines
      const double r = uniform(2, 8), t = r * uniform(0.03, 0.3), sweep = uniform(pi, 1.9 * pi);
      const int n = static_cast<int>(uniform(6, 24));
      for (int i = 0; i <= n; ++i) c.push_back({(r + t) * std::cos(sweep * i / n), (r + t) * std::sin(sweep * i / n), 0});
      for (int i = n; i >= 0; --i) c.push_back({r * std::cos(sweep * i / n), r * std::sin(sweep * i / n), 0});
      target = uniform(0.5, 3) * t;
      break;
    }
    case 2: {  // a comb: a base with 2..6 narrow teeth
      const int teeth = static_cast<int>(uniform(2, 7));
      const double tooth = uniform(0.2, 1), gap = uniform(0.1, 1), base = uniform(0.2, 1), height = uniform(2, 6);
      const double w = teeth * tooth + (teeth - 1) * gap;
      c = {{0, 0, 0}, {w, 0, 0}};
      for (int k = teeth - 1; k >= 0; --k) {
        const double x0 = k * (tooth + gap), x1 = x0 + tooth;
        c.push_back({x1, base + height, 0});
        c.push_back({x0, base + height, 0});
        if (k > 0) c.insert(c.end(), {{x0, base, 0}, {x0 - gap, base, 0}});
      }
      target = uniform(0.5, 2) * std::min({tooth, gap, base});
      break;
    }
    default: {  // a disk with a hole that nearly touches its rim
      const double r = uniform(4, 10), hole = r * uniform(0.3, 0.7), gap = r * uniform(0.005, 0.08);
      const int n = 2 * static_cast<int>(uniform(6, 20)), m = 2 * static_cast<int>(uniform(4, 20));
      target = uniform(0.1, 0.5) * r;
      const double cx = r * std::cos(pi / n) - hole - gap;  // the gap to the outer polygon's edge
      Loop inner;
      for (int i = 0; i < m; ++i) inner.push_back({cx + hole * std::cos(2 * pi * i / m), -hole * std::sin(2 * pi * i / m), 0});
      for (int i = 0; i < n; ++i) c.push_back({r * std::cos(2 * pi * i / n), r * std::sin(2 * pi * i / n), 0});
      return {c, inner};
    }
  }
  return {random_outline(c, target, rng)};
}

}  // namespace

TEST_CASE("hexmesh/unstructured_quad: random narrow regions", "[hexmesh][property]") {
  // Thin strips, C-shapes, combs and rings pinched nearly shut, each with random node
  // spacings per side: positive quads and the exact boundary on every one.
  double worst = 1;
  int recombined = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    INFO("seed " << seed);
    double target = 1;
    const std::vector<Loop> loops = narrow_region(seed, target);
    const Plane xy{{0, 0, 0}, {0, 0, 1}};
    UnstructuredQuadOptions split_only;
    split_only.method = PaveMethod::split_only;
    recombined += !unstructured_quad(loops, xy, target, split_only).has_value();
    const auto m = unstructured_quad(loops, xy, target);
    INFO(m.error().message);
    REQUIRE(m.has_value());
    worst = std::min(worst, check_valid(m.value(), loops, {0, 0, 1}));
  }
  std::cout << "unstructured_quad random narrow regions: " << recombined << " of 200 recombined, worst scaled Jacobian "
            << worst << "\n";
  CHECK(recombined > 0);  // the generator reaches the fallback
}
