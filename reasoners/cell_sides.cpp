// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/cell_sides.h"

#include <map>
#include <set>
#include <variant>

namespace vtm::reasoners {
namespace {

using kernel::Vec3;

/// Whether p lies strictly inside the prism of plan s: above its source by more than tol and
/// below its target, and inside its source face once moved down onto it.
bool in_prism(const vt::AnalysisTopology& t, const vt::Translator& tr, const SweepPlan& s, Vec3 p, double tol) {
  const Vec3 origin = tr.point(t.edge(t.face(s.source).loops[0].edges[0].edge).start);
  const double h = kernel::dot(p - origin, s.direction);
  if (h <= tol || h >= s.length - tol) return false;
  return tr.face_contains(s.source, p - h * s.direction);
}

}  // namespace

std::vector<OneSidedFace> one_sided_faces(const vt::AnalysisTopology& t, const vt::Translator& tr,
                                          const std::vector<SweepPlan>& sweeps, double tol) {
  std::map<vt::ABodyId, const SweepPlan*> plan_of;
  for (const SweepPlan& s : sweeps) plan_of[s.cell] = &s;
  std::set<vt::AFaceId> faces;
  for (const SweepPlan& s : sweeps)
    for (const vt::AOrientedFace& of : t.body(s.cell).faces) faces.insert(of.face);
  std::vector<OneSidedFace> out;
  for (vt::AFaceId f : faces) {
    const vt::AFace& face = t.face(f);
    if (!std::holds_alternative<kernel::Plane>(face.surface)) continue;
    const auto a = plan_of.find(face.cells[0]), b = plan_of.find(face.cells[1]);
    if (a == plan_of.end() || b == plan_of.end() || a->first == b->first) continue;
    const Vec3 c = tr.face_centroid(f);
    if (!tr.face_contains(f, c)) continue;
    const Vec3 n = tr.face_normal(f, c);  // out of cells[0], into cells[1]
    const double step = 10 * tol;
    if (!in_prism(t, tr, *a->second, c - step * n, tol) || !in_prism(t, tr, *b->second, c + step * n, tol))
      out.push_back({f, a->first, b->first});
  }
  return out;
}

}  // namespace vtm::reasoners
