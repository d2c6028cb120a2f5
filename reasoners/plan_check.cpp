// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/plan_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kernel/error.h"
#include "kernel/polyline.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/sweepable.h"

namespace vtm::reasoners {
namespace {

using kernel::Vec3;

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::string face_name(const char* role, vt::AFaceId f) { return std::string(role) + " face " + std::to_string(f.value()); }

/// The polyline points of an edge and the midpoints of its segments.
std::vector<Vec3> samples(const std::vector<Vec3>& poly) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (i > 0) out.push_back(0.5 * (poly[i - 1] + poly[i]));
    out.push_back(poly[i]);
  }
  return out;
}

/// The edges of face f, each once.
std::vector<vt::AEdgeId> edges_of(const vt::AnalysisTopology& t, vt::AFaceId f) {
  std::vector<vt::AEdgeId> out;
  for (const vt::ALoop& l : t.face(f).loops)
    for (const vt::AOrientedEdge& oe : l.edges) out.push_back(oe.edge);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The distance from p to the nearest edge of `edges`.
double distance_to_edges(const vt::AnalysisTopology& t, const std::vector<vt::AEdgeId>& edges, Vec3 p) {
  double best = 1e300;
  for (vt::AEdgeId e : edges) best = std::min(best, kernel::dist_to_polyline(p, t.edge(e).polyline));
  return best;
}

class Checker {
 public:
  Checker(const vt::AnalysisTopology& t, const SweepPlan& s, double tol)
      : t_(t),
        s_(s),
        tol_(tol),
        origin_(t.vertex(t.edge(t.face(s.source).loops.at(0).edges.at(0).edge).start).point),
        tapered_(is_tapered(t, s)) {}

  std::optional<PlanDefect> run() const {
    if (auto d = flat(s_.source, "source", 0)) return d;
    if (auto d = flat(s_.target, "target", s_.length)) return d;
    if (t_.face(s_.source).loops.size() != t_.face(s_.target).loops.size())
      return defect(s_.source, "source face " + std::to_string(s_.source.value()) + " has " +
                                   std::to_string(t_.face(s_.source).loops.size()) + " loops, target face " +
                                   std::to_string(s_.target.value()) + " " + std::to_string(t_.face(s_.target).loops.size()));
    const Vec3 shift = s_.length * s_.direction;
    if (!tapered_) {
      if (auto d = covered(s_.source, "source", s_.target, "target", shift)) return d;
      if (auto d = covered(s_.target, "target", s_.source, "source", -1.0 * shift)) return d;
    }
    for (vt::AFaceId w : s_.walls)
      if (auto d = wall(w)) return d;
    if (auto d = slit(s_.source, "source")) return d;
    if (auto d = slit(s_.target, "target")) return d;
    for (vt::AFaceId w : s_.walls)
      if (auto d = slit(w, "wall")) return d;
    return std::nullopt;
  }

 private:
  double height(Vec3 p) const { return kernel::dot(p - origin_, s_.direction); }
  PlanDefect defect(vt::AFaceId f, std::string reason) const { return {s_.cell, f, std::move(reason)}; }

  /// Every point of f's edges at height h.
  std::optional<PlanDefect> flat(vt::AFaceId f, const char* role, double h) const {
    for (vt::AEdgeId e : edges_of(t_, f))
      for (const Vec3& p : t_.edge(e).polyline)
        if (std::abs(height(p) - h) > tol_)
          return defect(f, face_name(role, f) + ": edge " + std::to_string(e.value()) + " leaves the plane at height " +
                               number(h) + " (by " + number(height(p) - h) + ")");
    return std::nullopt;
  }

  /// Every sample of f's edges, moved by shift, on g's edges.
  std::optional<PlanDefect> covered(vt::AFaceId f, const char* role, vt::AFaceId g, const char* other, Vec3 shift) const {
    const auto onto = edges_of(t_, g);
    for (vt::AEdgeId e : edges_of(t_, f))
      for (const Vec3& p : samples(t_.edge(e).polyline))
        if (const double d = distance_to_edges(t_, onto, p + shift); d > tol_)
          return defect(f, face_name(role, f) + " moved along the sweep is not " + face_name(other, g) + ": edge " +
                               std::to_string(e.value()) + " lands " + number(d) + " off its boundary");
    return std::nullopt;
  }

  /// Every edge of wall w level or climbing straight along the direction; in a tapered
  /// sweep, climbing straight from its start to its end (a cone's or a slanted plane's line).
  std::optional<PlanDefect> wall(vt::AFaceId w) const {
    for (vt::AEdgeId e : edges_of(t_, w)) {
      const auto& poly = t_.edge(e).polyline;
      if (tapered_ && off_course(poly, s_.direction, tol_) == 0) continue;  // level
      const Vec3 chord = poly.back() - poly.front();
      const Vec3 course = tapered_ && kernel::norm(chord) > 0 ? chord / kernel::norm(chord) : s_.direction;
      if (const double off = off_course(poly, course, tol_); off > tol_)
        return defect(w, face_name("wall", w) + ": edge " + std::to_string(e.value()) +
                             " is neither level nor " + (tapered_ ? "straight" : "along the sweep") +
                             " (it leaves the line along it by " + number(off) + ")");
    }
    return std::nullopt;
  }

  /// No two edges of f overlap: the midpoint of every segment of an edge lies on no other
  /// edge of f (a loop that runs out along a line and back, around a piece split off the face
  /// without splitting the edges it touches). A midpoint within the tolerance of an end of
  /// the edge proves nothing: a segment shorter than twice the tolerance next to a corner (a
  /// point the booleans left on the edge, seed 101001120) has it on the edge after the corner.
  std::optional<PlanDefect> slit(vt::AFaceId f, const char* role) const {
    const auto edges = edges_of(t_, f);
    for (vt::AEdgeId e : edges) {
      const auto& poly = t_.edge(e).polyline;
      for (std::size_t i = 1; i < poly.size(); ++i) {
        const Vec3 m = 0.5 * (poly[i - 1] + poly[i]);
        if (kernel::distance(m, poly.front()) <= tol_ || kernel::distance(m, poly.back()) <= tol_) continue;
        for (vt::AEdgeId o : edges)
          if (o != e && kernel::dist_to_polyline(m, t_.edge(o).polyline) <= tol_)
            return defect(f, face_name(role, f) + ": edges " + std::to_string(e.value()) + " and " + std::to_string(o.value()) +
                                 " overlap (its loop runs along a line and back)");
      }
    }
    return std::nullopt;
  }

  const vt::AnalysisTopology& t_;
  const SweepPlan& s_;
  double tol_;
  Vec3 origin_;
  bool tapered_;  // reasoners/sweepable.h: the target is the source's image through the walls
};

}  // namespace

std::optional<PlanDefect> plan_defect(const vt::AnalysisTopology& t, const SweepPlan& s, double tol) {
  VTM_REQUIRE(tol > 0, "plan_defect: the tolerance must be positive");
  VTM_REQUIRE(t.body(s.cell).alive && t.face(s.source).alive && t.face(s.target).alive,
              "plan_defect: cell " + std::to_string(s.cell.value()) + ": its cell, source or target is not alive");
  VTM_REQUIRE(s.length > 0, "plan_defect: cell " + std::to_string(s.cell.value()) + ": the length must be positive");
  for (vt::AFaceId w : s.walls)
    VTM_REQUIRE(t.face(w).alive, "plan_defect: cell " + std::to_string(s.cell.value()) + ": wall face " +
                                     std::to_string(w.value()) + " is not alive");
  return Checker(t, s, tol).run();
}

std::vector<PlanDefect> plan_defects(const vt::AnalysisTopology& t, const std::vector<SweepPlan>& plans, double tol) {
  std::vector<PlanDefect> out;
  for (const SweepPlan& s : plans)
    if (auto d = plan_defect(t, s, tol)) out.push_back(std::move(*d));
  return out;
}

}  // namespace vtm::reasoners
