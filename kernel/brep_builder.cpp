// SPDX-License-Identifier: AGPL-3.0-or-later
#include "kernel/brep_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <utility>

#include "kernel/error.h"
#include "kernel/polyline.h"
#include "kernel/union_find.h"

namespace vtm::kernel {
namespace {

constexpr std::uint32_t kNone = 0xFFFFFFFF;

Vec3 triangle_area_normal(const TriangleSoup& s, std::uint32_t t) {
  const auto& tri = s.triangles[t];
  const Vec3 a = s.points[tri[0]], b = s.points[tri[1]], c = s.points[tri[2]];
  return 0.5 * cross(b - a, c - a);
}
Vec3 triangle_centroid(const TriangleSoup& s, std::uint32_t t) {
  const auto& tri = s.triangles[t];
  return (s.points[tri[0]] + s.points[tri[1]] + s.points[tri[2]]) / 3.0;
}

/// A face under construction (step 2).
struct FaceDraft {
  std::vector<std::uint32_t> triangles;
  std::vector<std::string> provenance;
  FaceSource source;  // a source carrying provenance[0]
  std::string name;
  double area = 0;
  Vec3 centroid;
};

/// A directed mesh side: side k of triangle t, from corner k to corner k+1.
struct Side {
  std::uint32_t tri, k;
};

/// A piece of a face boundary between two vertices (step 4), the face on its left.
struct Segment {
  std::uint32_t face;
  std::vector<std::uint32_t> points;  // mesh point ids, first and last are B-rep vertices
};

class Builder {
 public:
  Builder(const TriangleSoup& soup, const SolidProgram& prog, const BrepOptions& opt)
      : soup_(clean_soup(soup, opt.cleanup)), prog_(prog), opt_(opt) {
    if (soup_.triangles.empty()) throw InputError("empty result: the model's booleans leave no solid");
    adj_ = build_adjacency(soup_);
    const double diag = diagonal(soup_.points);
    dist_tol_ = opt_.distance_tolerance * diag;
    order_tol_ = 1e-6 * diag;
  }

  Model build() {
    group_faces();
    find_vertices();
    trace_loops();
    make_edges();
    assemble();
    return std::move(model_);
  }

 private:
  const PrimitiveFace& prim(FaceSource s) const { return prog_.leaves[s.leaf].mesh.faces[s.face]; }
  const std::string& prim_name(FaceSource s) const { return prog_.leaves[s.leaf].face_names[s.face]; }
  std::uint32_t neighbor(Side s) const { return adj_.neighbor[3 * s.tri + s.k]; }
  std::uint32_t from(Side s) const { return soup_.triangles[s.tri][s.k]; }
  std::uint32_t to(Side s) const { return soup_.triangles[s.tri][(s.k + 1) % 3]; }
  bool is_boundary(Side s) const { return tri_face_[neighbor(s)] != tri_face_[s.tri]; }

  // Step 2: faces ----------------------------------------------------------------------
  bool same_face(FaceSource a, FaceSource b) const {
    return a == b || same_surface(prim(a).surface, prim(b).surface, opt_.angle_tolerance, dist_tol_);
  }

  void group_faces() {
    const auto nt = static_cast<std::uint32_t>(soup_.triangles.size());
    UnionFind uf(nt);
    for (std::uint32_t t = 0; t < nt; ++t)
      for (std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t n = neighbor({t, k});
        if (n > t && same_face(soup_.source[t], soup_.source[n])) uf.unite(t, n);
      }
    std::map<std::uint32_t, std::size_t> draft_of_root;
    std::vector<FaceDraft> drafts;
    for (std::uint32_t t = 0; t < nt; ++t) {
      auto [it, fresh] = draft_of_root.try_emplace(uf.find(t), drafts.size());
      if (fresh) drafts.emplace_back();
      drafts[it->second].triangles.push_back(t);
    }
    for (FaceDraft& d : drafts) {
      std::map<std::string, FaceSource> names;
      Vec3 weighted;
      for (std::uint32_t t : d.triangles) {
        names.try_emplace(prim_name(soup_.source[t]), soup_.source[t]);
        const double a = norm(triangle_area_normal(soup_, t));
        d.area += a;
        weighted = weighted + a * triangle_centroid(soup_, t);
      }
      for (const auto& [n, s] : names) d.provenance.push_back(n);
      d.source = names.begin()->second;
      d.centroid = d.area > 0 ? weighted / d.area : soup_.points[soup_.triangles[d.triangles[0]][0]];
    }
    name_faces(drafts);
    std::sort(drafts.begin(), drafts.end(), [](const FaceDraft& a, const FaceDraft& b) { return a.name < b.name; });
    tri_face_.assign(nt, kNone);
    for (std::uint32_t f = 0; f < drafts.size(); ++f)
      for (std::uint32_t t : drafts[f].triangles) tri_face_[t] = f;
    drafts_ = std::move(drafts);
  }

  /// Lexicographic order of points that treats coordinates within the distance tolerance as
  /// equal: centroids computed from different triangulations of one region differ by
  /// rounding, and that must not decide the order of `#k` suffixes.
  bool geometric_less(Vec3 a, Vec3 b) const {
    for (int i = 0; i < 3; ++i)
      if (std::abs(a[i] - b[i]) > order_tol_) return a[i] < b[i];
    return false;
  }

  void name_faces(std::vector<FaceDraft>& drafts) const {
    std::map<std::string, std::vector<FaceDraft*>> by_name;
    for (FaceDraft& d : drafts) by_name[d.provenance.front()].push_back(&d);
    for (auto& [base, group] : by_name) {
      std::stable_sort(group.begin(), group.end(),
                       [&](const FaceDraft* a, const FaceDraft* b) { return geometric_less(a->centroid, b->centroid); });
      for (std::size_t i = 0; i < group.size(); ++i)
        group[i]->name = group.size() == 1 ? base : base + "#" + std::to_string(i);
    }
  }

  // Step 3: vertices -------------------------------------------------------------------
  void find_vertices() {
    std::vector<int> feature_edges(soup_.points.size(), 0);
    for (std::uint32_t t = 0; t < soup_.triangles.size(); ++t)
      for (std::uint32_t k = 0; k < 3; ++k)
        if (neighbor({t, k}) > t && is_boundary({t, k})) {
          ++feature_edges[from({t, k})];
          ++feature_edges[to({t, k})];
        }
    is_vertex_.assign(soup_.points.size(), false);
    for (std::size_t v = 0; v < feature_edges.size(); ++v) is_vertex_[v] = feature_edges[v] >= 3;
  }

  /// The boundary side that follows s in its face's loop: turn around the end point of s
  /// inside the face until the next boundary side leaving it.
  Side next_boundary(Side s) const {
    const std::uint32_t b = to(s);
    Side cur{s.tri, (s.k + 1) % 3};
    while (!is_boundary(cur)) {
      const std::uint32_t t = neighbor(cur);
      const auto& tri = soup_.triangles[t];
      cur = {t, tri[0] == b ? 0u : (tri[1] == b ? 1u : 2u)};
    }
    return cur;
  }

  // Step 4: loops and edges ------------------------------------------------------------
  void trace_loops() {
    std::vector<bool> visited(3 * soup_.triangles.size(), false);
    for (std::uint32_t t = 0; t < soup_.triangles.size(); ++t)
      for (std::uint32_t k = 0; k < 3; ++k) {
        if (visited[3 * t + k] || !is_boundary({t, k})) continue;
        std::vector<std::uint32_t> cycle;
        for (Side s{t, k}; !visited[3 * s.tri + s.k]; s = next_boundary(s)) {
          visited[3 * s.tri + s.k] = true;
          cycle.push_back(from(s));
        }
        cycles_.push_back({tri_face_[t], std::move(cycle)});
      }
    // A closed curve with no natural vertex gets one at its smallest corner (its smallest
    // point if it has none); the cycle on the other side of the curve has the same points and
    // corners, so it picks the same one. At a corner, not inside a facet, so that the arcs a
    // split makes of the ring have as many facets together as the ring (the meshing recipe
    // divides a curve at its corners; a seam inside a facet adds one on this ring alone).
    for (const auto& [face, cycle] : cycles_)
      if (std::none_of(cycle.begin(), cycle.end(), [&](std::uint32_t v) { return is_vertex_[v]; })) is_vertex_[seam(cycle)] = true;
    // Cut every cycle at its vertices into segments.
    for (auto& [face, cycle] : cycles_) {
      const auto first = std::find_if(cycle.begin(), cycle.end(), [&](std::uint32_t v) { return is_vertex_[v]; });
      std::rotate(cycle.begin(), first, cycle.end());
      std::vector<std::uint32_t> loop_segments;
      for (std::size_t i = 0; i < cycle.size();) {
        Segment seg{face, {cycle[i]}};
        std::size_t j = i + 1;
        for (; j < cycle.size() && !is_vertex_[cycle[j]]; ++j) seg.points.push_back(cycle[j]);
        seg.points.push_back(j < cycle.size() ? cycle[j] : cycle[0]);
        segment_of_start_[{seg.points[0], seg.points[1]}] = static_cast<std::uint32_t>(segments_.size());
        loop_segments.push_back(static_cast<std::uint32_t>(segments_.size()));
        segments_.push_back(std::move(seg));
        i = j;
      }
      cycle_segments_.push_back(std::move(loop_segments));
    }
  }

  /// The smallest corner of a closed cycle of points, or its smallest point.
  std::uint32_t seam(const std::vector<std::uint32_t>& cycle) const {
    std::vector<Vec3> pts;
    for (std::uint32_t v : cycle) pts.push_back(soup_.points[v]);
    std::vector<std::uint32_t> candidates;
    for (std::size_t i : polygon_corners(pts)) candidates.push_back(cycle[i]);
    if (candidates.empty()) candidates = cycle;
    return *std::min_element(candidates.begin(), candidates.end(),
                             [&](std::uint32_t a, std::uint32_t b) { return soup_.points[a] < soup_.points[b]; });
  }

  std::uint32_t twin(std::uint32_t s) const {
    const auto& p = segments_[s].points;
    return segment_of_start_.at({p[p.size() - 1], p[p.size() - 2]});
  }

  struct EdgeDraft {
    std::uint32_t segment;  // the segment of faces[0]
    std::array<std::uint32_t, 2> faces;
    double length = 0;
    Vec3 midpoint;
    std::string name;
  };

  void make_edges() {
    std::vector<EdgeDraft> drafts;
    for (std::uint32_t s = 0; s < segments_.size(); ++s) {
      const std::uint32_t g = segments_[twin(s)].face;
      if (segments_[s].face < g) drafts.push_back(measure({s, {segments_[s].face, g}, 0, {}, {}}));
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<EdgeDraft*>> by_faces;
    for (EdgeDraft& e : drafts) by_faces[{e.faces[0], e.faces[1]}].push_back(&e);
    for (auto& [faces, group] : by_faces) {
      std::stable_sort(group.begin(), group.end(),
                       [&](const EdgeDraft* a, const EdgeDraft* b) { return geometric_less(a->midpoint, b->midpoint); });
      const std::string base = drafts_[faces.first].name + "|" + drafts_[faces.second].name;
      for (std::size_t i = 0; i < group.size(); ++i)
        group[i]->name = group.size() == 1 ? base : base + "#" + std::to_string(i);
    }
    std::sort(drafts.begin(), drafts.end(), [](const EdgeDraft& a, const EdgeDraft& b) { return a.name < b.name; });
    edge_of_segment_.assign(segments_.size(), kNone);
    for (std::uint32_t e = 0; e < drafts.size(); ++e) {
      edge_of_segment_[drafts[e].segment] = e;
      edge_of_segment_[twin(drafts[e].segment)] = e;
    }
    edge_drafts_ = std::move(drafts);
  }

  EdgeDraft measure(EdgeDraft e) const {
    const auto& pts = segments_[e.segment].points;
    for (std::size_t i = 1; i < pts.size(); ++i) e.length += distance(soup_.points[pts[i - 1]], soup_.points[pts[i]]);
    double walked = 0;
    e.midpoint = soup_.points[pts[0]];
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const Vec3 a = soup_.points[pts[i - 1]], b = soup_.points[pts[i]];
      const double d = distance(a, b);
      if (walked + d >= 0.5 * e.length && d > 0) {
        e.midpoint = a + ((0.5 * e.length - walked) / d) * (b - a);
        break;
      }
      walked += d;
    }
    return e;
  }

  // Step 5: assembly -------------------------------------------------------------------
  void assemble();
  void add_vertices();
  void add_faces_and_loops();
  void add_shells_and_bodies();
  double loop_signed_area(const std::vector<std::uint32_t>& cycle, Vec3 normal) const;
  bool contains(const std::vector<std::uint32_t>& faces, Vec3 p) const;

  TriangleSoup soup_;
  const SolidProgram& prog_;
  BrepOptions opt_;
  Adjacency adj_;
  double dist_tol_ = 0;
  double order_tol_ = 0;
  std::vector<FaceDraft> drafts_;
  std::vector<std::uint32_t> tri_face_;
  std::vector<bool> is_vertex_;
  std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> cycles_;  // (face, points)
  std::vector<std::vector<std::uint32_t>> cycle_segments_;                   // per cycle
  std::vector<Segment> segments_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> segment_of_start_;
  std::vector<std::uint32_t> edge_of_segment_;
  std::vector<EdgeDraft> edge_drafts_;
  std::vector<std::uint32_t> vertex_of_point_;
  Model model_;
};

void Builder::assemble() {
  add_vertices();
  add_faces_and_loops();
  add_shells_and_bodies();
  std::vector<Triangle> tris;
  tris.reserve(soup_.triangles.size());
  for (std::uint32_t t = 0; t < soup_.triangles.size(); ++t) tris.push_back({soup_.triangles[t], FaceId(tri_face_[t])});
  model_.set_mesh(soup_.points, std::move(tris));
}

void Builder::add_vertices() {
  std::vector<std::uint32_t> points;
  for (std::uint32_t v = 0; v < is_vertex_.size(); ++v)
    if (is_vertex_[v]) points.push_back(v);
  std::sort(points.begin(), points.end(), [&](std::uint32_t a, std::uint32_t b) {
    return soup_.points[a] < soup_.points[b] || (soup_.points[a] == soup_.points[b] && a < b);
  });
  vertex_of_point_.assign(soup_.points.size(), kNone);
  for (std::uint32_t p : points) vertex_of_point_[p] = model_.add_vertex({soup_.points[p]}).value();
  for (const EdgeDraft& d : edge_drafts_) {
    const auto& pts = segments_[d.segment].points;
    Edge e;
    e.name = d.name;
    e.start = VertexId(vertex_of_point_[pts.front()]);
    e.end = VertexId(vertex_of_point_[pts.back()]);
    for (std::uint32_t p : pts) e.polyline.push_back(soup_.points[p]);
    e.faces = {FaceId(d.faces[0]), FaceId(d.faces[1])};
    e.length = d.length;
    e.midpoint = d.midpoint;
    model_.add_edge(std::move(e));
  }
}

double Builder::loop_signed_area(const std::vector<std::uint32_t>& cycle, Vec3 normal) const {
  Vec3 sum;
  for (std::size_t i = 0; i < cycle.size(); ++i)
    sum = sum + cross(soup_.points[cycle[i]], soup_.points[cycle[(i + 1) % cycle.size()]]);
  return 0.5 * dot(sum, normal);
}

void Builder::add_faces_and_loops() {
  // Loops of each face: oriented edges, started at their smallest (edge, sense).
  std::vector<std::vector<Loop>> loops_of(drafts_.size());
  for (std::size_t c = 0; c < cycles_.size(); ++c) {
    const std::uint32_t f = cycles_[c].first;
    Loop l;
    l.face = FaceId(f);
    for (std::uint32_t s : cycle_segments_[c]) {
      const std::uint32_t e = edge_of_segment_[s];
      l.edges.push_back({EdgeId(e), edge_drafts_[e].faces[0] == f ? Sense::Forward : Sense::Reversed});
    }
    auto key = [](const OrientedEdge& a) { return std::pair(a.edge, a.sense); };
    std::rotate(l.edges.begin(),
                std::min_element(l.edges.begin(), l.edges.end(),
                                 [&](const OrientedEdge& a, const OrientedEdge& b) { return key(a) < key(b); }),
                l.edges.end());
    l.outer = false;
    loops_of[f].push_back(std::move(l));
  }
  for (std::uint32_t f = 0; f < drafts_.size(); ++f) {
    const FaceDraft& d = drafts_[f];
    Face face;
    face.name = d.name;
    face.provenance = d.provenance;
    face.triangles = d.triangles;
    face.area = d.area;
    face.centroid = d.centroid;
    face.surface = prim(d.source).surface;
    Vec3 area_normal;
    double agreement = 0;
    for (std::uint32_t t : d.triangles) {
      const Vec3 n = triangle_area_normal(soup_, t);
      area_normal = area_normal + n;
      agreement += dot(n, surface_normal(face.surface, triangle_centroid(soup_, t)));
    }
    if (auto* plane = std::get_if<Plane>(&face.surface)) {  // orient the plane outwards
      if (dot(plane->normal, area_normal) < 0) plane->normal = -plane->normal;
      plane->origin = d.centroid - dot(d.centroid - plane->origin, plane->normal) * plane->normal;
      agreement = 1;
    }
    face.sense = agreement >= 0 ? Sense::Forward : Sense::Reversed;

    // The outer loop: on a plane the one running counter-clockwise around the normal (the
    // largest if rounding leaves several); elsewhere the first in edge order.
    auto& loops = loops_of[f];
    std::sort(loops.begin(), loops.end(), [](const Loop& a, const Loop& b) {
      return std::pair(a.edges[0].edge, a.edges[0].sense) < std::pair(b.edges[0].edge, b.edges[0].sense);
    });
    if (!loops.empty()) {
      std::size_t outer = 0;
      if (const auto* plane = std::get_if<Plane>(&face.surface)) {
        double best = -1e300;
        for (std::size_t i = 0; i < loops.size(); ++i) {
          std::vector<std::uint32_t> pts;
          for (const OrientedEdge& oe : loops[i].edges) {
            const auto& seg = segments_[oe.sense == Sense::Forward ? edge_drafts_[oe.edge.value()].segment
                                                                   : twin(edge_drafts_[oe.edge.value()].segment)];
            pts.insert(pts.end(), seg.points.begin(), seg.points.end() - 1);
          }
          const double a = loop_signed_area(pts, plane->normal);
          if (a > best) best = a, outer = i;
        }
      }
      loops[outer].outer = true;
      std::rotate(loops.begin(), loops.begin() + static_cast<std::ptrdiff_t>(outer), loops.begin() + static_cast<std::ptrdiff_t>(outer) + 1);
    }
    // Genus of the face from the Euler characteristic of its patch: chi = 2 - 2g - loops.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> sides;
    std::vector<std::uint32_t> pts;
    for (std::uint32_t t : d.triangles)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = soup_.triangles[t][k], b = soup_.triangles[t][(k + 1) % 3];
        sides[{std::min(a, b), std::max(a, b)}] = 1;
        pts.push_back(a);
      }
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    const long chi = static_cast<long>(pts.size()) - static_cast<long>(sides.size()) + static_cast<long>(d.triangles.size());
    face.genus = static_cast<int>((2 - static_cast<long>(loops.size()) - chi) / 2);
    const FaceId fid = model_.add_face(std::move(face));
    for (Loop& l : loops) model_.face(fid).loops.push_back(model_.add_loop(std::move(l)));
  }
}

void Builder::add_shells_and_bodies() {
  const auto nf = static_cast<std::uint32_t>(model_.num_faces());
  UnionFind uf(nf);
  for (const EdgeDraft& e : edge_drafts_) uf.unite(e.faces[0], e.faces[1]);
  std::map<std::uint32_t, std::vector<std::uint32_t>> faces_of_root;  // root = smallest face id
  for (std::uint32_t f = 0; f < nf; ++f) faces_of_root[uf.find(f)].push_back(f);

  struct ShellDraft {
    std::vector<std::uint32_t> faces;
    double volume = 0;
    int genus = 0;
  };
  std::vector<ShellDraft> shells;
  for (auto& [root, faces] : faces_of_root) {
    ShellDraft s{faces, 0, 0};
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> sides;
    std::vector<std::uint32_t> pts;
    long ntri = 0;
    for (std::uint32_t f : faces)
      for (std::uint32_t t : drafts_[f].triangles) {
        const auto& tri = soup_.triangles[t];
        s.volume += dot(soup_.points[tri[0]], cross(soup_.points[tri[1]], soup_.points[tri[2]])) / 6.0;
        for (int k = 0; k < 3; ++k) {
          sides[{std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3])}] = 1;
          pts.push_back(tri[k]);
        }
        ++ntri;
      }
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    const long chi = static_cast<long>(pts.size()) - static_cast<long>(sides.size()) + ntri;
    s.genus = static_cast<int>((2 - chi) / 2);
    shells.push_back(std::move(s));
  }
  // Outer shells (positive volume) make bodies; a void joins the smallest body containing it.
  std::vector<std::uint32_t> body_of_shell(shells.size(), kNone);
  for (std::uint32_t s = 0; s < shells.size(); ++s)
    if (shells[s].volume > 0) body_of_shell[s] = model_.add_body({"body" + std::to_string(model_.num_bodies()), {}}).value();
  for (std::uint32_t s = 0; s < shells.size(); ++s) {
    if (shells[s].volume > 0) continue;
    const Vec3 probe = soup_.points[soup_.triangles[drafts_[shells[s].faces[0]].triangles[0]][0]];
    double best = 1e300;
    for (std::uint32_t o = 0; o < shells.size(); ++o)
      if (shells[o].volume > 0 && shells[o].volume < best && contains(shells[o].faces, probe))
        best = shells[o].volume, body_of_shell[s] = body_of_shell[o];
    if (body_of_shell[s] == kNone)
      throw InputError("invalid result: a shell with negative volume lies inside no solid (inverted faces)");
  }
  for (std::uint32_t s = 0; s < shells.size(); ++s) {
    Shell shell;
    shell.body = BodyId(body_of_shell[s]);
    shell.outer = shells[s].volume > 0;
    shell.genus = shells[s].genus;
    for (std::uint32_t f : shells[s].faces) shell.faces.push_back({FaceId(f), model_.face(FaceId(f)).sense});
    const ShellId id = model_.add_shell(std::move(shell));
    for (std::uint32_t f : shells[s].faces) model_.face(FaceId(f)).shell = id;
    auto& body_shells = model_.body(BodyId(body_of_shell[s])).shells;
    body_shells.insert(model_.shell(id).outer ? body_shells.begin() : body_shells.end(), id);
  }
}

/// Point-in-solid by ray parity against the triangles of the given faces.
bool Builder::contains(const std::vector<std::uint32_t>& faces, Vec3 p) const {
  const Vec3 dir = normalized(Vec3{0.5773502691, 0.5773519, 0.5773486});  // avoids axis-aligned degeneracies
  int hits = 0;
  for (std::uint32_t f : faces)
    for (std::uint32_t t : drafts_[f].triangles) {
      const auto& tri = soup_.triangles[t];
      const Vec3 a = soup_.points[tri[0]], e1 = soup_.points[tri[1]] - a, e2 = soup_.points[tri[2]] - a;
      const Vec3 h = cross(dir, e2);
      const double det = dot(e1, h);
      if (std::abs(det) < 1e-300) continue;
      const Vec3 s = p - a;
      const double u = dot(s, h) / det;
      const Vec3 q = cross(s, e1);
      const double v = dot(dir, q) / det;
      if (u < 0 || v < 0 || u + v > 1) continue;
      if (dot(e2, q) / det > 0) ++hits;
    }
  return hits % 2 == 1;
}

}  // namespace

Model build_brep(const TriangleSoup& soup, const SolidProgram& program, const BrepOptions& options) {
  return Builder(soup, program, options).build();
}

}  // namespace vtm::kernel
