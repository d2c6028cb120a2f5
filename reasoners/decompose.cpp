// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/decompose.h"

#include <algorithm>
#include <optional>
#include <set>

#include "kernel/error.h"
#include "reasoners/sweepable.h"

namespace vtm::reasoners {
namespace {

/// The plan with its faces read from the cell: faces facing against the direction are the
/// source side, along it the target side; exactly one each, else nullopt.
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
  return plan;
}

}  // namespace

std::vector<std::string> available_reasoners() { return {"thin-sheet", "sweepable", "prism"}; }

Decomposition decompose(const kernel::Model& design, vt::AnalysisTopology& t, const DecomposeOptions& options) {
  const auto known = available_reasoners();
  for (const std::string& r : options.sequence)
    if (std::find(known.begin(), known.end(), r) == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("unknown reasoner '" + r + "' (known: " + list + ")");
    }
  Decomposition out;
  for (const std::string& r : options.sequence) {
    if (r == "thin-sheet") run_thin_sheet(design, t, out, options.thin_sheet);
    if (r == "sweepable") run_sweepable(design, t, out);
    if (r == "prism") run_prism(design, t, out);
  }
  // Later operators may have split faces of a claimed cell (not the cell itself): read its
  // source, target and walls again from the cell's alive faces.
  std::vector<SweepPlan> fresh;
  for (const SweepPlan& s : out.sweeps) {
    if (!t.body(s.cell).alive) continue;
    if (auto r = refresh_plan(t, s)) fresh.push_back(*r);
    else out.notes.push_back("cell " + std::to_string(s.cell.value()) + ": its source or target face was split; left residual");
  }
  out.sweeps = std::move(fresh);
  std::sort(out.sweeps.begin(), out.sweeps.end(), [](const SweepPlan& a, const SweepPlan& b) { return a.cell < b.cell; });
  std::set<vt::ABodyId> claimed;
  for (const SweepPlan& s : out.sweeps) claimed.insert(s.cell);
  for (vt::ABodyId b : t.bodies())
    if (!claimed.count(b)) out.residual.push_back(b);
  return out;
}

}  // namespace vtm::reasoners
