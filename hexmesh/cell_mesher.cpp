// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/cell_mesher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>

#include "hexmesh/facet_triangles.h"
#include "hexmesh/fan_quad.h"
#include "hexmesh/frozen_face.h"
#include "hexmesh/mapped_quad.h"
#include "hexmesh/mesh_correspondence.h"
#include "hexmesh/node_registry.h"
#include "hexmesh/plane_frame.h"
#include "hexmesh/quality.h"
#include "hexmesh/residual_fill.h"
#include "hexmesh/ring_quad.h"
#include "hexmesh/sweep.h"
#include "hexmesh/triangle_face.h"
#include "hexmesh/unstructured_quad.h"
#include "kernel/error.h"
#include "kernel/polyline.h"

namespace vtm::hexmesh {
namespace {

using kernel::Vec3;

/// The smallest scaled Jacobian of a quad of a tapered sweep's end mapped from its other end.
constexpr double kMinImageJacobian = 0.1;

/// The smallest corner sine of a ring's rows or a disk's O-grid preferred to the paver (about
/// sin 45 degrees: an O-grid's quads at its core's corners have 135-degree corners).
constexpr double kWellShapedRingSine = 0.7;

struct FaceMesh {
  std::vector<std::uint32_t> nodes;  // node id of each QuadMesh point
  std::vector<std::array<std::uint32_t, 4>> quads;  // node ids
};

/// A source face the quad mesher could not mesh with the boundary nodes the recipe gave it
/// (mesh_cells' one anticipated failure).
struct Unpaved {
  Diagnostic diagnostic;
};

class Mesher {
 public:
  Mesher(const vt::AnalysisTopology& t, const vt::Translator& tr, const vt::MeshAttributes& a, double tol,
         const MeshNumbering& numbering, const MeshSelection& selection)
      : t_(t), tr_(tr), a_(a), nodes_(tol), tol_(tol), numbering_(numbering), selection_(selection) {
    // The frozen nodes first: registry ids 1..f are theirs, so the meshers meet them.
    for (std::size_t i = 0; i < numbering.frozen.size(); ++i) {
      const Node& n = numbering.frozen[i];
      VTM_REQUIRE(n.id < numbering.first_node && (i == 0 || numbering.frozen[i - 1].id < n.id),
                  "mesh_cells: frozen node " + std::to_string(n.id) + " is out of order or not below the first new id");
      VTM_REQUIRE(nodes_.at(n.point) == i + 1, "mesh_cells: frozen node " + std::to_string(n.id) +
                                                   " lies on another frozen node");
    }
    choose_cells();
  }

  /// The sweeps of the selected cells, in the order of a_.sweeps (all of them by default).
  void choose_cells() {
    std::set<vt::ABodyId> wanted(selection_.cells.begin(), selection_.cells.end());
    VTM_REQUIRE(wanted.size() == selection_.cells.size(), "mesh_cells: a cell is selected twice");
    const bool all = wanted.empty();
    for (const auto& s : a_.sweeps)
      if (all || wanted.erase(s.cell)) chosen_.push_back(&s);
    for (vt::ABodyId c : a_.residual)
      if (all || wanted.erase(c)) chosen_residual_.push_back(c);
    VTM_REQUIRE(wanted.empty(), "mesh_cells: selected cell " +
                                    (wanted.empty() ? std::string() : std::to_string(wanted.begin()->value())) +
                                    " is neither swept by the recipe nor residual");
  }

  /// The frozen faces (§5.3) as meshed faces over the frozen nodes' registry ids (1..f), and
  /// their edges' nodes fixed: edge_points gives them, whatever the planning says. (The
  /// planning itself is left as it is: the twins of a frozen edge keep their planned nodes, so
  /// that an unchanged recipe reproduces the earlier mesh bit for bit; where they disagree
  /// with the frozen ones, the copy of mesh_sources does not fit and the face is morphed.)
  void install_frozen() {
    const auto& fz = numbering_.frozen;
    for (const FrozenFace& ff : selection_.frozen) {
      const std::string face = "mesh_cells: frozen face " + std::to_string(ff.face.value());
      VTM_REQUIRE(ff.face.value() < t_.face_count() && t_.face(ff.face).alive, face + " is not a face of the topology");
      VTM_REQUIRE(!faces_.count(ff.face), face + " is given twice");
      FaceMesh fm;
      for (const auto& q : ff.quads) {
        std::array<std::uint32_t, 4> r{};
        for (int c = 0; c < 4; ++c) {
          const auto it = std::lower_bound(fz.begin(), fz.end(), q[c], [](const Node& n, std::uint32_t id) { return n.id < id; });
          VTM_REQUIRE(it != fz.end() && it->id == q[c], face + ": node " + std::to_string(q[c]) + " is not a frozen node");
          r[c] = static_cast<std::uint32_t>(it - fz.begin()) + 1;
        }
        fm.quads.push_back(r);
      }
      for (const FrozenEdge& fe : frozen_edges(t_, ff.face, fm.quads, nodes_.points(), a_.edge_divisions, 1e3 * tol_)) {
        std::vector<Vec3> pts;
        for (std::uint32_t id : fe.nodes) pts.push_back(nodes_.points()[id - 1]);
        if (const auto it = frozen_edges_.find(fe.edge); it != frozen_edges_.end()) {
          VTM_REQUIRE(it->second == pts, face + ": edge " + std::to_string(fe.edge.value()) +
                                             " carries other frozen nodes than on another frozen face");
          continue;
        }
        frozen_edges_[fe.edge] = std::move(pts);
      }
      frozen_faces_.insert(ff.face);
      faces_[ff.face] = std::move(fm);
    }
  }

  /// Edges that climb along a sweep take their nodes at the cell's layer heights (each band
  /// divided evenly), so that the sweep's layers meet them; other edges are divided evenly.
  void plan_climbing_edges() {
    for (const auto& s : a_.sweeps) {
      const auto hs = heights(s);
      for (vt::AFaceId w : s.walls)
        for (const vt::ALoop& l : t_.face(w).loops)
          for (const auto& oe : l.edges) {
            const vt::AEdge& e = t_.edge(oe.edge);
            const double a = height(s, t_.vertex(e.start).point), b = height(s, t_.vertex(e.end).point);
            if (std::abs(a - b) <= tol_ || climbing_.count(oe.edge)) continue;
            std::vector<double> fractions;  // arc-length fractions from the edge's start
            for (double h : hs)
              if (h >= std::min(a, b) - tol_ && h <= std::max(a, b) + tol_) fractions.push_back((h - a) / (b - a));
            if (a > b) std::reverse(fractions.begin(), fractions.end());
            if (fractions.size() == static_cast<std::size_t>(a_.edge_divisions.at(oe.edge.value())) + 1)
              climbing_[oe.edge] = fractions;
          }
    }
    // A sweep maps its source's edges onto its target's, node for node: an edge whose twin
    // across a sweep has planned nodes takes the same (a corner strip swept across, whose
    // target is the wall of a stepped floor cell), until nothing changes.
    // (The twins are found once: the topology does not change while meshing.)
    std::vector<vt::Translator::EdgeTwin> twins;
    for (const auto& s : a_.sweeps) {
      for (const auto& tw : tr_.translated_edges(s.source, s.target, s.length * s.direction, tol_)) twins.push_back(tw);
      for (const auto& tw : level_twins(s)) twins.push_back(tw);
    }
    const auto chains = split_images();
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& c : chains) changed = plan_from_chain(c) || changed;
      for (const auto& tw : twins)
        for (const auto& [from, to, fwd] : {std::tuple{tw.edge, tw.image, tw.same_sense}, std::tuple{tw.image, tw.edge, tw.same_sense}}) {
          if (a_.edge_divisions.at(from.value()) != a_.edge_divisions.at(to.value())) continue;
          const auto it = climbing_.find(from);
          if (it == climbing_.end() || climbing_.count(to)) continue;
          std::vector<double> f = it->second;
          if (!fwd) {
            std::reverse(f.begin(), f.end());
            for (double& x : f) x = 1 - x;
          }
          climbing_[to] = f;
          changed = true;
        }
    }
  }

  /// The edges of s's walls that lie across the sweep strictly between its source and its
  /// target (a wall split along the sweep: the floor of a prism over a pocket and two
  /// columns), each with its twin on the source. A sweep by translation puts its layer
  /// nodes at the source's nodes moved; such an edge must carry the same nodes, or the TFI
  /// of its walls (and the faces of the cells beyond) misses the layer nodes: a crack.
  std::vector<vt::Translator::EdgeTwin> level_twins(const vt::SweepAttributes& s) const {
    std::vector<vt::Translator::EdgeTwin> out;
    for (vt::AFaceId w : s.walls)
      for (const auto& [h, across] : wall_levels(s, w))
        for (const auto& tw : tr_.translated_edges(s.source, w, h * s.direction, tol_))
          if (std::find(across.begin(), across.end(), tw.image) != across.end()) out.push_back(tw);
    return out;
  }

  /// The edges of wall w across s strictly between its source and its target, by height.
  std::vector<std::pair<double, std::vector<vt::AEdgeId>>> wall_levels(const vt::SweepAttributes& s, vt::AFaceId w) const {
    std::vector<std::pair<double, std::vector<vt::AEdgeId>>> out;
    for (const vt::ALoop& l : t_.face(w).loops)
      for (const auto& oe : l.edges) {
        const vt::AEdge& e = t_.edge(oe.edge);
        const double a = height(s, t_.vertex(e.start).point), b = height(s, t_.vertex(e.end).point);
        if (std::abs(a - b) > tol_ || a <= tol_ || a >= s.length - tol_) continue;
        const auto it = std::find_if(out.begin(), out.end(), [&](const auto& level) { return std::abs(level.first - a) <= tol_; });
        if (it == out.end()) out.push_back({a, {oe.edge}});
        else it->second.push_back(oe.edge);
      }
    return out;
  }

  /// An edge of a sweep's source (or target) whose image across the sweep is a chain of
  /// several edges of the target (or source): the neighbours imprinted the other end more
  /// finely (a rib's top edge over the column it is swept down, whose foot the plate's cells
  /// split). The recipe makes the divisions add up; the nodes must also meet: the edge takes
  /// its nodes from the chain's.
  struct SplitImage {
    vt::AEdgeId edge;
    std::vector<vt::AEdgeId> chain;  // along the edge, from its start
    Vec3 shift;                      // edge + shift = the chain
  };

  std::vector<SplitImage> split_images() const {
    std::vector<SplitImage> out;
    auto level_edges = [&](vt::AFaceId f) {
      std::vector<vt::AEdgeId> es;
      for (const vt::ALoop& l : t_.face(f).loops)
        for (const auto& oe : l.edges) es.push_back(oe.edge);
      return es;
    };
    for (const auto& s : a_.sweeps) {
      const auto source = level_edges(s.source), target = level_edges(s.target);
      add_split_images(source, target, s.length * s.direction, out);
      add_split_images(target, source, -s.length * s.direction, out);
      // The same between the source and the wall edges across the sweep (see level_twins).
      for (vt::AFaceId w : s.walls)
        for (const auto& [h, across] : wall_levels(s, w)) {
          add_split_images(source, across, h * s.direction, out);
          add_split_images(across, source, -h * s.direction, out);
        }
    }
    return out;
  }

  /// Every edge of `from` that `to`'s edges, moved by -shift, cover in two or more pieces.
  void add_split_images(const std::vector<vt::AEdgeId>& from, const std::vector<vt::AEdgeId>& to, Vec3 shift,
                        std::vector<SplitImage>& out) const {
    for (vt::AEdgeId e : from) {
      const auto& poly = t_.edge(e).polyline;
      std::vector<std::pair<double, vt::AEdgeId>> on;  // arc position of the piece's start
      for (vt::AEdgeId o : to) {
        const Vec3 a = t_.vertex(t_.edge(o).start).point - shift, b = t_.vertex(t_.edge(o).end).point - shift;
        const Vec3 m = tr_.edge_midpoint(o) - shift;
        if (kernel::distance(a, b) <= tol_ || kernel::dist_to_polyline(a, poly) > tol_ ||
            kernel::dist_to_polyline(b, poly) > tol_ || kernel::dist_to_polyline(m, poly) > tol_) continue;
        on.push_back({std::min(kernel::arc_length_at(poly, a), kernel::arc_length_at(poly, b)), o});
      }
      if (on.size() < 2) continue;
      std::sort(on.begin(), on.end());
      double covered = 0;
      SplitImage si{e, {}, shift};
      for (const auto& [pos, o] : on) covered += tr_.edge_length(o), si.chain.push_back(o);
      if (std::abs(covered - tr_.edge_length(e)) <= 1e3 * tol_) out.push_back(std::move(si));
    }
  }

  /// Plans c.edge's nodes from its chain's (once every piece's nodes are known: planned, or
  /// evenly divided because no rule plans them). Returns whether it planned.
  bool plan_from_chain(const SplitImage& c) {
    if (climbing_.count(c.edge)) return false;
    int total = 0;
    for (vt::AEdgeId o : c.chain) total += a_.edge_divisions.at(o.value());
    if (total != a_.edge_divisions.at(c.edge.value())) return false;
    const auto& poly = t_.edge(c.edge).polyline;
    const double length = tr_.edge_length(c.edge);
    std::vector<double> fractions{0};
    for (vt::AEdgeId o : c.chain) {
      auto pts = edge_points(o);
      if (kernel::arc_length_at(poly, pts.front() - c.shift) > kernel::arc_length_at(poly, pts.back() - c.shift))
        std::reverse(pts.begin(), pts.end());
      for (std::size_t k = 1; k < pts.size(); ++k) fractions.push_back(kernel::arc_length_at(poly, pts[k] - c.shift) / length);
    }
    fractions.back() = 1;
    climbing_[c.edge] = fractions;
    return true;
  }

  Expected<CellMeshes> run() {
    install_frozen();
    plan_climbing_edges();
    for (const auto& s : a_.sweeps)
      VTM_REQUIRE(heights(s).size() >= 2, "mesh_cells: cell " + std::to_string(s.cell.value()) + " has no layers");
    try {
      for (const auto* s : chosen_)
        for (vt::AFaceId w : s->walls)
          if (!faces_.count(w)) mesh_wall(*s, w);
      mesh_sources();
      CellMeshes out;
      std::size_t hexes = 0;
      for (const auto* s : chosen_) hexes += faces_.at(s->source).quads.size() * (heights(*s).size() - 1);
      out.volume.elements.reserve(hexes);
      out.scaled_jacobian.reserve(hexes);
      for (std::size_t c = 0; c < chosen_.size(); ++c) sweep_cell(*chosen_[c], static_cast<std::uint32_t>(c + 1), out);
      for (vt::ABodyId c : chosen_residual_) fill_cell(c, static_cast<std::uint32_t>(out.cells.size() + 1), out);
      for (const auto& [f, fm] : faces_)
        if (!frozen_faces_.count(f)) out.faces.push_back({f, fm.quads});
      renumber(out);
      return out;
    } catch (const Unpaved& u) {
      return u.diagnostic;
    }
  }

 private:
  std::vector<double> heights(const vt::SweepAttributes& s) const { return layer_heights(a_, s); }
  /// The layer heights within [lo, hi].
  std::vector<double> heights_between(const vt::SweepAttributes& s, double lo, double hi) const {
    std::vector<double> out;
    for (double h : heights(s))
      if (h >= lo - tol_ && h <= hi + tol_) out.push_back(h);
    return out;
  }

  /// The nodes of an edge from its start to its end (divisions by arc length).
  std::vector<Vec3> edge_points(vt::AEdgeId e) const {
    const int n = a_.edge_divisions.at(e.value());
    VTM_REQUIRE(n > 0, "mesh_cells: edge " + std::to_string(e.value()) + " has no divisions");
    if (const auto it = frozen_edges_.find(e); it != frozen_edges_.end()) return it->second;  // exactly the frozen nodes
    std::vector<Vec3> pts;
    const auto& poly = t_.edge(e).polyline;
    const auto corners = kernel::polyline_corners(poly);
    if (const auto it = climbing_.find(e); it != climbing_.end()) {
      for (double f : it->second) pts.push_back(tr_.edge_point(e, f));
    } else if (!corners.empty() && n % (corners.size() + 1) == 0) {
      // A curved edge divided at its corners, each facet in m (the recipe fixes it so): the
      // corners are nodes, also where the booleans cut a facet short (two holes meeting).
      const std::size_t m = static_cast<std::size_t>(n) / (corners.size() + 1);
      std::vector<Vec3> ends{poly.front()};
      for (std::size_t i : corners) ends.push_back(poly[i]);
      ends.push_back(poly.back());
      for (std::size_t k = 0; k + 1 < ends.size(); ++k)
        for (std::size_t j = 0; j < m; ++j)
          pts.push_back(ends[k] + (static_cast<double>(j) / static_cast<double>(m)) * (ends[k + 1] - ends[k]));
      pts.push_back(ends.back());
    } else {
      for (int k = 0; k <= n; ++k) pts.push_back(tr_.edge_point(e, static_cast<double>(k) / n));
    }
    pts.front() = t_.vertex(t_.edge(e).start).point;
    pts.back() = t_.vertex(t_.edge(e).end).point;
    return pts;
  }
  std::vector<Vec3> oriented_points(const vt::AOrientedEdge& oe) const {
    auto p = edge_points(oe.edge);
    if (oe.sense == kernel::Sense::Reversed) std::reverse(p.begin(), p.end());
    return p;
  }
  /// A chain of oriented edges as one node chain (shared ends once).
  std::vector<Vec3> chain(const std::vector<vt::AOrientedEdge>& es) const {
    std::vector<Vec3> out;
    for (const auto& oe : es) {
      const auto p = oriented_points(oe);
      out.insert(out.end(), out.empty() ? p.begin() : p.begin() + 1, p.end());
    }
    return out;
  }
  double height(const vt::SweepAttributes& s, Vec3 p) const { return sweep_height(t_, s, p); }

  /// The node chains of a face's loops, each closed (its first node not repeated).
  std::vector<std::vector<Vec3>> face_loops(vt::AFaceId f) const {
    std::vector<std::vector<Vec3>> loops;
    for (const vt::ALoop& l : t_.face(f).loops) {
      auto c = chain(l.edges);
      c.pop_back();
      loops.push_back(std::move(c));
    }
    return loops;
  }

  /// A planar face's plane with the normal of its loops (the face's normal).
  kernel::Plane loops_plane(vt::AFaceId f, const kernel::Plane& plane) const {
    kernel::Plane out = plane;
    out.normal = tr_.face_normal(f, plane.origin);
    return out;
  }

  FaceMesh register_mesh(const QuadMesh& q) {
    FaceMesh fm;
    for (const Vec3& p : q.points) fm.nodes.push_back(nodes_.at(p));
    for (const auto& quad : q.quads) fm.quads.push_back({fm.nodes[quad[0]], fm.nodes[quad[1]], fm.nodes[quad[2]], fm.nodes[quad[3]]});
    return fm;
  }

  /// A wall: mapped by TFI between its bottom chain, climbing chains and top chain, or, for a
  /// wall between two rings (a hole's side), rows interpolated between the rings. A wall of a
  /// tapered sweep (reasoners/sweepable.h) gets rows too, each node on the line from its
  /// bottom node to its top node at the layer's height: where hexmesh::sweep's blend of the
  /// cell's two ends puts the layers' nodes.
  void mesh_wall(const vt::SweepAttributes& s, vt::AFaceId w) {
    if (t_.face(w).loops.size() == 2) return mesh_ring_wall(s, w);
    const WallSides ws = wall_sides(s, w);
    const auto& pts = ws.sides;
    if (!vt::is_tapered(t_, s)) {
      MappedQuadOptions opt;
      opt.corner_tolerance = 1e-6;
      faces_[w] = register_mesh(mapped_quad(pts, opt));
      return;
    }
    const std::size_t n = pts[0].size() - 1, k = pts[1].size() - 1;
    const auto hs = heights_between(s, ws.lo, ws.hi);
    std::vector<std::vector<std::uint32_t>> grid(k + 1, std::vector<std::uint32_t>(n + 1));
    for (std::size_t j = 0; j <= k; ++j)
      for (std::size_t i = 0; i <= n; ++i) {
        const double f = (hs[j] - hs[0]) / (hs[k] - hs[0]);
        const Vec3 p = j == 0 ? pts[0][i] : j == k ? pts[2][n - i] : i == 0 ? pts[3][k - j] : i == n ? pts[1][j]
                                                                  : pts[0][i] + f * (pts[2][n - i] - pts[0][i]);
        grid[j][i] = nodes_.at(p);
      }
    FaceMesh fm;
    for (std::size_t j = 0; j < k; ++j)
      for (std::size_t i = 0; i < n; ++i) fm.quads.push_back({grid[j][i], grid[j][i + 1], grid[j + 1][i + 1], grid[j + 1][i]});
    faces_[w] = fm;
  }

  /// A wall's four node chains (mapped_quad.h's sides: bottom, climbing, top, climbing, the
  /// loop's way round) and the heights it spans.
  struct WallSides {
    std::array<std::vector<Vec3>, 4> sides;
    double lo = 0, hi = 0;
  };
  WallSides wall_sides(const vt::SweepAttributes& s, vt::AFaceId w) const {
    const auto& loops = t_.face(w).loops;
    WallSides out;
    auto [lo, hi] = wall_span(s, w);
    out.lo = lo, out.hi = hi;
    const std::size_t k = heights_between(s, lo, hi).size() - 1;  // layers the wall spans
    VTM_REQUIRE(loops.size() == 1, "mesh_cells: wall face " + std::to_string(w.value()) + " has " +
                                       std::to_string(loops.size()) + " loops");
    auto es = loops[0].edges;
    auto level = [&](const vt::AOrientedEdge& oe) {  // -1 bottom, +1 top, 0 climbing
      const double a = height(s, t_.vertex(t_.edge(oe.edge).start).point), b = height(s, t_.vertex(t_.edge(oe.edge).end).point);
      if (std::abs(a - b) > tol_) return 0;
      return a < 0.5 * (lo + hi) ? -1 : +1;
    };
    // Rotate so the loop starts with a bottom edge that follows a climbing one.
    std::size_t start = es.size();
    for (std::size_t i = 0; i < es.size() && start == es.size(); ++i)
      if (level(es[i]) == -1 && level(es[(i + es.size() - 1) % es.size()]) != -1) start = i;
    VTM_REQUIRE(start < es.size(), "mesh_cells: wall face " + std::to_string(w.value()) + " has no bottom side");
    std::rotate(es.begin(), es.begin() + static_cast<std::ptrdiff_t>(start), es.end());
    std::array<std::vector<vt::AOrientedEdge>, 4> sides;
    int side = 0;
    for (std::size_t i = 0; i < es.size(); ++i) {
      const int lv = level(es[i]);
      const int want = side == 0 ? -1 : side == 2 ? +1 : 0;
      if (lv != want) ++side;
      VTM_REQUIRE(side < 4, "mesh_cells: wall face " + std::to_string(w.value()) + " is not four-sided along the sweep");
      sides[static_cast<std::size_t>(side)].push_back(es[i]);
    }
    for (std::size_t i = 0; i < 4; ++i) out.sides[i] = chain(sides[i]);
    VTM_REQUIRE(out.sides[1].size() == k + 1 && out.sides[3].size() == k + 1,
                "mesh_cells: wall face " + std::to_string(w.value()) + " climbs in another number of layers than its cell");
    return out;
  }

  /// The lowest and highest heights of a wall's vertices along s.
  std::pair<double, double> wall_span(const vt::SweepAttributes& s, vt::AFaceId w) const {
    double lo = 1e300, hi = -1e300;
    for (const vt::ALoop& l : t_.face(w).loops)
      for (const auto& oe : l.edges)
        for (vt::AVertexId v : {t_.edge(oe.edge).start, t_.edge(oe.edge).end})
          lo = std::min(lo, height(s, t_.vertex(v).point)), hi = std::max(hi, height(s, t_.vertex(v).point));
    return {lo, hi};
  }

  /// A ring wall's two rings, the lower first, the upper reversed (the loops of a tube run
  /// opposite ways) and rotated so that its node k is the one across from the lower's node k.
  std::pair<std::vector<Vec3>, std::vector<Vec3>> wall_rings(const vt::SweepAttributes& s, vt::AFaceId w) const {
    const auto& loops = t_.face(w).loops;
    std::vector<Vec3> r0 = chain(loops[0].edges), r1 = chain(loops[1].edges);
    r0.pop_back();
    r1.pop_back();
    if (height(s, r0[0]) > height(s, r1[0])) std::swap(r0, r1);
    VTM_REQUIRE(r0.size() == r1.size(), "mesh_cells: the rings of wall face " + std::to_string(w.value()) + " differ");
    std::reverse(r1.begin(), r1.end());
    // Align the top ring with the bottom one: its node above r0[0] (nearest across the sweep:
    // for a cone's rings too, whose nodes at one angle are nearest).
    std::size_t shift = 0;
    double best = 1e300;
    for (std::size_t i = 0; i < r1.size(); ++i) {
      const Vec3 d = r1[i] - r0[0];
      const double off = kernel::norm(d - kernel::dot(d, s.direction) * s.direction);
      if (off < best) best = off, shift = i;
    }
    std::rotate(r1.begin(), r1.begin() + static_cast<std::ptrdiff_t>(shift), r1.end());
    return {std::move(r0), std::move(r1)};
  }

  void mesh_ring_wall(const vt::SweepAttributes& s, vt::AFaceId w) {
    const auto [lo, hi] = wall_span(s, w);
    const auto hs = heights_between(s, lo, hi);
    const std::size_t k = hs.size() - 1;
    const auto [r0, r1] = wall_rings(s, w);
    const std::size_t n = r0.size();
    FaceMesh fm;
    std::vector<std::vector<std::uint32_t>> rows(k + 1);
    for (std::size_t j = 0; j <= k; ++j)
      for (std::size_t i = 0; i < n; ++i)
        rows[j].push_back(nodes_.at(r0[i] + ((hs[j] - hs[0]) / (hs[k] - hs[0])) * (r1[i] - r0[i])));
    for (std::size_t j = 0; j < k; ++j)
      for (std::size_t i = 0; i < n; ++i)
        fm.quads.push_back({rows[j][i], rows[j][(i + 1) % n], rows[j + 1][(i + 1) % n], rows[j + 1][i]});
    faces_[w] = fm;
  }


  /// The node pairs (source end, target end) that the walls of tapered sweep s join: along
  /// each wall from its bottom chain to its top chain (every wall of a tapered sweep spans it
  /// whole, reasoners/sweepable.h).
  std::map<std::uint32_t, std::uint32_t> wall_columns(const vt::SweepAttributes& s) {
    std::map<std::uint32_t, std::uint32_t> out;
    for (vt::AFaceId w : s.walls) {
      const auto [lo, hi] = wall_span(s, w);
      if (std::abs(lo) > tol_ || std::abs(hi - s.length) > tol_) continue;
      if (t_.face(w).loops.size() == 2) {
        const auto [r0, r1] = wall_rings(s, w);
        for (std::size_t i = 0; i < r0.size(); ++i) out[nodes_.at(r0[i])] = nodes_.at(r1[i]);
      } else {
        const auto ws = wall_sides(s, w);
        const std::size_t n = ws.sides[0].size() - 1;
        for (std::size_t i = 0; i <= n; ++i) out[nodes_.at(ws.sides[0][i])] = nodes_.at(ws.sides[2][n - i]);
      }
    }
    return out;
  }

  void mesh_paved(vt::AFaceId f) {
    const auto* plane = std::get_if<kernel::Plane>(&t_.face(f).surface);
    VTM_REQUIRE(plane, "mesh_cells: source face " + std::to_string(f.value()) + " is not planar");
    const std::vector<std::vector<Vec3>> loops = face_loops(f);
    // A four-sided patch with equal opposite sides (the recipe maps them where it can) gets a
    // structured grid by TFI; anything else is paved.
    const kernel::Plane outward = loops_plane(f, *plane);
    if (auto mapped = mapped_if_four_sided(loops, outward.normal)) {
      faces_[f] = register_mesh(*mapped);
      return;
    }
    // An annulus (a tube's end, a washer, a boss's top around its hole) whose rings have as
    // many nodes each: rows between the rings, an O-grid, when every quad of the rows is well
    // shaped (corners within 45 degrees of a right angle); the paver leaves such a face with
    // triangles recombined into kites (scaled Jacobian about 0.5 on a tube's end).
    if (auto ring = ring_quad(loops, outward.normal, a_.size, kWellShapedRingSine)) {
      faces_[f] = register_mesh(*ring);
      return;
    }
    // A disk-like face (a shaft's end, a boss's top): its O-grid, likewise when well shaped.
    if (loops.size() == 1)
      if (auto disk = disk_quad(loops[0], outward.normal, a_.size, kWellShapedRingSine)) {
        faces_[f] = register_mesh(*disk);
        return;
      }
    // A finer interior sometimes succeeds where the first try leaves a folded quad.
    // The paver's general fallback (the recombination) comes last, after the ring and the
    // fan, so that the faces these mesh keep their meshes.
    UnstructuredQuadOptions split_only, recombine_only;
    split_only.method = PaveMethod::split_only;
    recombine_only.method = PaveMethod::recombine_only;
    auto q = unstructured_quad(loops, outward, a_.size, split_only);
    for (double factor : {0.7, 0.5})
      if (!q.has_value()) q = unstructured_quad(loops, outward, factor * a_.size, split_only);
    // A ring (one hole, as many nodes as the outer loop) the paver cannot fill: rows between
    // the rings (a narrow annulus of facets, whose thin triangles split into folded quads).
    if (!q.has_value())
      if (auto ring = ring_quad(loops, outward.normal, a_.size)) {
        faces_[f] = register_mesh(*ring);
        return;
      }
    // A sliver a few nodes round: quads around one centre node.
    if (!q.has_value() && loops.size() == 1)
      if (auto fan = fan_quad(loops[0], outward.normal)) {
        faces_[f] = register_mesh(*fan);
        return;
      }
    if (!q.has_value()) q = unstructured_quad(loops, outward, a_.size, recombine_only);
    if (!q.has_value())
      throw Unpaved{{"unpaved", "face " + std::to_string(f.value()) + ": " + q.error().message, {std::to_string(f.value())}}};
    faces_[f] = register_mesh(q.value());
  }

  /// A face with one loop that turns at exactly four nodes, opposite sides with equal node
  /// counts: mapped by TFI instead of paved, unless a quad of the TFI is not positive (a
  /// concave face with four corners, such as a disk notched from its side, folds).
  static std::optional<QuadMesh> mapped_if_four_sided(const std::vector<std::vector<Vec3>>& loops, Vec3 normal) {
    if (loops.size() != 1) return std::nullopt;
    const auto& l = loops[0];
    const std::size_t n = l.size();
    std::vector<std::size_t> corners;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 a = kernel::normalized(l[i] - l[(i + n - 1) % n]), b = kernel::normalized(l[(i + 1) % n] - l[i]);
      if (kernel::dot(a, b) < std::cos(0.5)) corners.push_back(i);
    }
    if (corners.size() != 4) return std::nullopt;
    std::array<std::vector<Vec3>, 4> sides;
    for (std::size_t k = 0; k < 4; ++k)
      for (std::size_t i = corners[k];; i = (i + 1) % n) {
        sides[k].push_back(l[i]);
        if (i == corners[(k + 1) % 4]) break;
      }
    if (sides[0].size() != sides[2].size() || sides[1].size() != sides[3].size()) return std::nullopt;
    QuadMesh m = mapped_quad(sides);
    auto all_positive = [&](Vec3 n) {
      return std::all_of(m.quads.begin(), m.quads.end(), [&](const auto& q) {
        return quad_scaled_jacobian({m.points[q[0]], m.points[q[1]], m.points[q[2]], m.points[q[3]]}, n) > 0;
      });
    };
    if (!all_positive(normal) && !all_positive(-1.0 * normal)) return std::nullopt;
    return m;
  }

  /// The sources (and the targets other sweeps start from): a face meshed already (a mapped
  /// wall of a neighbour) is copied across its sweep onto the face at the other end when that
  /// one has no mesh yet; when nothing is left to copy, the first unmeshed source is paved,
  /// and its mesh is copied on in turn (a chain of sweeps: a strip swept onto a face that
  /// another cell sweeps from gets that cell's mesh, not a second paving).
  void mesh_sources() {
    // A target shared with another sweep's end, or with a residual cell (which takes its
    // quads for pyramids), is meshed before the sweep: a copy of the source where it fits.
    std::set<vt::AFaceId> residual_faces;
    for (vt::ABodyId c : chosen_residual_)
      for (const vt::AOrientedFace& of : t_.body(c).faces) residual_faces.insert(of.face);
    auto shared = [&](const vt::SweepAttributes& s, vt::AFaceId f) {
      if (residual_faces.count(f)) return true;
      for (const auto& o : a_.sweeps)
        if (o.cell != s.cell && (o.source == f || o.target == f)) return true;
      return false;
    };
    for (;;) {
      bool changed = false;
      for (const auto* sp : chosen_) {
        const vt::SweepAttributes& s = *sp;
        const bool src = faces_.count(s.source) > 0, tgt = faces_.count(s.target) > 0;
        const Vec3 shift = s.length * s.direction;
        if (vt::is_tapered(t_, s) && src != tgt) {  // the other end is the image of the meshed one
          image_through_walls(s, src);
          changed = true;
        } else if (!src && tgt) {
          if (copy_fits(s.target, s.source, -1.0 * shift)) copy_across(s.target, s.source, -1.0 * shift), translated_.insert(s.cell);
          else mesh_apart(s.target, s.source, -1.0 * shift), translated_.erase(s.cell);  // swept onto the target's own mesh (target_points)
          changed = true;
        } else if (src && !tgt && shared(s, s.target)) {
          // (A source paved on its own put its cell among the translated ones; a target
          // meshed apart takes it out again, or the sweep would miss the target's nodes.)
          if (copy_fits(s.source, s.target, shift)) copy_across(s.source, s.target, shift), translated_.insert(s.cell);
          else mesh_apart(s.source, s.target, shift), translated_.erase(s.cell);
          changed = true;
        }
      }
      if (changed) continue;
      const auto next = std::find_if(chosen_.begin(), chosen_.end(), [&](const auto* s) { return !faces_.count(s->source); });
      if (next == chosen_.end()) break;
      mesh_paved((*next)->source);
      // A source paved on its own sweeps by translation unless its target was meshed apart
      // (or is the image of a tapered sweep, on the next round).
      if (!faces_.count((*next)->target) && !vt::is_tapered(t_, **next)) translated_.insert((*next)->cell);
    }
    // A target left to the sweep whose edges do not carry the source's nodes moved (see
    // copy_fits) is meshed on its own; the sweep blends onto it.
    for (const auto* s : chosen_)
      if (!faces_.count(s->target) && !copy_fits(s->source, s->target, s->length * s->direction)) {
        mesh_apart(s->source, s->target, s->length * s->direction);
        translated_.erase(s->cell);
      }
  }

  /// The other end of tapered sweep s meshed as the image of the end meshed already (the
  /// source if from_source): the same quads, the boundary nodes going to the nodes the walls
  /// join them to (wall_columns), an inner node p to A(p) + the inverse-distance blend of what
  /// A misses on the boundary, A the affine map of the end's plane that fits the boundary's
  /// pairs best (least squares: exact for a frustum's similar ends, so its inside is the
  /// source scaled). The pairs are kept for the sweep (images_). Throws Unpaved (code
  /// "tapered") when the image has a quad folded or turned over.
  void image_through_walls(const vt::SweepAttributes& s, bool from_source) {
    const vt::AFaceId from = from_source ? s.source : s.target, to = from_source ? s.target : s.source;
    std::map<std::uint32_t, std::uint32_t> image;  // from's node -> to's node
    for (const auto& [a, b] : wall_columns(s)) from_source ? image[a] = b : image[b] = a;
    const auto* plane = std::get_if<kernel::Plane>(&t_.face(from).surface);
    VTM_REQUIRE(plane, "mesh_cells: the ends of tapered cell " + std::to_string(s.cell.value()) + " are not planar");
    const detail::Frame fr = detail::make_frame(*plane);
    const auto& pts = nodes_.points();
    // Least squares q = c + u U + v V over the boundary pairs: the 3 x 3 normal equations.
    std::array<std::array<double, 3>, 3> m{};
    std::array<Vec3, 3> rhs{};
    std::vector<std::pair<Vec3, Vec3>> pairs;  // from's boundary point, to's
    for (const auto& q : faces_.at(from).quads)
      for (std::uint32_t id : q)
        if (const auto it = image.find(id); it != image.end()) pairs.emplace_back(pts[id - 1], pts[it->second - 1]);
    std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
      return std::tie(a.first.x, a.first.y, a.first.z) < std::tie(b.first.x, b.first.y, b.first.z);
    });
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (const auto& [p, q] : pairs) {
      const auto uv = fr.to_2d(p);
      const std::array<double, 3> r{1, uv[0], uv[1]};
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] += r[i] * r[j];
        rhs[i] = rhs[i] + r[i] * q;
      }
    }
    for (const auto& loop : face_loops(from))  // (the reasoner makes every wall run end to end)
      for (const Vec3& p : loop)
        VTM_REQUIRE(image.count(nodes_.at(p)), "mesh_cells: tapered cell " + std::to_string(s.cell.value()) +
                                                   ": a boundary node of face " + std::to_string(from.value()) +
                                                   " is on no wall from end to end");
    const std::array<Vec3, 3> fit = solve3(m, rhs);
    auto affine = [&](Vec3 p) {
      const auto uv = fr.to_2d(p);
      return fit[0] + uv[0] * fit[1] + uv[1] * fit[2];
    };
    std::vector<std::pair<Vec3, Vec3>> misses;  // boundary point, what the fit misses there
    for (const auto& [p, q] : pairs) misses.emplace_back(p, q - affine(p));
    FaceMesh fm;
    for (const auto& q : faces_.at(from).quads) {
      std::array<std::uint32_t, 4> r{};
      for (int c = 0; c < 4; ++c) {
        auto [it, fresh] = image.try_emplace(q[c], 0);
        if (fresh) {
          const Vec3 p = pts[q[c] - 1];
          Vec3 blend;
          double weight = 0;
          for (const auto& [at, d] : misses) {
            const double w = 1 / std::max(kernel::dot(p - at, p - at), tol_ * tol_);
            blend = blend + w * d, weight += w;
          }
          it->second = nodes_.at(affine(p) + (weight > 0 ? blend / weight : Vec3{}));
        }
        r[c] = it->second;
      }
      fm.quads.push_back(r);
    }
    // Every quad of the image turns the way its original does, convex.
    for (std::size_t i = 0; i < fm.quads.size(); ++i) {
      const auto& a = faces_.at(from).quads[i];
      const auto& b = fm.quads[i];
      auto corners = [&](const std::array<std::uint32_t, 4>& q) {
        return std::array<Vec3, 4>{pts[q[0] - 1], pts[q[1] - 1], pts[q[2] - 1], pts[q[3] - 1]};
      };
      const Vec3 na = kernel::cross(pts[a[2] - 1] - pts[a[0] - 1], pts[a[3] - 1] - pts[a[1] - 1]);
      const Vec3 n = kernel::dot(na, fr.n) >= 0 ? fr.n : -1.0 * fr.n;
      if (!(quad_scaled_jacobian(corners(b), n) > kMinImageJacobian))
        throw Unpaved{{"tapered",
                       "cell " + std::to_string(s.cell.value()) + " (a tapered sweep): face " + std::to_string(from.value()) +
                           "'s mesh mapped through the walls onto face " + std::to_string(to.value()) +
                           " folds at quad " + std::to_string(i) + " (the ends differ too much for one sweep)",
                       {std::to_string(to.value())}}};
    }
    faces_[to] = fm;
    std::map<std::uint32_t, std::uint32_t>& onto = images_[s.cell];
    for (const auto& [a, b] : image) from_source ? onto[a] = b : onto[b] = a;
  }

  /// x solving m x = rhs (3 x 3, vector right-hand sides) by Gaussian elimination with
  /// partial pivoting. Pre: m not singular (the boundary of a face spans its plane).
  static std::array<Vec3, 3> solve3(std::array<std::array<double, 3>, 3> m, std::array<Vec3, 3> rhs) {
    for (int c = 0; c < 3; ++c) {
      int piv = c;
      for (int r = c + 1; r < 3; ++r)
        if (std::abs(m[r][c]) > std::abs(m[piv][c])) piv = r;
      VTM_REQUIRE(std::abs(m[piv][c]) > 0, "mesh_cells: a tapered end's boundary does not span its plane");
      std::swap(m[c], m[piv]);
      std::swap(rhs[c], rhs[piv]);
      for (int r = 0; r < 3; ++r) {
        if (r == c) continue;
        const double f = m[r][c] / m[c][c];
        for (int k = 0; k < 3; ++k) m[r][k] -= f * m[c][k];
        rhs[r] = rhs[r] - f * rhs[c];
      }
    }
    return {rhs[0] / m[0][0], rhs[1] / m[1][1], rhs[2] / m[2][2]};
  }

  /// Whether every node of the edges of face `to` is a node of face `from`'s mesh moved by
  /// shift, so that a copy of that mesh meets them. Not so when an edge and its twin got
  /// their nodes from different sweeps they climb (lateral edges of two cells swept across
  /// this one whose layers differ), or when `to` has a vertex `from` has not: `to` is then
  /// meshed on its own and the sweep blends between the two ends.
  bool copy_fits(vt::AFaceId from, vt::AFaceId to, Vec3 shift) const {
    NodeRegistry moved(tol_);
    std::uint32_t n = 0;
    for (const auto& q : faces_.at(from).quads)
      for (std::uint32_t id : q) n = std::max(n, moved.at(nodes_.points()[id - 1] + shift));
    for (const vt::ALoop& l : t_.face(to).loops)
      for (const auto& oe : l.edges)
        for (const Vec3& p : edge_points(oe.edge))
          if (moved.at(p) > n) return false;
    return true;
  }

  /// Face `to` meshed as the image of face `from` (meshed already) moved by `shift`.
  void copy_across(vt::AFaceId from, vt::AFaceId to, Vec3 shift) {
    const FaceMesh& src = faces_.at(from);
    FaceMesh fm;
    std::map<std::uint32_t, std::uint32_t> image;
    for (const auto& q : src.quads) {
      std::array<std::uint32_t, 4> r{};
      for (int c = 0; c < 4; ++c) {
        auto [it, fresh] = image.try_emplace(q[c], 0);
        if (fresh) it->second = nodes_.at(nodes_.points()[q[c] - 1] + shift);
        r[c] = it->second;
      }
      fm.quads.push_back(r);
    }
    faces_[to] = fm;
  }

  /// Face `to`, whose edges do not carry from's nodes moved (copy_fits is false), meshed
  /// apart from `from`: morphed from it where every edge has a twin, else paved.
  void mesh_apart(vt::AFaceId from, vt::AFaceId to, Vec3 shift) {
    if (!morph_across(from, to, shift)) mesh_paved(to);
  }

  /// Face `to` meshed as the image of face `from` (meshed already) with the same quads: the
  /// nodes on from's edges go to the nodes of their twins on to's edges (by position along
  /// the twin, hexmesh::sweep's correspondence), the others are moved by `shift` plus the
  /// inverse-distance blend of the boundary's displacements. For a face whose edges carry
  /// other nodes than from's moved (see copy_fits): the sweep then blends between two meshes
  /// of one structure instead of two pavings that need not match. False (nothing meshed)
  /// when an edge of `to` has no twin with as many nodes.
  bool morph_across(vt::AFaceId from, vt::AFaceId to, Vec3 shift) {
    std::map<std::uint32_t, std::uint32_t> boundary;  // from's node -> to's node
    std::size_t twinned = 0;
    for (const auto& tw : tr_.translated_edges(from, to, shift, tol_)) {
      const auto a = edge_points(tw.edge), b = edge_points(tw.image);
      if (a.size() != b.size()) return false;
      for (std::size_t k = 0; k < a.size(); ++k) boundary[nodes_.at(a[k])] = nodes_.at(b[tw.same_sense ? k : b.size() - 1 - k]);
      ++twinned;
    }
    std::size_t edges = 0;
    for (const vt::ALoop& l : t_.face(to).loops) edges += l.edges.size();
    if (twinned != edges) return false;
    std::vector<std::pair<Vec3, Vec3>> moves;  // boundary point, its displacement beyond shift
    for (const auto& [a, b] : boundary) {
      const Vec3 pa = nodes_.points()[a - 1];
      moves.emplace_back(pa, nodes_.points()[b - 1] - (pa + shift));
    }
    FaceMesh fm;
    std::map<std::uint32_t, std::uint32_t> image = boundary;
    for (const auto& q : faces_.at(from).quads) {
      std::array<std::uint32_t, 4> r{};
      for (int c = 0; c < 4; ++c) {
        auto [it, fresh] = image.try_emplace(q[c], 0);
        if (fresh) {
          const Vec3 p = nodes_.points()[q[c] - 1];
          Vec3 blend;
          double weight = 0;
          for (const auto& [at, d] : moves) {
            const double w = 1 / std::max(kernel::dot(p - at, p - at), tol_ * tol_);
            blend = blend + w * d, weight += w;
          }
          it->second = nodes_.at(p + shift + (weight > 0 ? blend / weight : Vec3{}));
        }
        r[c] = it->second;
      }
      fm.quads.push_back(r);
    }
    faces_[to] = fm;
    return true;
  }

  /// Where the sweep of s takes each source point: nullopt when its target is the source
  /// moved along the sweep (a copy, or nothing meshed there yet), else the target mesh's node
  /// for each point, found through the edge twins of the sweep and the quad structure
  /// (hexmesh/mesh_correspondence.h). The two end meshes were made for different cells (the
  /// mapped walls of two neighbours whose layers differ): the sweep blends between them.
  std::optional<std::vector<Vec3>> target_points(const vt::SweepAttributes& s, const FaceMesh& src,
                                                 const std::vector<std::uint32_t>& ids) {
    const auto it = faces_.find(s.target);
    if (translated_.count(s.cell) || it == faces_.end()) return std::nullopt;
    if (const auto im = images_.find(s.cell); im != images_.end()) {  // a tapered sweep's image
      std::vector<Vec3> out;
      for (std::uint32_t id : ids) out.push_back(nodes_.points()[im->second.at(id) - 1]);
      return out;
    }
    // Seeds: the nodes of the source's edges on the target's; in a tapered sweep, what its
    // walls join.
    std::map<std::uint32_t, std::uint32_t> seeds = vt::is_tapered(t_, s) ? wall_columns(s) : std::map<std::uint32_t, std::uint32_t>{};
    for (const auto& tw : tr_.translated_edges(s.source, s.target, s.length * s.direction, tol_)) {
      const auto from = edge_points(tw.edge), to = edge_points(tw.image);
      VTM_REQUIRE(from.size() == to.size(), "mesh_cells: cell " + std::to_string(s.cell.value()) + ": edge " +
                                                std::to_string(tw.edge.value()) + " and its twin have other divisions");
      for (std::size_t k = 0; k < from.size(); ++k)
        seeds[nodes_.at(from[k])] = nodes_.at(to[tw.same_sense ? k : to.size() - 1 - k]);
    }
    const auto map = quad_correspondence(src.quads, it->second.quads, seeds);
    if (!map)
      throw ContractError("mesh_cells: cell " + std::to_string(s.cell.value()) + ": its source and target meshes differ: " +
                          map.error().message);
    std::vector<Vec3> out;
    bool moved = true;
    for (std::uint32_t id : ids) {
      const Vec3 p = nodes_.points()[id - 1], q = nodes_.points()[map.value().at(id) - 1];
      out.push_back(q);
      moved = moved && kernel::distance(p + s.length * s.direction, q) <= tol_;
    }
    if (moved) return std::nullopt;  // a translation after all: the exact translation sweep
    return out;
  }

  /// Hexes: the cell's source mesh swept through its layers by hexmesh::sweep; every layer
  /// node goes through the registry, which finds the wall meshes' nodes again.
  void sweep_cell(const vt::SweepAttributes& s, std::uint32_t pid, CellMeshes& out) {
    const FaceMesh& src = faces_.at(s.source);
    // The source as a QuadMesh, its points in the order the quads first reach them.
    constexpr std::uint32_t kNone = 0xFFFFFFFF;
    std::vector<std::uint32_t> local(nodes_.points().size() + 1, kNone), ids;
    QuadMesh q;
    for (const auto& quad : src.quads) {
      std::array<std::uint32_t, 4> lq{};
      for (int c = 0; c < 4; ++c) {
        if (local[quad[c]] == kNone) {
          local[quad[c]] = static_cast<std::uint32_t>(q.points.size());
          q.points.push_back(nodes_.points()[quad[c] - 1]);
          ids.push_back(quad[c]);
        }
        lq[c] = local[quad[c]];
      }
      q.quads.push_back(lq);
    }
    const auto onto = target_points(s, src, ids);
    auto swept = onto ? hexmesh::sweep(q, *onto, heights(s)) : hexmesh::sweep(q, s.direction, heights(s));
    if (!swept) throw ContractError("mesh_cells: cell " + std::to_string(s.cell.value()) + ": " + swept.error().message);
    const SweptMesh& m = swept.value();
    // Node ids column by column (a source node, then the layers above it). A layer point the
    // registry merges into a wall node within its tolerance takes that node's coordinates.
    std::vector<std::uint32_t> id(m.points.size());
    std::vector<char> moved(m.points.size());
    for (std::size_t i = 0; i < m.n_layer; ++i)
      for (std::size_t k = 0, j = i; k <= m.layers; ++k, j += m.n_layer) {
        id[j] = nodes_.at(m.points[j]);
        moved[j] = !(nodes_.points()[id[j] - 1] == m.points[j]);
      }
    for (std::size_t h = 0; h < m.hexes.size(); ++h) {
      Element e;
      e.id = static_cast<std::uint32_t>(out.volume.elements.size() + 1);
      e.type = ElementType::Hex8;
      e.property = pid;
      bool any_moved = false;
      for (int c = 0; c < 8; ++c) {
        e.nodes[c] = id[m.hexes[h][c]];
        any_moved = any_moved || moved[m.hexes[h][c]];
      }
      double sj = m.scaled_jacobian[h];
      if (any_moved) {
        std::array<Vec3, 8> corners;
        for (int c = 0; c < 8; ++c) corners[c] = nodes_.points()[e.nodes[c] - 1];
        sj = hex_scaled_jacobian(corners);
      }
      VTM_REQUIRE(sj > 0, "mesh_cells: cell " + std::to_string(s.cell.value()) + ": hex " + std::to_string(e.id) +
                              " is not positive on the merged wall nodes");
      out.volume.elements.push_back(e);
      out.scaled_jacobian.push_back(sj);
    }
    out.cells.push_back(s.cell);
  }

  /// A residual cell (§3.5): its faces that hex cells share are their quad meshes, given to
  /// hexmesh::fill_residual for a pyramid each; its other faces are triangulated (once, for
  /// both cells of a face two residual cells share); pyramids and tets fill it. Every face is
  /// oriented into the cell: its loops' normal, against the cell's sense of it.
  void fill_cell(vt::ABodyId cell, std::uint32_t pid, CellMeshes& out) {
    const std::string where = "residual cell " + std::to_string(cell.value());
    ResidualBoundary b;
    std::set<std::uint32_t> used;
    auto inward = [&](const vt::AOrientedFace& of, Vec3 at) {
      const Vec3 n = tr_.face_normal(of.face, at);
      return of.sense == kernel::Sense::Forward ? -n : n;
    };
    for (const vt::AOrientedFace& of : t_.body(cell).faces) {
      if (const auto it = faces_.find(of.face); it != faces_.end()) {
        for (std::array<std::uint32_t, 4> q : it->second.quads) {
          const auto& pt = nodes_.points();
          const Vec3 a = pt[q[0] - 1], c1 = pt[q[1] - 1], c2 = pt[q[2] - 1], c3 = pt[q[3] - 1];
          const Vec3 normal = kernel::cross(c2 - a, c3 - c1);
          if (kernel::dot(normal, inward(of, 0.25 * (a + c1 + c2 + c3))) < 0) std::swap(q[1], q[3]);
          b.hex_quads.push_back(q);
          used.insert(q.begin(), q.end());
        }
        continue;
      }
      // (A face shared with a swept cell that is not meshed now must be given frozen: its
      // quads are in the kept mesh; triangles there would not meet them.)
      for (vt::ABodyId other : t_.face(of.face).cells)
        if (other.valid() && other != cell && std::none_of(a_.residual.begin(), a_.residual.end(), [&](vt::ABodyId r) { return r == other; }))
          throw Unpaved{{"residual", where + ": face " + std::to_string(of.face.value()) + " is shared with swept cell " +
                                         std::to_string(other.value()) + ", which is neither meshed now nor given frozen",
                         {std::to_string(cell.value())}}};
      auto tri = triangles_.find(of.face);
      if (tri == triangles_.end()) tri = triangles_.emplace(of.face, triangulate(of.face, where)).first;
      for (std::array<std::uint32_t, 3> t : tri->second) {
        const auto& pt = nodes_.points();
        const Vec3 a = pt[t[0] - 1], c1 = pt[t[1] - 1], c2 = pt[t[2] - 1];
        if (kernel::dot(kernel::cross(c1 - a, c2 - a), inward(of, (a + c1 + c2) / 3.0)) < 0) std::swap(t[1], t[2]);
        b.own_triangles.push_back(t);
        used.insert(t.begin(), t.end());
      }
    }
    for (std::uint32_t id : used) b.nodes.push_back({id, nodes_.points()[id - 1]});
    ResidualOptions o;
    o.size = a_.size;
    o.property = pid;
    const ResidualNumbering numbering{static_cast<std::uint32_t>(nodes_.points().size() + 1),
                                      static_cast<std::uint32_t>(out.volume.elements.size() + 1)};
    const auto t0 = std::chrono::steady_clock::now();
    auto filled = fill_residual(b, o, numbering);
    out.residual_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!filled)
      throw Unpaved{{"residual", where + " (" + filled.error().code + "): " + filled.error().message,
                     {std::to_string(cell.value())}}};
    for (const Node& n : filled.value().new_nodes)
      if (nodes_.at(n.point) != n.id)
        throw ContractError("mesh_cells: " + where + ": a new node of its tetrahedra lies on another node");
    for (const auto* elements : {&filled.value().pyramids, &filled.value().tets})
      for (const Element& e : *elements) {
        std::vector<Vec3> corners;
        for (int c = 0; c < node_count(e.type); ++c) corners.push_back(nodes_.points()[e.nodes[c] - 1]);
        out.volume.elements.push_back(e);
        out.scaled_jacobian.push_back(scaled_jacobian(e.type, corners));
      }
    out.cells.push_back(cell);
  }

  /// The triangles (registry ids) of a face only residual cells have, in the orientation of
  /// its loops' normal.
  std::vector<std::array<std::uint32_t, 3>> triangulate(vt::AFaceId f, const std::string& where) {
    const auto* plane = std::get_if<kernel::Plane>(&t_.face(f).surface);
    if (!plane) return triangulate_facets(f, where);
    auto m = triangle_face(face_loops(f), loops_plane(f, *plane), a_.size);
    if (!m)
      throw Unpaved{{"residual", where + ": face " + std::to_string(f.value()) + ": " + m.error().message,
                     {where.substr(14)}}};
    std::vector<std::uint32_t> id;
    for (const Vec3& p : m.value().points) id.push_back(nodes_.at(p));
    std::vector<std::array<std::uint32_t, 3>> tris;
    for (const auto& t : m.value().triangles) tris.push_back({id[t[0]], id[t[1]], id[t[2]]});
    return tris;
  }

  /// A curved face of residual cells, on its design face's facets (hexmesh/facet_triangles.h;
  /// a piece of a design face keeps the facets its loops enclose): every node on the model's
  /// surface. Limitation: a piece whose boundary crosses facets (no facet corners) is refused.
  std::vector<std::array<std::uint32_t, 3>> triangulate_facets(vt::AFaceId f, const std::string& where) {
    const std::string face = "face " + std::to_string(f.value());
    auto refuse = [&](const std::string& why) {
      return Unpaved{{"residual", where + ": " + face + " is curved and " + why, {where.substr(14)}}};
    };
    const vt::Host host = t_.design_host(2, f.value());
    if (!host.design) throw refuse("hosted by no design face");
    const kernel::Model& model = tr_.design();
    FacetedFace faceted;
    std::map<std::uint32_t, std::uint32_t> local;  // model point -> faceted.points
    for (std::uint32_t i : model.face(kernel::FaceId(host.id)).triangles) {
      std::array<std::uint32_t, 3> t{};
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = model.triangles()[i].v[k];
        const auto [it, added] = local.emplace(v, static_cast<std::uint32_t>(faceted.points.size()));
        if (added) faceted.points.push_back(model.points()[v]);
        t[k] = it->second;
      }
      faceted.facets.push_back(t);
    }
    // The facets facing the way the face's loops do (the face's normal), the boundary as the
    // loops run: a piece of the design face keeps the facets its loops enclose.
    double facing = 0;
    for (const auto& t : faceted.facets) {
      const Vec3 a = faceted.points[t[0]], b = faceted.points[t[1]], c = faceted.points[t[2]];
      facing += kernel::dot(kernel::cross(b - a, c - a), tr_.face_normal(f, (a + b + c) / 3.0));
    }
    if (facing < 0)
      for (auto& t : faceted.facets) std::swap(t[1], t[2]);
    std::vector<BoundaryRun> boundary;
    for (const vt::ALoop& l : t_.face(f).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        BoundaryRun run{t_.edge(oe.edge).polyline, edge_points(oe.edge)};
        if (oe.sense == kernel::Sense::Reversed)
          std::reverse(run.polyline.begin(), run.polyline.end()), std::reverse(run.nodes.begin(), run.nodes.end());
        boundary.push_back(std::move(run));
      }
    auto m = facet_triangles(faceted, boundary, a_.size, 100 * tol_);
    if (!m) throw refuse(m.error().message);
    std::vector<std::uint32_t> id;
    for (const Vec3& p : m.value().points) id.push_back(nodes_.at(p));
    std::vector<std::array<std::uint32_t, 3>> tris;
    for (const auto& t : m.value().triangles) tris.push_back({id[t[0]], id[t[1]], id[t[2]]});
    return tris;
  }

  /// Registry ids to the numbering's: frozen nodes keep theirs, new ones count from
  /// first_node; elements from first_element. The nodes are those the elements use.
  void renumber(CellMeshes& out) const {
    const std::size_t f = numbering_.frozen.size();
    std::vector<std::uint32_t> id(nodes_.points().size() + 1, 0);
    for (std::uint32_t r = 1; r < id.size(); ++r)
      id[r] = r <= f ? numbering_.frozen[r - 1].id : numbering_.first_node + static_cast<std::uint32_t>(r - f - 1);
    std::vector<char> used(id.size(), 0);
    for (Element& e : out.volume.elements) {
      e.id += numbering_.first_element - 1;
      for (std::uint32_t& n : e.nodes) used[n] = 1, n = id[n];
    }
    for (auto& [face, quads] : out.faces)
      for (auto& q : quads)
        for (std::uint32_t& n : q) used[n] = 1, n = id[n];
    out.volume.nodes.reserve(nodes_.points().size());
    for (std::uint32_t r = 1; r < id.size(); ++r)  // registry order: frozen ids, then ascending new ones
      if (used[r] || r > f) out.volume.nodes.push_back({id[r], r <= f ? numbering_.frozen[r - 1].point : nodes_.points()[r - 1]});
  }

  const vt::AnalysisTopology& t_;
  const vt::Translator& tr_;
  const vt::MeshAttributes& a_;
  NodeRegistry nodes_;
  double tol_;
  const MeshNumbering& numbering_;
  const MeshSelection& selection_;
  std::vector<const vt::SweepAttributes*> chosen_;  // the sweeps of the selected cells
  std::vector<vt::ABodyId> chosen_residual_;        // the selected residual cells, in the order of a_.residual
  std::set<vt::AFaceId> frozen_faces_;
  std::map<vt::AEdgeId, std::vector<Vec3>> frozen_edges_;  // the frozen nodes on a frozen face's edge
  std::map<vt::AFaceId, FaceMesh> faces_;
  std::map<vt::AFaceId, std::vector<std::array<std::uint32_t, 3>>> triangles_;  // faces of residual cells only
  std::map<vt::AEdgeId, std::vector<double>> climbing_;
  std::set<vt::ABodyId> translated_;  // cells whose target is their source moved (a copy)
  std::map<vt::ABodyId, std::map<std::uint32_t, std::uint32_t>> images_;  // tapered: source node -> target node
};

}  // namespace

std::vector<double> layer_heights(const vt::MeshAttributes& a, const vt::SweepAttributes& s) {
  std::vector<double> h;
  for (const vt::Band& b : a.bands)
    if (b.cell == s.cell)
      for (int k = h.empty() ? 0 : 1; k <= b.layers; ++k) h.push_back(b.from + (b.to - b.from) * k / b.layers);
  if (!h.empty()) h.front() = 0, h.back() = s.length;
  return h;
}

double sweep_height(const vt::AnalysisTopology& t, const vt::SweepAttributes& s, kernel::Vec3 p) {
  return kernel::dot(p - t.vertex(t.edge(t.face(s.source).loops[0].edges[0].edge).start).point, s.direction);
}

Expected<CellMeshes> mesh_cells(const vt::AnalysisTopology& t, const vt::Translator& tr, const vt::MeshAttributes& a,
                                const MeshNumbering& numbering, const MeshSelection& selection) {
  std::vector<Vec3> pts;
  for (vt::AVertexId v : t.vertices()) pts.push_back(t.vertex(v).point);
  // The vertices' extent; a part with none apart (a ball: one face, no edge) takes the model's.
  double size = kernel::diagonal(pts);
  if (!(size > 0)) {
    const auto [lo, hi] = tr.design().bounding_box();
    size = kernel::distance(lo, hi);
  }
  return Mesher(t, tr, a, 1e-9 * std::max(size, 1e-300), numbering, selection).run();
}

}  // namespace vtm::hexmesh
