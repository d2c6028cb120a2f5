// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/long_slender.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "reasoners/layers.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/sweepable.h"

namespace vtm::reasoners {
namespace {

using kernel::Vec3;
using vt::ABodyId;
using vt::AFaceId;

/// A slender run of a cell along a: the gap [g0, g1] no end reaches, and whether an end
/// below (above) it needs a cap (it is not one plane normal to a).
struct SlenderRun {
  Vec3 axis;
  double g0 = 0, g1 = 0, width = 0;
  bool cap0 = false, cap1 = false;
};

/// Step 1: the directions of the cell's cylinder faces, each once (largest component
/// positive), in the order of the faces.
std::vector<Vec3> cylinder_axes(const vt::AnalysisTopology& t, ABodyId cell) {
  std::vector<Vec3> out;
  for (const vt::AOrientedFace& of : t.body(cell).faces) {
    const auto* c = std::get_if<kernel::Cylinder>(&t.face(of.face).surface);
    if (!c) continue;
    const Vec3 a = canonical_direction(kernel::normalized(c->axis));
    if (std::none_of(out.begin(), out.end(), [&](Vec3 b) { return kernel::norm(kernel::cross(a, b)) < 1e-9; })) out.push_back(a);
  }
  return out;
}

/// Step 2 along a: nullopt unless the longest gap between the ends is slender and an end
/// beside it needs a cap.
std::optional<SlenderRun> slender_run(const vt::AnalysisTopology& t, ABodyId cell, Vec3 a, double tol) {
  std::vector<std::pair<double, double>> ends;  // extents along a
  std::vector<Vec3> wall_points;
  for (const vt::AOrientedFace& of : t.body(cell).faces) {
    if (contains_direction(t.face(of.face).surface, a)) {
      for (const vt::ALoop& l : t.face(of.face).loops)
        for (const vt::AOrientedEdge& oe : l.edges)
          for (const Vec3& p : t.edge(oe.edge).polyline) wall_points.push_back(p);
    } else {
      ends.push_back(extent_along(t, of.face, a));
    }
  }
  if (ends.size() < 2 || wall_points.empty()) return std::nullopt;
  // The width: the walls' extent across a, in a frame of the plane normal to a.
  const Frame fr = frame_of(wall_points.front(), a);
  double ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300;
  for (const Vec3& p : wall_points) {
    const Vec3 d = p - fr.o;
    ulo = std::min(ulo, kernel::dot(d, fr.u)), uhi = std::max(uhi, kernel::dot(d, fr.u));
    vlo = std::min(vlo, kernel::dot(d, fr.v)), vhi = std::max(vhi, kernel::dot(d, fr.v));
  }
  const double wide = std::max(uhi - ulo, vhi - vlo);
  if (!(wide > tol)) return std::nullopt;
  // The ends' extents merged; the longest gap between two of them.
  std::sort(ends.begin(), ends.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& e : ends)
    if (!merged.empty() && e.first <= merged.back().second + tol) merged.back().second = std::max(merged.back().second, e.second);
    else merged.push_back(e);
  std::optional<SlenderRun> best;
  for (std::size_t k = 0; k + 1 < merged.size(); ++k) {
    const double g0 = merged[k].second, g1 = merged[k + 1].first;
    if (best && g1 - g0 <= best->g1 - best->g0) continue;
    best = SlenderRun{a, g0, g1, wide, merged[k].second - merged[k].first > tol, merged[k + 1].second - merged[k + 1].first > tol};
  }
  if (!best || best->g1 - best->g0 < kMinSlenderness * wide || (!best->cap0 && !best->cap1)) return std::nullopt;
  return best;
}

/// The alive cell made since `before` (a body id) whose extent along a holds height h
/// strictly inside.
ABodyId piece_holding(const vt::AnalysisTopology& t, std::size_t before, Vec3 a, double h, double tol) {
  for (std::size_t b = before; b < t.body_count(); ++b) {
    const ABodyId c(static_cast<std::uint32_t>(b));
    if (!t.body(c).alive) continue;
    const auto [lo, hi] = cell_extent_along(t, c, a);
    if (lo < h - tol && hi > h + tol) return c;
  }
  return {};
}

}  // namespace

void run_long_slender(const kernel::Model& design, vt::AnalysisTopology& t, Decomposition& out) {
  const double tol = model_tolerance(design);
  std::set<ABodyId> tried;
  // Each round cuts one cell (its pieces are new cells, tried in a later round); bounded by
  // the cells there are.
  for (bool cut = true; cut;) {
    cut = false;
    std::set<ABodyId> claimed;
    for (const SweepPlan& s : out.sweeps) claimed.insert(s.cell);
    for (ABodyId cell : t.bodies()) {
      if (!t.body(cell).alive || claimed.count(cell) || !tried.insert(cell).second) continue;
      for (const Vec3& a : cylinder_axes(t, cell)) {
        const auto run = slender_run(t, cell, a, tol);
        if (!run) continue;
        const double off = std::min(kCapOffset * run->width, 0.25 * (run->g1 - run->g0));
        const vt::AnalysisTopology backup = t;
        try {
          ABodyId middle = cell;
          if (run->cap1) {
            const std::size_t before = t.body_count();
            cut_at_level(t, design, middle, a, run->g1 - off, tol);
            middle = piece_holding(t, before, a, 0.5 * (run->g0 + run->g1), tol);
            if (!middle.valid()) throw Refusal("no piece holds the run after the cap at " + std::to_string(run->g1 - off));
          }
          if (run->cap0) cut_at_level(t, design, middle, a, run->g0 + off, tol);
          cut = true;
          break;
        } catch (const Refusal& e) {
          t = backup;
          out.notes.push_back("long-slender: cell " + std::to_string(cell.value()) + ": " + e.what() + "; left as it was");
        }
      }
      if (cut) break;
    }
  }
  run_sweepable(design, t, out);
}

}  // namespace vtm::reasoners
