// SPDX-License-Identifier: AGPL-3.0-or-later
// The CGAL wall: the only translation unit that includes CGAL (README "Toolchain notes": CGAL wall).
#include "kernel/boolean_eval.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <string>
#include <utility>

#include "kernel/boolean_plan.h"
#include "kernel/error.h"

namespace vtm::kernel {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using FaceIndex = Mesh::Face_index;
using SourceMap = Mesh::Property_map<FaceIndex, std::uint32_t>;  // global primitive-face id
constexpr std::uint32_t kNoSource = 0xFFFFFFFF;

SourceMap source_map(Mesh& m) { return m.add_property_map<FaceIndex, std::uint32_t>("f:src", kNoSource).first; }

/// Carries the source id of a split face to its pieces (README "Toolchain notes": CGAL booleans). CGAL copies
/// visitors by value, so the state lives outside and the visitor holds a pointer to it.
struct ProvenanceState {
  std::vector<std::pair<const Mesh*, SourceMap>> maps;
  std::uint32_t current = kNoSource;
  SourceMap& of(const Mesh& m) {
    for (auto& [mesh, map] : maps)
      if (mesh == &m) return map;
    throw ContractError("ProvenanceVisitor: mesh not registered");
  }
};

struct TriangulationVisitor : PMP::Triangulate_faces::Default_visitor<Mesh> {
  ProvenanceState* st;
  Mesh* mesh;
  void before_subface_creations(FaceIndex f) { st->current = st->of(*mesh)[f]; }
  void after_subface_created(FaceIndex f) { st->of(*mesh)[f] = st->current; }
};

struct CorefinementVisitor : PMP::Corefinement::Default_visitor<Mesh> {
  ProvenanceState* st;
  void before_subface_creations(FaceIndex f, const Mesh& tm) { st->current = st->of(tm)[f]; }
  void after_subface_created(FaceIndex f, const Mesh& tm) { st->of(tm)[f] = st->current; }
  void after_face_copy(FaceIndex f_src, const Mesh& tm_src, FaceIndex f_tgt, const Mesh& tm_tgt) {
    st->of(tm_tgt)[f_tgt] = st->of(tm_src)[f_src];
  }
};

/// p0p2 - p1p3 of CGAL's quad rule below, in the number type NT, from double coordinates.
template <class NT>
NT quad_criterion(const std::array<Vec3, 4>& q) {
  struct V {
    NT x, y, z;
  };
  const auto pt = [&](int i) {
    const Vec3& v = q[static_cast<std::size_t>(i)];
    return V{NT(v.x), NT(v.y), NT(v.z)};
  };
  const auto sub = [](const V& a, const V& b) { return V{a.x - b.x, a.y - b.y, a.z - b.z}; };
  const auto cross = [](const V& a, const V& b) {
    return V{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  const auto dot = [](const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; };
  const V p0 = pt(0), p1 = pt(1), p2 = pt(2), p3 = pt(3);
  const NT p1p3 = dot(cross(sub(p2, p1), sub(p3, p2)), cross(sub(p0, p3), sub(p1, p0)));
  const NT p0p2 = dot(cross(sub(p1, p0), sub(p1, p2)), cross(sub(p3, p2), sub(p3, p0)));
  return p0p2 - p1p3;
}

/// CGAL's rule for a quad (PMP::triangulate_faces, CGAL 5.5): split along p0-p2 when the two
/// triangles' area normals have a strictly larger dot product that way, else along p1-p3;
/// p0 is the target of the face's halfedge. Decided exactly, from double coordinates:
/// interval arithmetic, then exact multiprecision floats (Mpzf: +, -, * of doubles are
/// exact) for ties, as every rectangle is.
bool quad_splits_at_p0p2(const std::array<Vec3, 4>& p) {
  int sign = 0;
  {
    CGAL::Protect_FPU_rounding<true> protect;
    const CGAL::Interval_nt<false> d = quad_criterion<CGAL::Interval_nt<false>>(p);
    sign = d.inf() > 0 ? 1 : (d.sup() < 0 ? -1 : 0);
  }
  if (sign == 0) sign = static_cast<int>(CGAL::sign(quad_criterion<CGAL::Mpzf>(p)));
  return sign > 0;
}

/// Sign of the volume of a closed triangle mesh whose points are doubles: interval
/// arithmetic (rigorous bounds), the exact kernel only when the interval holds zero.
bool has_positive_volume(const Mesh& m) {
  using I = CGAL::Interval_nt<false>;
  {
    CGAL::Protect_FPU_rounding<true> protect;
    const K::Point_3& o = m.point(*m.vertices().begin());
    auto rel = [&](Mesh::Vertex_index v, int k) { return I(CGAL::to_interval(m.point(v)[k])) - I(CGAL::to_interval(o[k])); };
    I six_v = 0;
    for (FaceIndex f : m.faces()) {
      std::array<Mesh::Vertex_index, 3> c{};
      int k = 0;
      for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) c[static_cast<std::size_t>(k++ % 3)] = v;
      const I ax = rel(c[0], 0), ay = rel(c[0], 1), az = rel(c[0], 2), bx = rel(c[1], 0), by = rel(c[1], 1),
              bz = rel(c[1], 2), cx = rel(c[2], 0), cy = rel(c[2], 1), cz = rel(c[2], 2);
      six_v += ax * (by * cz - bz * cy) + ay * (bz * cx - bx * cz) + az * (bx * cy - by * cx);
    }
    if (six_v.inf() > 0) return true;
    if (six_v.sup() <= 0) return false;
  }
  return PMP::volume(m) > 0;
}

/// A solid under evaluation and a box that encloses it (boolean_plan.h).
struct Solid {
  Mesh mesh;
  Box3 box;
};

/// A box enclosing every point of m, from interval bounds of the exact coordinates.
Box3 box_of(const Mesh& m) {
  Box3 box;
  for (Mesh::Vertex_index v : m.vertices()) {
    const K::Point_3& p = m.point(v);
    const auto x = CGAL::to_interval(p.x()), y = CGAL::to_interval(p.y()), z = CGAL::to_interval(p.z());
    box.add(Vec3{x.first, y.first, z.first}, Vec3{x.second, y.second, z.second});
  }
  return box;
}

PlanOp plan_op(SolidNode::Op op) {
  switch (op) {
    case SolidNode::Op::Union: return PlanOp::Union;
    case SolidNode::Op::Difference: return PlanOp::Difference;
    case SolidNode::Op::Intersection: return PlanOp::Intersection;
    case SolidNode::Op::Leaf: break;
  }
  throw ContractError("plan_op: a leaf is no boolean");
}

class Evaluator {
 public:
  Evaluator(const SolidProgram& p, const BooleanOptions& options, BooleanStats& stats)
      : program_(p), options_(options), stats_(stats) {
    for (std::uint32_t l = 0; l < p.leaves.size(); ++l) {
      first_source_.push_back(static_cast<std::uint32_t>(sources_.size()));
      for (std::uint32_t f = 0; f < p.leaves[l].mesh.faces.size(); ++f) sources_.push_back({l, f});
    }
  }

  TriangleSoup run() {
    Mesh result = eval(program_.root).mesh;
    if (result.is_empty() || result.number_of_faces() == 0)
      throw InputError("empty result: the model's booleans leave no solid");
    return to_soup(result);
  }

 private:
  /// The leaf as a closed, outward, triangulated CGAL mesh with a source per triangle.
  Mesh build_leaf(std::uint32_t leaf_index) {
    const SolidLeaf& leaf = program_.leaves[leaf_index];
    Mesh m = polygon_mesh(leaf_index);
    ProvenanceState st{{{&m, source_map(m)}}, kNoSource};
    TriangulationVisitor tv;
    tv.st = &st;
    tv.mesh = &m;
    if (options_.fast_leaves)
      triangulate_on_doubles(leaf.mesh, m, tv);
    else
      PMP::triangulate_faces(m, CGAL::parameters::visitor(tv));
    if (!has_positive_volume(m))
      throw InputError("line " + std::to_string(leaf.line) + ": " + leaf.name +
                       ": the solid has no volume or its faces point inwards");
    return m;
  }

  /// The leaf's polygons as faces of the exact kernel's mesh, vertex i = point i.
  Mesh polygon_mesh(std::uint32_t leaf_index) {
    const SolidLeaf& leaf = program_.leaves[leaf_index];
    Mesh m;
    SourceMap src = source_map(m);
    std::vector<Mesh::Vertex_index> vs;
    vs.reserve(leaf.mesh.points.size());
    for (const Vec3& p : leaf.mesh.points) vs.push_back(m.add_vertex(K::Point_3(p.x, p.y, p.z)));
    for (std::size_t i = 0; i < leaf.mesh.polygons.size(); ++i) {
      std::vector<Mesh::Vertex_index> poly;
      for (int v : leaf.mesh.polygons[i]) poly.push_back(vs.at(static_cast<std::size_t>(v)));
      const FaceIndex f = m.add_face(poly);
      if (f == Mesh::null_face())
        throw InputError("line " + std::to_string(leaf.line) + ": " + leaf.name +
                         ": its faces do not form an oriented 2-manifold surface");
      src[f] = first_source_[leaf_index] + static_cast<std::uint32_t>(leaf.mesh.polygon_face[i]);
    }
    if (!CGAL::is_closed(m))
      throw InputError("line " + std::to_string(leaf.line) + ": " + leaf.name + ": the surface is not closed");
    return m;
  }

  /// What PMP::triangulate_faces does on the exact kernel, the same Euler operations in the
  /// same order, with the geometric decisions taken on the leaf's doubles instead of lazy
  /// exact numbers (far cheaper): quads by CGAL's rule decided exactly (quad_splits_at_p0p2),
  /// larger polygons by CGAL's own constrained Delaunay triangulation on the inexact-
  /// constructions kernel, whose predicates are exact on the double points; only the
  /// polygon's normal (the projection direction) is rounded there, exactly right for a
  /// polygon in an axis-aligned plane.
  static void triangulate_on_doubles(const PolyMesh& leaf, Mesh& m, TriangulationVisitor& tv) {
    using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
    auto dbl = m.add_property_map<Mesh::Vertex_index, EK::Point_3>("v:double").first;
    for (Mesh::Vertex_index v : m.vertices()) {
      const Vec3& p = leaf.points.at(v.idx());
      dbl[v] = EK::Point_3(p.x, p.y, p.z);
    }
    std::vector<FaceIndex> faces;  // as CGAL: every face not yet a triangle, then each in turn
    for (FaceIndex f : m.faces())
      if (m.next(m.next(m.halfedge(f))) != m.prev(m.halfedge(f))) faces.push_back(f);
    for (FaceIndex f : faces) {
      if (CGAL::halfedges_around_face(m.halfedge(f), m).size() != 4) {
        PMP::triangulate_face(f, m, CGAL::parameters::vertex_point_map(dbl).geom_traits(EK()).visitor(tv));
        continue;
      }
      const Mesh::Halfedge_index h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1), h3 = m.next(h2);
      const auto at = [&](Mesh::Halfedge_index h) { return leaf.points.at(m.target(h).idx()); };
      tv.before_subface_creations(f);
      const Mesh::Halfedge_index res = quad_splits_at_p0p2({at(h0), at(h1), at(h2), at(h3)})
                                           ? CGAL::Euler::split_face(h0, h2, m)
                                           : CGAL::Euler::split_face(h1, h3, m);
      tv.after_subface_created(m.face(res));
      tv.after_subface_created(m.face(m.opposite(res)));
    }
    m.remove_property_map(dbl);
  }

  Solid eval(const SolidNode& n) {
    if (n.op == SolidNode::Op::Leaf) {
      const auto leaf = static_cast<std::uint32_t>(n.leaf);
      const auto [lo, hi] = bounding_box(program_.leaves.at(leaf).mesh.points);
      Solid s{build_leaf(leaf), {}};
      s.box.add(lo, hi);
      return s;
    }
    std::vector<Solid> operands;
    std::vector<Box3> boxes;
    for (const SolidNode& child : n.children) {
      operands.push_back(eval(child));
      boxes.push_back(operands.back().box);
    }
    Solid acc = std::move(operands.at(0));
    for (const PlanStep& step : plan_boolean(plan_op(n.op), boxes, options_.group_disjoint))
      apply(n, step, acc, operands);
    return acc;
  }

  /// One step of the plan on the accumulator; operands used are left empty.
  void apply(const SolidNode& n, const PlanStep& step, Solid& acc, std::vector<Solid>& operands) {
    if (step.kind == PlanStep::Kind::Skip) {
      ++stats_.skipped;
      return;
    }
    if (step.kind == PlanStep::Kind::Add) {
      ++stats_.added;
      join(acc, operands.at(step.operands.at(0)));
      return;
    }
    Solid tool = std::move(operands.at(step.operands.at(0)));
    for (std::size_t k = 1; k < step.operands.size(); ++k) join(tool, operands.at(step.operands[k]));
    combine(n, acc.mesh, tool.mesh);
    if (n.op == SolidNode::Op::Union) acc.box.add(tool.box);
    if (n.op == SolidNode::Op::Intersection) acc.box = box_of(acc.mesh);
  }

  /// a := a and b side by side (b's surface becomes more components of a), b emptied.
  static void join(Solid& a, Solid& b) {
    if (a.mesh.number_of_faces() == 0) {
      a.mesh = std::move(b.mesh);
    } else if (b.mesh.number_of_faces() > 0) {
      a.mesh.join(b.mesh);  // also appends b's "f:src" values
    }
    a.box.add(b.box);
    b.mesh.clear();
  }

  /// acc := acc (op) operand, in place.
  void combine(const SolidNode& n, Mesh& acc, Mesh& operand) {
    const bool acc_empty = acc.number_of_faces() == 0, op_empty = operand.number_of_faces() == 0;
    if (n.op == SolidNode::Op::Union && (acc_empty || op_empty)) {
      if (acc_empty) acc = std::move(operand);
      return;
    }
    if (n.op == SolidNode::Op::Difference && (acc_empty || op_empty)) return;
    if (n.op == SolidNode::Op::Intersection && (acc_empty || op_empty)) {
      acc.clear();
      return;
    }
    for (Mesh* m : {&acc, &operand})
      if (m->has_garbage()) m->collect_garbage();
    ++stats_.corefinements;
    ProvenanceState st{{{&acc, source_map(acc)}, {&operand, source_map(operand)}}, kNoSource};
    CorefinementVisitor vis;
    vis.st = &st;
    const auto np = CGAL::parameters::visitor(vis);
    bool ok = false;
    const char* what = "union";
    switch (n.op) {
      case SolidNode::Op::Union: ok = PMP::corefine_and_compute_union(acc, operand, acc, np); break;
      case SolidNode::Op::Difference:
        what = "difference";
        ok = PMP::corefine_and_compute_difference(acc, operand, acc, np);
        break;
      case SolidNode::Op::Intersection:
        what = "intersection";
        ok = PMP::corefine_and_compute_intersection(acc, operand, acc, np);
        break;
      case SolidNode::Op::Leaf: break;
    }
    if (!ok)
      throw InputError("line " + std::to_string(n.line) + ": " + what +
                       ": non-manifold result: the solids touch along an edge or at a "
                       "point, or an input intersects itself");
  }

  TriangleSoup to_soup(Mesh& m) {
    TriangleSoup soup;
    SourceMap src = source_map(m);
    std::vector<std::uint32_t> index(m.num_vertices(), kNoSource);
    for (Mesh::Vertex_index v : m.vertices()) {
      index[v.idx()] = static_cast<std::uint32_t>(soup.points.size());
      const K::Point_3& p = m.point(v);
      soup.points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
    }
    for (FaceIndex f : m.faces()) {
      std::array<std::uint32_t, 3> tri{};
      int k = 0;
      for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) tri[k++ % 3] = index[v.idx()];
      if (k != 3) throw ContractError("evaluate_booleans: a non-triangular face in the result");
      if (src[f] == kNoSource) throw ContractError("evaluate_booleans: a face lost its provenance");
      soup.triangles.push_back(tri);
      soup.source.push_back(sources_[src[f]]);
    }
    return soup;
  }

  const SolidProgram& program_;
  const BooleanOptions& options_;
  BooleanStats& stats_;
  std::vector<std::uint32_t> first_source_;  // per leaf: global id of its first face
  std::vector<FaceSource> sources_;          // global id -> (leaf, face)
};

}  // namespace

TriangleSoup evaluate_booleans(const SolidProgram& program, const BooleanOptions& options, BooleanStats* stats) {
  BooleanStats local;
  TriangleSoup soup = Evaluator(program, options, local).run();
  if (stats) *stats = local;
  return soup;
}

}  // namespace vtm::kernel
