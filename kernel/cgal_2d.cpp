// SPDX-License-Identifier: AGPL-3.0-or-later
// The constrained Delaunay triangulation with refinement of kernel/planar_geometry.h on Epick
// (README "Toolchain notes": CGAL wall); the booleans are in kernel/cgal_boolean_2d.cpp.
#include "kernel/planar_geometry.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "kernel/error.h"

namespace vtm::kernel {
namespace {

// ------------------------------------------------------- triangulation (inexact kernel)
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
constexpr std::uint32_t kInterior = std::numeric_limits<std::uint32_t>::max();
struct VertexInfo {
  std::uint32_t index = kInterior;  // input boundary index, or kInterior
};
struct FaceInfo {
  int level = -1;  // nesting level: 0 outside, 1 in the region, 2 in a hole
};
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K, CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>>;
using Fb = CGAL::Delaunay_mesh_face_base_2<
    K, CGAL::Triangulation_face_base_with_info_2<FaceInfo, K, CGAL::Constrained_Delaunay_triangulation_face_base_2<K>>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Mesher = CGAL::Delaunay_mesher_no_edge_refinement_2<Cdt, Criteria>;
using FaceHandle = Cdt::Face_handle;
using VertexHandle = Cdt::Vertex_handle;

Diagnostic region_error(std::string code, std::string message) {
  return Diagnostic{std::move(code), "triangulate_region: " + std::move(message), {}};
}

/// Flood fill of nesting levels: +1 across every constrained edge (CGAL polygon_triangulation
/// example, deterministic since the face order of a CDT depends only on the operations).
void mark_levels(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().level = -1;
  std::deque<Cdt::Edge> border;
  auto flood = [&](FaceHandle start, int level) {
    std::deque<FaceHandle> queue{start};
    start->info().level = level;
    while (!queue.empty()) {
      const FaceHandle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const FaceHandle n = f->neighbor(i);
        if (n->info().level != -1) continue;
        if (cdt.is_constrained({f, i})) {
          border.emplace_back(f, i);
        } else {
          n->info().level = level;
          queue.push_back(n);
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const auto [f, i] = border.front();
    border.pop_front();
    if (f->neighbor(i)->info().level == -1) flood(f->neighbor(i), f->info().level + 1);
  }
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->set_in_domain(f->info().level == 1);
}

/// Inserts the loops as constraints and checks that they bound a valid region: no zero-length
/// edge, no crossing or overlapping edges, no point inside another edge, holes inside the outer
/// loop and not in one another. A point given again (a pinch: a hole touching the outer loop or
/// another hole at a vertex, a loop through one vertex twice) is the vertex inserted first.
std::optional<Diagnostic> insert_boundary(Cdt& cdt, const std::vector<Loop2>& loops) {
  std::vector<std::vector<VertexHandle>> handles(loops.size());
  std::uint32_t index = 0;
  std::size_t n_edges = 0, n_distinct = 0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const Loop2& loop = loops[l];
    for (std::size_t k = 0; k < loop.size(); ++k) {
      if (loop[k] == loop[(k + 1) % loop.size()])
        return region_error("duplicate_point", "loop " + std::to_string(l) + " repeats point " +
                                                   std::to_string(index) + " next to itself (a zero-length edge)");
      const VertexHandle v = cdt.insert(K::Point_2(loop[k][0], loop[k][1]));
      if (v->info().index == kInterior) v->info().index = index, ++n_distinct;
      ++index;
      handles[l].push_back(v);
    }
    n_edges += loop.size();
  }
  try {
    for (const auto& h : handles)
      for (std::size_t i = 0; i < h.size(); ++i) cdt.insert_constraint(h[i], h[(i + 1) % h.size()]);
  } catch (const Cdt::Intersection_of_constraints_exception&) {
    return region_error("self_intersection", "two boundary edges cross");
  }
  std::size_t n_constrained = 0;
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) n_constrained += cdt.is_constrained(*e);
  if (cdt.number_of_vertices() != n_distinct || n_constrained != n_edges)
    return region_error("self_intersection", "boundary edges overlap or a point lies on another edge");
  mark_levels(cdt);
  for (std::size_t l = 0; l < handles.size(); ++l) {
    const auto& h = handles[l];
    FaceHandle f;
    int i = 0;
    for (std::size_t k = 0; k < h.size(); ++k) {
      // An input edge split by a point on it is no edge of the triangulation (the counts
      // above can balance when edges also overlap).
      if (!cdt.is_edge(h[k], h[(k + 1) % h.size()], f, i))
        return region_error("self_intersection", "a point lies on an edge of loop " + std::to_string(l));
      const int a = f->info().level, b = f->neighbor(i)->info().level;
      const int inside = l == 0 ? 1 : 2;  // the level on the region side of the loop
      if (std::min(a, b) != inside - 1 || std::max(a, b) != inside)
        return region_error("bad_nesting", "loop " + std::to_string(l) + (l == 0 ? " is not the outer boundary"
                                                                               : " is not a hole of loop 0"));
    }
  }
  return std::nullopt;
}

/// The in-domain triangles with boundary vertices at their input index and the other vertices
/// numbered after them in (x, y) order.
Triangulation2 extract(Cdt& cdt, const std::vector<Loop2>& loops) {
  Triangulation2 t;
  for (const Loop2& loop : loops) t.points.insert(t.points.end(), loop.begin(), loop.end());
  auto in_region = [&](VertexHandle v) {
    auto f = cdt.incident_faces(v);
    const auto end = f;
    do {
      if (!cdt.is_infinite(f) && f->is_in_domain()) return true;
    } while (++f != end);
    return false;
  };
  std::vector<std::pair<Point2, VertexHandle>> interior;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().index == kInterior && in_region(v)) interior.push_back({{v->point().x(), v->point().y()}, v});
  std::sort(interior.begin(), interior.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [p, v] : interior) {
    v->info().index = static_cast<std::uint32_t>(t.points.size());
    t.points.push_back(p);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<std::uint32_t, 3> tri{f->vertex(0)->info().index, f->vertex(1)->info().index,
                                     f->vertex(2)->info().index};
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    t.triangles.push_back(tri);
  }
  std::sort(t.triangles.begin(), t.triangles.end());
  return t;
}

/// A fresh constrained Delaunay triangulation of the boundary and the given interior points.
Triangulation2 retriangulate(const std::vector<Loop2>& loops, const std::vector<Point2>& points,
                             std::size_t n_boundary) {
  Cdt cdt;
  insert_boundary(cdt, loops);  // the loops passed the checks before
  for (std::size_t v = n_boundary; v < points.size(); ++v) {
    Cdt::Locate_type lt;
    int li = 0;
    const K::Point_2 p(points[v][0], points[v][1]);
    const FaceHandle f = cdt.locate(p, lt, li);
    // Smoothing keeps every point strictly inside its star, so these never happen; they would
    // merge two points or split a boundary edge.
    if (lt == Cdt::VERTEX || (lt == Cdt::EDGE && f->is_constrained(li))) continue;
    cdt.insert(p, lt, f, li);
  }
  mark_levels(cdt);
  return extract(cdt, loops);
}

}  // namespace

Expected<Triangulation2> triangulate_region(const std::vector<Loop2>& loops, double target_size,
                                            const TriangulateOptions& options) {
  VTM_REQUIRE(std::isfinite(target_size) && target_size > 0, "triangulate_region: target_size must be > 0");
  VTM_REQUIRE(options.shape_bound >= 0 && options.shape_bound <= 0.125 && options.size_factor > 0,
              "triangulate_region: shape_bound must be in [0, 0.125] and size_factor > 0");
  if (loops.empty()) return region_error("bad_loop", "no loops");
  std::size_t n_boundary = 0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    for (const Point2& q : loops[l])
      VTM_REQUIRE(std::isfinite(q[0]) && std::isfinite(q[1]), "triangulate_region: non-finite coordinate");
    if (loops[l].size() < 3 || signed_area(loops[l]) == 0)
      return region_error("bad_loop", "loop " + std::to_string(l) + " has " + std::to_string(loops[l].size()) +
                                          " points and area " + std::to_string(signed_area(loops[l])));
    n_boundary += loops[l].size();
  }
  Cdt cdt;
  if (auto error = insert_boundary(cdt, loops)) return *error;
  // Step 1: Delaunay refinement inside the region; boundary edges are never split.
  Mesher mesher(cdt, Criteria(options.shape_bound, options.size_factor * target_size));
  mesher.init(true);
  mesher.refine_mesh();
  Triangulation2 t = extract(cdt, loops);
  // Step 2: smoothing rounds, each followed by a fresh triangulation (Delaunay again).
  for (int round = 0; round < options.smoothing_iterations; ++round)
    t = retriangulate(loops, centroid_smoothing_pass(t, n_boundary), n_boundary);
  return t;
}

}  // namespace vtm::kernel
