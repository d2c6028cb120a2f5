// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/sweepable.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "reasoners/sheet_geometry.h"
#include "vt/translator.h"

namespace vtm::reasoners {
namespace {

using kernel::Vec3;

constexpr double kParallel = 1e-9;

std::optional<SweepPlan> try_source(const vt::AnalysisTopology& t, const vt::Translator& tr, vt::ABodyId cell,
                                    vt::AFaceId source, double tol) {
  const auto* ps = std::get_if<kernel::Plane>(&t.face(source).surface);
  if (!ps) return std::nullopt;
  const Vec3 ns = outward_normal(t, tr, source, cell, ps->origin);  // as the cell sees it: an interface
  std::optional<SweepPlan> best;
  for (const vt::AOrientedFace& of : t.body(cell).faces) {
    const auto* pt = std::get_if<kernel::Plane>(&t.face(of.face).surface);
    if (of.face == source || !pt) continue;
    const Vec3 nt = outward_normal(t, tr, of.face, cell, pt->origin);  // face's normal is its first cell's
    const double d = kernel::dot(ns, ps->origin - pt->origin);
    if (kernel::dot(ns, nt) > -1 + kParallel || d <= tol) continue;
    SweepPlan plan{cell, source, of.face, {}, -ns, d, "sweepable"};
    for (const vt::AOrientedFace& w : t.body(cell).faces)
      if (w.face != source && w.face != of.face) plan.walls.push_back(w.face);
    // A translation moves the source onto a target of its area; a tapered sweep need not.
    if (!is_tapered(t, plan) && std::abs(tr.face_area(source) - tr.face_area(of.face)) > 1e-6 * tr.face_area(source))
      continue;
    // Prefer source and target on the model's boundary: an interface face is a mapped wall of
    // its neighbour, and a swept source need not be mappable.
    auto boundary = [&](const SweepPlan& q) { return !t.face(q.source).cells[1].valid() && !t.face(q.target).cells[1].valid(); };
    if (walls_contain(t, plan) &&
        (!best || std::pair(!boundary(plan), plan.length) < std::pair(!boundary(*best), best->length)))
      best = plan;
  }
  return best;
}

}  // namespace

bool tapers_along(const kernel::Surface& s, Vec3 d) {
  if (const auto* p = std::get_if<kernel::Plane>(&s)) {
    const double c = std::abs(kernel::dot(p->normal, d));
    return c >= 1e-7 && c <= std::sin(kMaxTaperRadians);
  }
  if (const auto* c = std::get_if<kernel::Cone>(&s))
    return kernel::norm(kernel::cross(c->axis, d)) < 1e-7 && c->half_angle > 0 && c->half_angle <= kMaxTaperRadians;
  return false;
}

namespace {

/// Whether the mesher can map wall w along the sweep (hexmesh/cell_mesher.h): one loop that
/// runs bottom, climbing, top, climbing (each run one or more edges; a level edge lies at the
/// wall's lowest or highest height), or two rings, one at each height (a hole's side).
bool four_sided_along(const vt::AnalysisTopology& t, vt::AFaceId w, const SweepPlan& plan) {
  const kernel::Vec3 origin = t.vertex(t.edge(t.face(plan.source).loops[0].edges[0].edge).start).point;
  auto h = [&](vt::AVertexId v) { return kernel::dot(t.vertex(v).point - origin, plan.direction); };
  const double tol = 1e-7 * std::max(plan.length, 1e-300);
  double lo = 1e300, hi = -1e300;
  for (const vt::ALoop& l : t.face(w).loops)
    for (const auto& oe : l.edges)
      for (vt::AVertexId v : {t.edge(oe.edge).start, t.edge(oe.edge).end}) lo = std::min(lo, h(v)), hi = std::max(hi, h(v));
  if (!(hi - lo > tol)) return false;
  // Every wall of a tapered sweep runs from the source to the target: the layers between take
  // their nodes from the blend of the two ends (hexmesh/sweep.h), which meets the walls' rows,
  // and the walls carry the source's boundary nodes onto the target's.
  if (is_tapered(t, plan) && (std::abs(lo) > tol || std::abs(hi - plan.length) > tol)) return false;
  // -1 bottom, +1 top, 0 climbing, 2 level in between (not mappable)
  auto level = [&](const vt::AOrientedEdge& oe) {
    const double a = h(t.edge(oe.edge).start), b = h(t.edge(oe.edge).end);
    if (std::abs(a - b) > tol) return 0;
    return std::abs(a - lo) <= tol ? -1 : std::abs(a - hi) <= tol ? +1 : 2;
  };
  const auto& loops = t.face(w).loops;
  if (loops.size() == 2) {  // a ring at each end
    int ends = 0;
    for (const vt::ALoop& l : loops) {
      const int first = level(l.edges.front());
      if (first == 0 || first == 2) return false;
      for (const auto& oe : l.edges)
        if (level(oe) != first) return false;
      ends += first;
    }
    return ends == 0;
  }
  if (loops.size() != 1) return false;
  std::vector<int> runs;  // the levels of the loop's runs, cyclically
  for (const auto& oe : loops[0].edges) {
    const int lv = level(oe);
    if (lv == 2) return false;
    if (runs.empty() || runs.back() != lv) runs.push_back(lv);
  }
  if (runs.size() > 1 && runs.front() == runs.back()) runs.pop_back();
  if (runs.size() != 4) return false;
  const auto b = std::find(runs.begin(), runs.end(), -1);
  if (b == runs.end()) return false;
  std::rotate(runs.begin(), b, runs.end());
  return runs == std::vector<int>{-1, 0, 1, 0};
}

}  // namespace

bool walls_contain(const vt::AnalysisTopology& t, const SweepPlan& plan) {
  for (vt::AFaceId w : plan.walls)
    if (!(contains_direction(t.face(w).surface, plan.direction) || tapers_along(t.face(w).surface, plan.direction)) ||
        !four_sided_along(t, w, plan))
      return false;
  return true;
}

void run_sweepable(const kernel::Model& design, const vt::AnalysisTopology& t, Decomposition& out) {
  const double tol = model_tolerance(design);
  std::set<vt::ABodyId> claimed;
  for (const SweepPlan& s : out.sweeps) claimed.insert(s.cell);
  const vt::Translator tr(design, t);
  for (vt::ABodyId cell : t.bodies()) {
    if (claimed.count(cell)) continue;
    std::optional<SweepPlan> best;
    for (const vt::AOrientedFace& of : t.body(cell).faces)
      if (auto plan = try_source(t, tr, cell, of.face, tol)) {
        const bool b = !t.face(plan->source).cells[1].valid() && !t.face(plan->target).cells[1].valid();
        const bool best_b = best && !t.face(best->source).cells[1].valid() && !t.face(best->target).cells[1].valid();
        if (!best || (b && !best_b)) best = plan;
      }
    if (best) out.sweeps.push_back(*best);
  }
}

std::optional<SweepPlan> refresh_plan(const vt::AnalysisTopology& t, SweepPlan plan) {
  std::vector<vt::AFaceId> sources, targets, walls;
  for (const vt::AOrientedFace& of : t.body(plan.cell).faces) {
    const auto* p = std::get_if<kernel::Plane>(&t.face(of.face).surface);
    // Outward normal of the face as seen from this cell.
    const double s = p ? kernel::dot(p->normal, plan.direction) *
                             ((t.face(of.face).sense == kernel::Sense::Forward) == (of.sense == kernel::Sense::Forward) ? 1 : -1)
                       : 0;
    if (s < -1 + 1e-9) sources.push_back(of.face);
    else if (s > 1 - 1e-9) targets.push_back(of.face);
    else walls.push_back(of.face);
  }
  if (sources.size() != 1 || targets.size() != 1) return std::nullopt;
  plan.source = sources[0];
  plan.target = targets[0];
  plan.walls = walls;
  // A wall split by a later cut may no longer map along the sweep (a vertex in its middle).
  if (!walls_contain(t, plan)) return std::nullopt;
  return plan;
}

}  // namespace vtm::reasoners
