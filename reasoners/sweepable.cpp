// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/sweepable.h"

#include <cmath>
#include <optional>
#include <set>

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
  const Vec3 ns = tr.face_normal(source, ps->origin);
  std::optional<SweepPlan> best;
  for (const vt::AOrientedFace& of : t.body(cell).faces) {
    const auto* pt = std::get_if<kernel::Plane>(&t.face(of.face).surface);
    if (of.face == source || !pt) continue;
    const Vec3 nt = tr.face_normal(of.face, pt->origin);
    const double d = kernel::dot(ns, ps->origin - pt->origin);
    if (kernel::dot(ns, nt) > -1 + kParallel || d <= tol) continue;
    if (std::abs(tr.face_area(source) - tr.face_area(of.face)) > 1e-6 * tr.face_area(source)) continue;
    SweepPlan plan{cell, source, of.face, {}, -ns, d, "sweepable"};
    for (const vt::AOrientedFace& w : t.body(cell).faces)
      if (w.face != source && w.face != of.face) plan.walls.push_back(w.face);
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

bool contains_direction(const kernel::Surface& s, Vec3 d) {
  if (const auto* p = std::get_if<kernel::Plane>(&s)) return std::abs(kernel::dot(p->normal, d)) < 1e-7;
  if (const auto* c = std::get_if<kernel::Cylinder>(&s)) return kernel::norm(kernel::cross(c->axis, d)) < 1e-7;
  return false;
}

bool walls_contain(const vt::AnalysisTopology& t, const SweepPlan& plan) {
  for (vt::AFaceId w : plan.walls)
    if (!contains_direction(t.face(w).surface, plan.direction)) return false;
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

}  // namespace vtm::reasoners
