// SPDX-License-Identifier: AGPL-3.0-or-later
// The 2D booleans of kernel/planar_geometry.h on Epeck (README "Toolchain notes": CGAL wall).
//
// An operand ring that is a simple polygon (and a polygon whose holes are valid in CGAL's sense)
// goes into the Polygon_set_2 directly. Any other ring (self-touching, touching or sharing edges
// with another ring, crossing itself, with zero-area spikes) is turned into its even-odd region
// first: the arrangement of its segments (exact intersections, overlaps counted per edge),
// faces labelled by the parity of the segments crossed from the unbounded face, and every odd
// face added by symmetric difference as the simple loops its boundary cycles split into at
// repeated vertices (each face is the XOR of those loops: they are nested or disjoint).
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_with_history_2.h>
#include <CGAL/Boolean_set_operations_2/Gps_polygon_validation.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <iterator>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "kernel/error.h"
#include "kernel/planar_geometry.h"

namespace vtm::kernel {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using EPoint = EK::Point_2;
using EPolygon = CGAL::Polygon_2<EK>;
using EPolygonWithHoles = CGAL::Polygon_with_holes_2<EK>;
using EPolygonSet = CGAL::Polygon_set_2<EK>;
using SegmentTraits = CGAL::Arr_segment_traits_2<EK>;
using ParityDcel = CGAL::Arr_face_extended_dcel<SegmentTraits, int>;  // face data: parity, -1 unset
using Arrangement = CGAL::Arrangement_with_history_2<SegmentTraits, ParityDcel>;
using FaceHandle = Arrangement::Face_handle;
using HalfedgeCirculator = Arrangement::Ccb_halfedge_circulator;

/// The ring as exact points after clean_ring; its contract checks name `what`.
std::vector<EPoint> exact_points(const Loop2& ring, const std::string& what) {
  VTM_REQUIRE(ring.size() >= 3, "polygon_boolean: " + what + " has fewer than 3 vertices");
  for (const Point2& q : ring)
    VTM_REQUIRE(std::isfinite(q[0]) && std::isfinite(q[1]), "polygon_boolean: " + what + " has a non-finite coordinate");
  std::vector<EPoint> points;
  for (const Point2& q : clean_ring(ring)) points.emplace_back(q[0], q[1]);
  return points;
}

/// The ring as a simple polygon oriented as asked, or nullopt if it is not simple.
std::optional<EPolygon> simple_polygon(const std::vector<EPoint>& points, bool ccw) {
  EPolygon p(points.begin(), points.end());
  if (p.size() < 3 || !p.is_simple() || p.area() == 0) return std::nullopt;
  if ((p.orientation() == CGAL::COUNTERCLOCKWISE) != ccw) p.reverse_orientation();
  return p;
}

/// Labels every face with the parity of the segments crossed on a path from the unbounded face
/// (an edge covered by k input segments is crossed k times).
void label_parity(Arrangement& arr) {
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) f->set_data(-1);
  std::deque<FaceHandle> queue{arr.unbounded_face()};
  arr.unbounded_face()->set_data(0);
  auto visit_ccb = [&](HalfedgeCirculator first, int parity) {
    HalfedgeCirculator h = first;
    do {
      const FaceHandle g = h->twin()->face();
      if (g->data() == -1) {
        g->set_data(parity ^ static_cast<int>(arr.number_of_originating_curves(h) % 2));
        queue.push_back(g);
      }
    } while (++h != first);
  };
  while (!queue.empty()) {
    const FaceHandle f = queue.front();
    queue.pop_front();
    if (f->has_outer_ccb()) visit_ccb(f->outer_ccb(), f->data());
    for (auto c = f->inner_ccbs_begin(); c != f->inner_ccbs_end(); ++c) visit_ccb(*c, f->data());
  }
}

/// Splits a boundary cycle at its repeated vertices into simple loops (an antenna walked out
/// and back leaves loops of two vertices, which are dropped) and XORs each into `set`.
void xor_cycle(HalfedgeCirculator first, EPolygonSet& set) {
  std::vector<Arrangement::Vertex_handle> stack;
  auto close_loop = [&](std::size_t from) {
    if (stack.size() - from >= 3) {
      EPolygon p;
      for (std::size_t k = from; k < stack.size(); ++k) p.push_back(stack[k]->point());
      if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
      set.symmetric_difference(p);
    }
    stack.resize(from + 1);
  };
  HalfedgeCirculator h = first;
  do {
    const auto v = h->source();
    const auto seen = std::find(stack.begin(), stack.end(), v);
    if (seen == stack.end()) stack.push_back(v);
    else close_loop(static_cast<std::size_t>(seen - stack.begin()));
  } while (++h != first);
  if (!stack.empty()) close_loop(0);
}

/// The even-odd region of the closed polyline through `points`.
EPolygonSet even_odd_region(const std::vector<EPoint>& points) {
  std::vector<SegmentTraits::Curve_2> segments;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const EPoint& a = points[i];
    const EPoint& b = points[(i + 1) % points.size()];
    if (a != b) segments.emplace_back(a, b);
  }
  Arrangement arr;
  CGAL::insert(arr, segments.begin(), segments.end());
  label_parity(arr);
  EPolygonSet set;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->data() != 1) continue;
    if (f->has_outer_ccb()) xor_cycle(f->outer_ccb(), set);
    for (auto c = f->inner_ccbs_begin(); c != f->inner_ccbs_end(); ++c) xor_cycle(*c, set);
  }
  return set;
}

EPolygonSet ring_region(const std::vector<EPoint>& points) {
  if (auto p = simple_polygon(points, true)) return EPolygonSet(*p);
  return even_odd_region(points);
}

/// A polygon CGAL accepts as it is: simple rings, holes strictly inside the outer ring and
/// apart from one another; nullopt otherwise.
std::optional<EPolygonWithHoles> plain_polygon(const std::vector<std::vector<EPoint>>& rings,
                                               const EPolygonSet::Traits_2& traits) {
  auto outer = simple_polygon(rings[0], true);
  if (!outer) return std::nullopt;
  EPolygonWithHoles pwh(*outer);
  for (std::size_t h = 1; h < rings.size(); ++h) {
    auto hole = simple_polygon(rings[h], false);
    if (!hole) return std::nullopt;
    pwh.add_hole(*hole);
  }
  if (!CGAL::is_valid_polygon_with_holes(pwh, traits)) return std::nullopt;
  return pwh;
}

EPolygonSet to_set(const std::vector<Polygon2>& polygons, const char* operand) {
  EPolygonSet set;
  std::vector<EPolygonWithHoles> plain;
  std::vector<EPolygonSet> regions;  // the polygons CGAL does not accept as they are
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const std::string what = std::string(operand) + " polygon " + std::to_string(i);
    std::vector<std::vector<EPoint>> rings{exact_points(polygons[i].outer, what + " outer ring")};
    for (std::size_t h = 0; h < polygons[i].holes.size(); ++h)
      rings.push_back(exact_points(polygons[i].holes[h], what + " hole " + std::to_string(h)));
    if (auto pwh = plain_polygon(rings, set.traits())) {
      plain.push_back(std::move(*pwh));
      continue;
    }
    // Step 1: the outer ring's region; Step 2: minus every hole's region.
    EPolygonSet region = ring_region(rings[0]);
    for (std::size_t h = 1; h < rings.size(); ++h) region.difference(ring_region(rings[h]));
    regions.push_back(std::move(region));
  }
  if (!plain.empty()) set.join(plain.begin(), plain.end());
  for (const EPolygonSet& region : regions) set.join(region);
  return set;
}

/// Rounds a ring to double; drops vertices that rounding merged with their predecessor.
/// Returns nullopt if fewer than 3 vertices or no area survive.
std::optional<Loop2> to_double(const EPolygon& p) {
  Loop2 ring;
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v) {
    const Point2 q{CGAL::to_double(v->x()), CGAL::to_double(v->y())};
    if (ring.empty() || ring.back() != q) ring.push_back(q);
  }
  while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
  if (ring.size() < 3 || signed_area(ring) == 0) return std::nullopt;
  return ring;
}

}  // namespace

std::vector<Polygon2> polygon_boolean(const std::vector<Polygon2>& a, const std::vector<Polygon2>& b,
                                      BooleanOp op) {
  EPolygonSet result = to_set(a, "operand a");
  const EPolygonSet other = to_set(b, "operand b");
  switch (op) {
    case BooleanOp::Intersection: result.intersection(other); break;
    case BooleanOp::Difference: result.difference(other); break;
    case BooleanOp::Union: result.join(other); break;
  }
  std::vector<EPolygonWithHoles> pieces;
  result.polygons_with_holes(std::back_inserter(pieces));
  std::vector<Polygon2> out;
  for (const EPolygonWithHoles& pwh : pieces) {
    auto outer = to_double(pwh.outer_boundary());
    if (!outer) continue;
    Polygon2 p{std::move(*outer), {}};
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
      if (auto hole = to_double(*h)) p.holes.push_back(std::move(*hole));
    out.push_back(canonical(std::move(p)));
  }
  std::sort(out.begin(), out.end(), [](const Polygon2& x, const Polygon2& y) {
    return std::tie(x.outer, x.holes) < std::tie(y.outer, y.holes);
  });
  return out;
}

}  // namespace vtm::kernel
