// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/cell_sides.h"

#include <algorithm>
#include <map>
#include <optional>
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

/// Points of planar face f to test (off its centroid and near each convex corner of its
/// outer loop, 100 x tol in from the corner), those that lie in the face.
std::vector<Vec3> face_samples(const vt::Translator& tr, vt::AFaceId f, double tol) {
  std::vector<Vec3> samples{tr.face_centroid(f)};
  const auto rings = tr.face_rings(f);
  if (!rings.empty())
    for (std::size_t i = 0, m = rings[0].size(); i < m; ++i) {
      const Vec3 v = rings[0][i];
      const Vec3 d = kernel::normalized(rings[0][(i + m - 1) % m] - v) + kernel::normalized(rings[0][(i + 1) % m] - v);
      if (kernel::norm(d) > 1e-9) samples.push_back(v + (100 * tol) * kernel::normalized(d));
    }
  std::erase_if(samples, [&](const Vec3& q) { return !tr.face_contains(f, q); });
  return samples;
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

std::vector<OverlappingCells> overlapping_cells(const vt::AnalysisTopology& t, const vt::Translator& tr,
                                                const std::vector<SweepPlan>& sweeps, double tol) {
  std::map<std::pair<vt::ABodyId, vt::ABodyId>, vt::AFaceId> found;
  for (const SweepPlan& s : sweeps)
    for (const vt::AOrientedFace& of : t.body(s.cell).faces) {
      if (!std::holds_alternative<kernel::Plane>(t.face(of.face).surface)) continue;
      const Vec3 c = tr.face_centroid(of.face);
      const Vec3 n = tr.face_normal(of.face, c) * (t.face(of.face).cells[0] == s.cell ? 1.0 : -1.0);  // out of s
      for (const Vec3& q : face_samples(tr, of.face, tol)) {
        const Vec3 in = q - (10 * tol) * n;
        if (!in_prism(t, tr, s, in, tol)) continue;  // a face reaching beyond its cell: see the header
        for (const SweepPlan& o : sweeps)
          if (o.cell != s.cell && in_prism(t, tr, o, in, tol))
            found.try_emplace(std::minmax(s.cell, o.cell), of.face);
      }
    }
  std::vector<OverlappingCells> out;
  for (const auto& [cells, f] : found) out.push_back({cells.first, cells.second, f});
  return out;
}

std::vector<CoveredBoundaryFace> covered_boundary_faces(const vt::AnalysisTopology& t, const vt::Translator& tr,
                                                       const std::vector<SweepPlan>& sweeps, double tol) {
  std::vector<CoveredBoundaryFace> out;
  for (const SweepPlan& s : sweeps)
    for (const vt::AOrientedFace& of : t.body(s.cell).faces) {
      const vt::AFace& face = t.face(of.face);
      if (face.cells[1].valid() || !std::holds_alternative<kernel::Plane>(face.surface)) continue;
      const Vec3 n = tr.face_normal(of.face, tr.face_centroid(of.face)) * (face.cells[0] == s.cell ? 1.0 : -1.0);
      std::optional<vt::ABodyId> found;
      for (const Vec3& q : face_samples(tr, of.face, tol)) {
        const Vec3 outside = q + (10 * tol) * n;
        for (const SweepPlan& o : sweeps)
          if (!found && o.cell != s.cell && in_prism(t, tr, o, outside, tol)) found = o.cell;
      }
      if (found) out.push_back({of.face, s.cell, *found});
    }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.face < b.face; });
  return out;
}

}  // namespace vtm::reasoners
