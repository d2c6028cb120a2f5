// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/recipe.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "reasoners/interval_facets.h"
#include "reasoners/recipe_fixed.h"
#include "reasoners/sheet_geometry.h"
#include "vt/translator.h"

namespace vtm::reasoners {
namespace {

using kernel::Vec3;

class Builder {
 public:
  Builder(const kernel::Model& design, const vt::AnalysisTopology& t, const Decomposition& d, const RecipeOptions& o,
          bool map_four_sided)
      : t_(t), tr_(design, t), d_(d), opt_(o), map_four_sided_(map_four_sided) {
    const auto [lo, hi] = design.bounding_box();
    diag_ = kernel::norm(hi - lo);
    size_ = o.size > 0 ? o.size : diag_ / 40;
    tol_ = 1e-6 * diag_;
    for (const SweepPlan& s : d.sweeps) {
      walls_of_.insert(s.walls.begin(), s.walls.end());
    }
  }

  Expected<Recipe> run() {
    if (auto conflict = unswept_fixed_cells()) return *conflict;
    plan_levels();
    if (!band_conflicts_.empty()) return fixed_conflict_diagnostic(band_conflict_text_, band_conflicts_);
    for (const SweepPlan& s : d_.sweeps) add_cell(s);
    tie_shared_bands();
    for (const SweepPlan& s : d_.sweeps) add_paving(s);
    add_residual_edges();
    fix_facets();
    if (unmappable_) return Diagnostic{"unmappable", *unmappable_, {}};
    Recipe r;
    r.size = size_;
    auto solved = solve_intervals(p_, opt_.intervals);
    if (!solved) return fixed_.name_conflict(solved.error());
    r.solution = std::move(solved).value();
    r.edge_divisions.assign(t_.edge_count(), 0);
    for (const auto& [e, var] : edge_var_) r.edge_divisions[e.value()] = r.solution.divisions[static_cast<std::size_t>(var)];
    for (const auto& [key, var] : band_var_)
      r.bands.push_back({key.first, key.second.first, key.second.second, r.solution.divisions[static_cast<std::size_t>(var)]});
    r.paved.assign(paved_.begin(), paved_.end());
    r.slit_walls.assign(slit_walls_.begin(), slit_walls_.end());
    r.problem = p_;
    return r;
  }

 private:
  int edge_var(vt::AEdgeId e) {
    if (auto it = edge_var_.find(e); it != edge_var_.end()) return it->second;
    const double len = tr_.edge_length(e);
    IntervalVariable v{edge_entity(e), len, std::max(len / size_, 1e-3), {}, 1, 1 << 20};
    if (const auto it = opt_.fixed_divisions.find(e); it != opt_.fixed_divisions.end()) freeze(v, it->second, v.name);
    // A curved edge is the polygon OpenSCAD made of it: divided at its corners, the mesh's
    // boundary is the model's boundary exactly (no chord cutting across facets). Fixed to k x
    // its facets once the problem is built (fix_facets).
    if (const int segments = polygon_corners(e); segments > 1) facets_[static_cast<int>(p_.vars.size())] = segments;
    p_.vars.push_back(v);
    return edge_var_[e] = static_cast<int>(p_.vars.size() - 1);
  }

  /// The edges of residual cells (§3.5): each divided near its length over the size. The
  /// faces they share with swept cells are constrained as those cells' faces; the others are
  /// triangulated, which takes any division.
  void add_residual_edges() {
    for (vt::ABodyId c : d_.residual)
      for (const vt::AOrientedFace& of : t_.body(c).faces)
        for (const vt::ALoop& l : t_.face(of.face).loops)
          for (const vt::AOrientedEdge& oe : l.edges) edge_var(oe.edge);
  }

  /// Segments between the polyline's corners (points where it turns), 1 for a straight edge.
  int polygon_corners(vt::AEdgeId e) const { return static_cast<int>(kernel::polyline_corners(t_.edge(e).polyline).size()) + 1; }

  /// A point of the source's plane: height 0.
  Vec3 source_point(const SweepPlan& s) const { return tr_.point(t_.edge(t_.face(s.source).loops[0].edges[0].edge).start); }

  double height(const SweepPlan& s, Vec3 p) const {
    return kernel::dot(p - source_point(s), s.direction);
  }

  /// The band heights of a cell: planned by plan_levels().
  const std::vector<double>& levels(const SweepPlan& s) const { return levels_.at(s.cell); }

  /// A cell's heights measured along one axis shared by every cell swept parallel to it:
  /// position = base + sign * height.
  struct Axis {
    Vec3 canonical;   // the direction with its first non-zero coordinate positive
    double base = 0;  // position of the source plane
    double sign = 1;  // +1: the cell's direction is canonical
  };
  Axis axis_of(const SweepPlan& s) const {
    Vec3 c = s.direction;
    const double first = std::abs(c.x) > 1e-9 ? c.x : std::abs(c.y) > 1e-9 ? c.y : c.z;
    if (first < 0) c = -c;
    return {c, kernel::dot(source_point(s), c),
            kernel::dot(s.direction, c) > 0 ? 1.0 : -1.0};
  }

  /// Two cells swept along one axis that share a wall, and the wall's extent along it.
  struct SharedWall {
    std::size_t a, b;  // indices into d_.sweeps
    vt::AFaceId wall;
    double lo, hi;     // positions along the axis
    bool across = false;  // not shared: both climb in `wall` of a cell swept across (add_cross_links)
  };

  /// Levels of every cell: the heights of its walls' vertices; then, where two cells swept
  /// along one axis share a wall, each takes the other's levels within that wall, until
  /// nothing changes. Both then divide the wall into the same bands, and tie_shared_bands()
  /// gives those bands the same layers, so that the sweeps' layer nodes meet on the wall
  /// (a floor cell stepped by a pocket beside a strip that is not).
  void plan_levels() {
    std::map<vt::AFaceId, std::vector<std::size_t>> cells_of_wall;
    std::vector<std::vector<double>> pos(d_.sweeps.size());  // positions along the axis
    for (std::size_t i = 0; i < d_.sweeps.size(); ++i) {
      const SweepPlan& s = d_.sweeps[i];
      const Axis ax = axis_of(s);
      for (double h : wall_levels(s)) pos[i].push_back(ax.base + ax.sign * h);
      if (const auto it = opt_.fixed_bands.find(s.cell); it != opt_.fixed_bands.end())
        for (double h : fixed_levels(it->second, tol_)) pos[i].push_back(ax.base + ax.sign * h);
      for (vt::AFaceId w : s.walls) cells_of_wall[w].push_back(i);
    }
    for (const auto& [w, cs] : cells_of_wall)
      for (std::size_t x = 0; x < cs.size(); ++x)
        for (std::size_t y = x + 1; y < cs.size(); ++y) {
          const Axis a = axis_of(d_.sweeps[cs[x]]), b = axis_of(d_.sweeps[cs[y]]);
          if (kernel::norm(a.canonical - b.canonical) > 1e-9) continue;
          double lo = 1e300, hi = -1e300;
          for (const vt::ALoop& l : t_.face(w).loops)
            for (const vt::AOrientedEdge& oe : l.edges) {
              const double q = kernel::dot(tr_.point(t_.edge(oe.edge).start), a.canonical);
              lo = std::min(lo, q), hi = std::max(hi, q);
            }
          shared_.push_back({cs[x], cs[y], w, lo, hi});
        }
    add_cross_links();
    auto take = [&](std::vector<double>& into, const std::vector<double>& from, double lo, double hi) {
      bool changed = false;
      for (double q : from) {
        if (q < lo - tol_ || q > hi + tol_) continue;
        if (std::any_of(into.begin(), into.end(), [&](double r) { return std::abs(r - q) <= tol_; })) continue;
        into.push_back(q);
        changed = true;
      }
      return changed;
    };
    for (bool changed = true; changed;) {
      changed = false;
      for (const SharedWall& sw : shared_) {
        changed = take(pos[sw.b], pos[sw.a], sw.lo, sw.hi) || changed;
        changed = take(pos[sw.a], pos[sw.b], sw.lo, sw.hi) || changed;
      }
    }
    for (std::size_t i = 0; i < d_.sweeps.size(); ++i) {
      const SweepPlan& s = d_.sweeps[i];
      const Axis ax = axis_of(s);
      std::vector<double> hs;
      for (double q : pos[i]) hs.push_back(std::clamp(ax.sign * (q - ax.base), 0.0, s.length));
      std::sort(hs.begin(), hs.end());
      std::vector<double> out;
      for (double h : hs)
        if (out.empty() || h - out.back() > tol_) out.push_back(h);
      out.front() = 0;
      out.back() = s.length;
      levels_[s.cell] = out;
      check_fixed_levels(s);
    }
  }

  /// A frozen variable (§5.1): the value of the kept mesh, its bounds widened to admit it.
  void freeze(IntervalVariable& v, int value, const std::string& entity) {
    v.fixed = value;
    v.min = std::min(v.min, value);
    v.max = std::max(v.max, value);
    fixed_.add(v.name, entity);
  }

  /// A fixed cell that is not swept here cannot keep its bands.
  std::optional<Diagnostic> unswept_fixed_cells() const {
    std::set<std::string> cells;
    for (const auto& [cell, bands] : opt_.fixed_bands)
      if (std::none_of(d_.sweeps.begin(), d_.sweeps.end(), [&](const SweepPlan& s) { return s.cell == cell; }))
        cells.insert(cell_entity(cell));
    if (cells.empty()) return std::nullopt;
    return fixed_conflict_diagnostic("cells with fixed bands that the decomposition does not sweep", cells);
  }

  /// A fixed cell's planned levels must be its fixed ones; then they are those heights exactly.
  void check_fixed_levels(const SweepPlan& s) {
    const auto it = opt_.fixed_bands.find(s.cell);
    if (it == opt_.fixed_bands.end()) return;
    const std::vector<double> fixed = fixed_levels(it->second, tol_);
    if (const auto why = level_mismatch(levels_[s.cell], fixed, tol_)) {
      band_conflicts_.insert(cell_entity(s.cell));
      band_conflict_text_ += (band_conflict_text_.empty() ? "" : "; ") + cell_entity(s.cell) + " (length " +
                             std::to_string(s.length) + "): " + *why;
      return;
    }
    levels_[s.cell] = fixed;
  }

  /// Two cells swept along one axis whose walls do not meet, but whose climbing edges lie in
  /// the walls of a third cell swept across that axis, on one line along its sweep (a strip
  /// swept past a floor cell stepped by a pocket and past a plain one): the third cell carries
  /// its source's nodes unchanged through all its layers, so both cells' layer nodes along
  /// those edges must meet. Linked as if they shared a wall over the edges' common extent.
  void add_cross_links() {
    std::map<vt::AEdgeId, std::vector<std::size_t>> climbing_in;  // edge -> cells it climbs in
    for (std::size_t i = 0; i < d_.sweeps.size(); ++i)
      for (vt::AFaceId w : d_.sweeps[i].walls)
        for (const vt::ALoop& l : t_.face(w).loops)
          for (const vt::AOrientedEdge& oe : l.edges) {
            const vt::AEdge& e = t_.edge(oe.edge);
            const SweepPlan& s = d_.sweeps[i];
            if (std::abs(height(s, tr_.point(e.start)) - height(s, tr_.point(e.end))) <= tol_) continue;
            auto& cs = climbing_in[oe.edge];
            if (std::find(cs.begin(), cs.end(), i) == cs.end()) cs.push_back(i);
          }
    struct Foot {  // a climbing edge of cell `cell` moved down onto the crossing cell's source
      std::size_t cell;
      Vec3 a, b;
      vt::AFaceId wall;
    };
    for (const SweepPlan& c : d_.sweeps) {
      std::vector<Foot> feet;
      std::set<vt::AEdgeId> seen;
      for (vt::AFaceId w : c.walls)
        for (const vt::ALoop& l : t_.face(w).loops)
          for (const vt::AOrientedEdge& oe : l.edges) {
            const vt::AEdge& e = t_.edge(oe.edge);
            const Vec3 p = tr_.point(e.start), q = tr_.point(e.end);
            const double hp = height(c, p), hq = height(c, q);
            if (std::abs(hp - hq) > tol_ || !seen.insert(oe.edge).second) continue;
            const auto it = climbing_in.find(oe.edge);
            if (it == climbing_in.end()) continue;
            for (std::size_t a : it->second)
              if (kernel::norm(axis_of(d_.sweeps[a]).canonical - axis_of(c).canonical) > 1e-9)
                feet.push_back({a, p - hp * c.direction, q - hp * c.direction, w});
          }
      for (std::size_t x = 0; x < feet.size(); ++x)
        for (std::size_t y = x + 1; y < feet.size(); ++y) link_feet(feet[x].cell, feet[y].cell, feet[x].a, feet[x].b,
                                                                     feet[y].a, feet[y].b, feet[x].wall);
    }
  }

  /// Links cells a and b (one axis) over the common extent of two collinear feet.
  void link_feet(std::size_t a, std::size_t b, Vec3 a0, Vec3 a1, Vec3 b0, Vec3 b1, vt::AFaceId wall) {
    if (a == b) return;
    const Axis ax = axis_of(d_.sweeps[a]);
    if (kernel::norm(ax.canonical - axis_of(d_.sweeps[b]).canonical) > 1e-9) return;
    auto off_line = [&](Vec3 p) {
      const Vec3 d = p - a0;
      return kernel::norm(d - kernel::dot(d, ax.canonical) * ax.canonical) > tol_;
    };
    if (off_line(a1) || off_line(b0) || off_line(b1)) return;
    const double pa = kernel::dot(a0, ax.canonical), qa = kernel::dot(a1, ax.canonical);
    const double pb = kernel::dot(b0, ax.canonical), qb = kernel::dot(b1, ax.canonical);
    const double lo = std::max(std::min(pa, qa), std::min(pb, qb)), hi = std::min(std::max(pa, qa), std::max(pb, qb));
    if (hi - lo <= tol_) return;
    for (const SharedWall& sw : shared_)
      if (((sw.a == a && sw.b == b) || (sw.a == b && sw.b == a)) && std::abs(sw.lo - lo) <= tol_ && std::abs(sw.hi - hi) <= tol_)
        return;
    shared_.push_back({a, b, wall, lo, hi, true});
  }

  /// The band of a cell between two positions along its axis, or -1.
  int band_at(const SweepPlan& s, double q0, double q1) const {
    const Axis ax = axis_of(s);
    double h0 = ax.sign * (q0 - ax.base), h1 = ax.sign * (q1 - ax.base);
    if (h0 > h1) std::swap(h0, h1);
    const double inf = std::numeric_limits<double>::infinity();
    for (auto it = band_var_.lower_bound({s.cell, {-inf, -inf}}); it != band_var_.end() && it->first.first == s.cell; ++it)
      if (std::abs(it->first.second.first - h0) <= tol_ && std::abs(it->first.second.second - h1) <= tol_) return it->second;
    return -1;
  }

  /// Bands of two cells within the wall they share: equal layers.
  void tie_shared_bands() {
    for (const SharedWall& sw : shared_) {
      const SweepPlan &a = d_.sweeps[sw.a], &b = d_.sweeps[sw.b];
      const Axis ax = axis_of(a);
      std::vector<double> qs;
      for (double h : levels(a)) {
        const double q = ax.base + ax.sign * h;
        if (q >= sw.lo - tol_ && q <= sw.hi + tol_) qs.push_back(q);
      }
      std::sort(qs.begin(), qs.end());
      for (std::size_t j = 1; j < qs.size(); ++j) {
        const int va = band_at(a, qs[j - 1], qs[j]), vb = band_at(b, qs[j - 1], qs[j]);
        if (va >= 0 && vb >= 0 && va != vb)
          p_.equalities.push_back({{va}, {vb}, "wall face " + std::to_string(sw.wall.value()) +
                                                   (sw.across ? " swept across by cells " : " shared by cells ") +
                                                   std::to_string(a.cell.value()) + " and " + std::to_string(b.cell.value()) +
                                                   ": same layers"});
      }
    }
  }

  /// Every height at which a vertex of one of the cell's walls sits.
  std::vector<double> wall_levels(const SweepPlan& s) const {
    std::vector<double> hs;
    for (vt::AFaceId w : s.walls)
      for (const vt::ALoop& l : t_.face(w).loops)
        for (const vt::AOrientedEdge& oe : l.edges) {
          hs.push_back(height(s, tr_.point(t_.edge(oe.edge).start)));
          hs.push_back(height(s, tr_.point(t_.edge(oe.edge).end)));
        }
    hs.push_back(0);
    hs.push_back(s.length);
    std::sort(hs.begin(), hs.end());
    std::vector<double> out;
    for (double h : hs)
      if (out.empty() || h - out.back() > tol_) out.push_back(h);
    return out;
  }

  /// The band variables of a cell between heights a < b.
  std::vector<int> bands_between(const SweepPlan& s, const std::vector<double>& lv, double a, double b) {
    std::vector<int> out;
    for (std::size_t j = 1; j < lv.size(); ++j)
      if (lv[j - 1] >= a - tol_ && lv[j] <= b + tol_) out.push_back(band_var_.at({s.cell, {lv[j - 1], lv[j]}}));
    return out;
  }

  void add_cell(const SweepPlan& s) {
    const auto lv = levels(s);
    const bool sheet = s.reasoner == "thin-sheet" && lv.size() == 2;
    for (std::size_t j = 1; j < lv.size(); ++j) {
      const double h = lv[j] - lv[j - 1];
      IntervalVariable v{"cell " + std::to_string(s.cell.value()) + " band " + std::to_string(j), h,
                         std::max(h / size_, 1e-3), {}, 1, 1 << 20};
      // At least that many layers, more only where a neighbour's layers force them (a sheet
      // meeting two thinner ones, stacked, along one climbing edge).
      if (sheet) v.min = std::max(opt_.min_layers, static_cast<int>(std::lround(h / size_)));
      if (const auto it = opt_.fixed_bands.find(s.cell); it != opt_.fixed_bands.end())
        freeze(v, it->second[j - 1].layers, cell_entity(s.cell));
      p_.vars.push_back(v);
      band_var_[{s.cell, {lv[j - 1], lv[j]}}] = static_cast<int>(p_.vars.size() - 1);
    }
    for (vt::AFaceId w : s.walls) add_wall(s, lv, w);
    add_twins(s);
  }

  /// Sweep constraints: each edge of the source and its image on the target (the edge the
  /// sweep moves it onto) have equal divisions, so the swept nodes land on the target's.
  void add_twins(const SweepPlan& s) {
    for (const auto& tw : tr_.translated_edges(s.source, s.target, s.length * s.direction, tol_))
      p_.equalities.push_back({{edge_var(tw.edge)}, {edge_var(tw.image)},
                               "cell " + std::to_string(s.cell.value()) + " source edge " + std::to_string(tw.edge.value()) +
                                   " = target edge " + std::to_string(tw.image.value())});
    add_level_twins(s);
  }

  /// The same for an edge of a wall across the sweep strictly between its source and its
  /// target (a wall split along the sweep where two neighbours meet it): the layer there is
  /// the source's mesh moved, so the edge's nodes are its twin's on the source moved. (Only
  /// the sums of a wall's bottom and top are tied otherwise: two pieces 2+3 below and 3+2
  /// above would leave the wall's mesh off the layer's nodes, a crack.)
  void add_level_twins(const SweepPlan& s) {
    for (vt::AFaceId w : s.walls) {
      std::vector<double> levels;
      for (const vt::ALoop& l : t_.face(w).loops)
        for (const vt::AOrientedEdge& oe : l.edges) {
          const double a = height(s, tr_.point(t_.edge(oe.edge).start)), b = height(s, tr_.point(t_.edge(oe.edge).end));
          if (std::abs(a - b) > tol_ || a <= tol_ || a >= s.length - tol_) continue;
          if (std::none_of(levels.begin(), levels.end(), [&](double h) { return std::abs(h - a) <= tol_; })) levels.push_back(a);
        }
      for (double h : levels)
        for (const auto& tw : tr_.translated_edges(s.source, w, h * s.direction, tol_))
          p_.equalities.push_back({{edge_var(tw.edge)}, {edge_var(tw.image)},
                                   "cell " + std::to_string(s.cell.value()) + " source edge " + std::to_string(tw.edge.value()) +
                                       " = edge " + std::to_string(tw.image.value()) + " across wall face " + std::to_string(w.value())});
    }
  }

  /// Whether the face is a slit: one loop of two straight edges between the same vertices.
  bool slit(vt::AFaceId w) const {
    const auto& loops = t_.face(w).loops;
    if (loops.size() != 1 || loops[0].edges.size() != 2) return false;
    const vt::AEdge &a = t_.edge(loops[0].edges[0].edge), &b = t_.edge(loops[0].edges[1].edge);
    const bool same = (a.start == b.start && a.end == b.end) || (a.start == b.end && a.end == b.start);
    return same && polygon_corners(loops[0].edges[0].edge) == 1 && polygon_corners(loops[0].edges[1].edge) == 1;
  }

  /// A slit wall (a face of zero area: two straight edges between the same two vertices,
  /// left by a split along an edge) has no layers of its own and no mesh: the meshers do not
  /// see it (Recipe::attributes; a wall mapped by TFI needs four sides). Its edges coincide,
  /// so their nodes must: equal divisions (for climbing edges, both are the bands anyway).
  void add_slit_wall(vt::AFaceId w, const std::string& who) {
    slit_walls_.insert(w);
    std::vector<vt::AEdgeId> es;
    for (const vt::ALoop& l : t_.face(w).loops)
      for (const vt::AOrientedEdge& oe : l.edges) es.push_back(oe.edge);
    for (std::size_t i = 1; i < es.size(); ++i)
      if (es[i] != es[0]) p_.equalities.push_back({{edge_var(es[0])}, {edge_var(es[i])}, who + " slit (coincident edges)"});
  }

  void add_wall(const SweepPlan& s, const std::vector<double>& lv, vt::AFaceId w) {
    const std::string who = "cell " + std::to_string(s.cell.value()) + " wall face " + std::to_string(w.value());
    double lo = 1e300, hi = -1e300;
    std::vector<std::pair<vt::AEdgeId, std::pair<double, double>>> edges;  // edge, (from, to) heights
    for (const vt::ALoop& l : t_.face(w).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        const double a = height(s, tr_.point(t_.edge(oe.edge).start)), b = height(s, tr_.point(t_.edge(oe.edge).end));
        edges.push_back({oe.edge, {std::min(a, b), std::max(a, b)}});
        lo = std::min(lo, std::min(a, b));
        hi = std::max(hi, std::max(a, b));
      }
    if (slit(w)) return add_slit_wall(w, who);
    std::vector<int> bottom, top;
    bool climbs = false;
    const bool stepped = std::any_of(edges.begin(), edges.end(), [&](const auto& es) {
      return es.second.second - es.second.first <= tol_ && es.second.first > lo + tol_ && es.second.first < hi - tol_;
    });
    // A wall split along a staircase (a horizontal edge between its lowest and highest
    // heights: a notch or a step where a neighbour's face takes over) has more than four
    // sides along the sweep: neither the mapped equality below nor the meshers' TFI hold for
    // it. Refused here with that reason instead of an integer infeasibility (bottom and top
    // of an L-shaped piece differ) or a contract error in the mesher.
    if (stepped && !unmappable_)
      unmappable_ = who + " is stepped (an edge across it at a height between its lowest and highest): not four-sided "
                          "along the sweep, it cannot be mapped";
    for (const auto& [e, span] : edges) {
      if (span.second - span.first > tol_) {  // climbs: as many divisions as bands crossed
        climbs = true;
        p_.equalities.push_back({{edge_var(e)}, bands_between(s, lv, span.first, span.second), who + " climbing edge"});
      } else if (std::abs(span.first - lo) <= tol_) {
        bottom.push_back(edge_var(e));
      } else if (std::abs(span.first - hi) <= tol_) {
        top.push_back(edge_var(e));
      }
    }
    if (!climbs) {  // a ring-to-ring wall: one variable for its layers, shared by its cells
      auto [it, fresh] = across_var_.try_emplace(w, static_cast<int>(p_.vars.size()));
      if (fresh) p_.vars.push_back({"face " + std::to_string(w.value()) + " across", hi - lo, std::max((hi - lo) / size_, 1e-3), {}, 1, 1 << 20});
      p_.equalities.push_back({{it->second}, bands_between(s, lv, lo, hi), who + " layers"});
    }
    if (!bottom.empty() && !top.empty()) p_.equalities.push_back({bottom, top, who + " bottom = top (mapped)"});
  }

  /// Sources that are no wall anywhere are paved: every loop even.
  void add_paving(const SweepPlan& s) {
    for (vt::AFaceId f : {s.source, s.target}) {
      if (walls_of_.count(s.source) || walls_of_.count(s.target) || !paved_.insert(f).second) continue;
      for (const vt::ALoop& l : t_.face(f).loops) {
        EvenSum even{{}, "face " + std::to_string(f.value()) + " paved loop"};
        for (const vt::AOrientedEdge& oe : l.edges) even.vars.push_back(edge_var(oe.edge));
        if (t_.face(f).loops.size() > 1 || !four_sides(f)) six_.insert(p_.even_sums.size());
        p_.even_sums.push_back(std::move(even));
      }
      if (!map_four_sided_) continue;
      // A source that is a four-sided patch (one loop turning at four corners) is mapped:
      // opposite sides equal, so that it gets a structured grid (the mesher then uses TFI)
      // instead of paving, which fails on small patches with uneven sides.
      if (const auto sides = four_sides(f)) {
        const std::string who = "face " + std::to_string(f.value()) + " four-sided source";
        p_.equalities.push_back({(*sides)[0], (*sides)[2], who + " (mapped)"});
        p_.equalities.push_back({(*sides)[1], (*sides)[3], who + " (mapped)"});
      }
    }
  }

  /// Faceted edges get k x their facets, one k for the edges tied by equalities, 2 where a
  /// paved loop of faceted edges only would be odd or short of 6, or where the loops and
  /// equalities contradict each other mod 2 (interval_facets.h); then
  /// the loops that need 6 nodes get their bounds (at_least_six).
  void fix_facets() {
    std::vector<int> facets(p_.vars.size(), 1);
    for (const auto& [var, n] : facets_) facets[static_cast<std::size_t>(var)] = n;
    std::vector<bool> six(p_.even_sums.size(), false);
    for (std::size_t s : six_) six[s] = true;
    fix_faceted(p_, facets, six);
    for (std::size_t s : six_) at_least_six(p_.even_sums[s].vars);
  }

  /// A loop of a paved face with holes needs >= 6 nodes (hexmesh/unstructured_quad.h: a ring
  /// of 4 is one quad, a face of its own): a small hole of four straight edges would get one
  /// division a side. So does the loop of a face that does not turn at four corners: four
  /// nodes on it are no convex quad (seed 21001007: a triangle 0.6 wide, 2 + 1 + 1). Where the goals (rounded) make fewer than 6, its free edges get lower
  /// bounds that make 6 (a loop of fixed polygonal edges only: fix_facets).
  void at_least_six(const std::vector<int>& loop) {
    int least = 0, free = 0, goal = 0;
    for (int v : loop) {
      const IntervalVariable& x = p_.vars[v];
      least += x.fixed.value_or(x.min), free += !x.fixed;
      goal += x.fixed.value_or(std::max(x.min, static_cast<int>(std::lround(x.goal))));
    }
    if (least >= 6 || goal >= 6) return;  // the goals make 6 already: no bound to move them
    for (int v : loop) {
      IntervalVariable& x = p_.vars[v];
      if (!x.fixed) x.min = std::max(x.min, x.min + (6 - least + free - 1) / free);
    }
  }

  /// The edge variables of the four sides of a face whose single loop turns (by more than
  /// 0.5 rad) at exactly four vertices, or nullopt.
  std::optional<std::array<std::vector<int>, 4>> four_sides(vt::AFaceId f) {
    const auto& loops = t_.face(f).loops;
    if (loops.size() != 1) return std::nullopt;
    const auto& es = loops[0].edges;
    auto oriented = [&](const vt::AOrientedEdge& oe) {
      auto p = t_.edge(oe.edge).polyline;
      if (oe.sense == kernel::Sense::Reversed) std::reverse(p.begin(), p.end());
      return p;
    };
    const std::size_t n = es.size();
    std::vector<std::size_t> corners;  // edge i starts at a corner
    for (std::size_t i = 0; i < n; ++i) {
      const auto prev = oriented(es[(i + n - 1) % n]), next = oriented(es[i]);
      if (prev.size() < 2 || next.size() < 2) return std::nullopt;
      const Vec3 a = kernel::normalized(prev[prev.size() - 1] - prev[prev.size() - 2]), b = kernel::normalized(next[1] - next[0]);
      if (kernel::dot(a, b) < std::cos(0.5)) corners.push_back(i);
    }
    if (corners.size() != 4) return std::nullopt;
    std::array<std::vector<int>, 4> sides;
    for (std::size_t k = 0; k < 4; ++k)
      for (std::size_t i = corners[k]; i != corners[(k + 1) % 4]; i = (i + 1) % n) sides[k].push_back(edge_var(es[i].edge));
    return sides;
  }

  const vt::AnalysisTopology& t_;
  vt::Translator tr_;
  const Decomposition& d_;
  RecipeOptions opt_;
  bool map_four_sided_ = true;
  double diag_ = 0, size_ = 0, tol_ = 0;
  IntervalProblem p_;
  std::map<vt::AEdgeId, int> edge_var_;
  std::map<int, int> facets_;  // variable -> facets of its curved edge (> 1)
  std::set<std::size_t> six_;  // even sums of loops that need >= 6 nodes
  std::map<std::pair<vt::ABodyId, std::pair<double, double>>, int> band_var_;
  std::map<vt::AFaceId, int> across_var_;
  std::map<vt::ABodyId, std::vector<double>> levels_;
  std::vector<SharedWall> shared_;
  std::set<vt::AFaceId> walls_of_, paved_, slit_walls_;
  std::optional<std::string> unmappable_;  // the first wall the meshers cannot map
  FixedEntities fixed_;                    // the frozen variables' entities (§5.1)
  std::set<std::string> band_conflicts_;   // fixed cells whose levels changed
  std::string band_conflict_text_;
};

}  // namespace

vt::MeshAttributes Recipe::attributes(const Decomposition& d) const {
  std::vector<SweepPlan> sweeps = d.sweeps;
  for (SweepPlan& s : sweeps)
    std::erase_if(s.walls, [&](vt::AFaceId w) { return std::binary_search(slit_walls.begin(), slit_walls.end(), w); });
  return {sweeps, edge_divisions, bands, paved, size, d.residual};
}

Expected<Recipe> make_recipe(const kernel::Model& design, const vt::AnalysisTopology& t, const Decomposition& d,
                             const RecipeOptions& options) {
  for (const auto& [e, n] : options.fixed_divisions)
    VTM_REQUIRE(n > 0, "make_recipe: fixed divisions of edge " + std::to_string(e.value()) + " are " + std::to_string(n));
  // Four-sided sources mapped if the problem stays feasible with them; else paved as they are.
  if (auto r = Builder(design, t, d, options, true).run()) return r;
  return Builder(design, t, d, options, false).run();
}

}  // namespace vtm::reasoners
