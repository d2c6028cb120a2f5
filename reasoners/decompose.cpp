// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/decompose.h"

#include <algorithm>
#include <optional>
#include <set>

#include "kernel/error.h"
#include "reasoners/cell_sides.h"
#include "reasoners/layers.h"
#include "reasoners/plan_check.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/sweepable.h"

namespace vtm::reasoners {
namespace {

/// The vertices of each sweep's source, moved along the sweep, are vertices of its target,
/// and the other way round (§3.4, §3.5: a one-to-one sweep maps the source's edges onto the
/// target's). Where one falls inside an edge of the other face, a parasite vertex splits that
/// edge (split_edge); splits are shared with every face using the edge, so this runs until
/// nothing changes. Without it a target stepped where its source is not (a floor cut beside a
/// rib's foot) would take nodes the wall between them does not have.
void match_sources_and_targets(const kernel::Model& design, vt::AnalysisTopology& t, const std::vector<SweepPlan>& sweeps) {
  const double tol = model_tolerance(design);
  auto vertices_of = [&](vt::AFaceId f) {
    std::vector<kernel::Vec3> out;
    for (const vt::ALoop& l : t.face(f).loops)
      for (const vt::AOrientedEdge& oe : l.edges) out.push_back(t.vertex(t.start_of(oe)).point);
    return out;
  };
  auto split_at = [&](vt::AFaceId f, kernel::Vec3 q) {
    for (const vt::ALoop& l : t.face(f).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        const vt::AEdge& e = t.edge(oe.edge);
        if (kernel::distance(t.vertex(e.start).point, q) <= tol || kernel::distance(t.vertex(e.end).point, q) <= tol)
          return false;  // a vertex is there already
      }
    for (const vt::ALoop& l : t.face(f).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        const auto& poly = t.edge(oe.edge).polyline;
        if (dist_to_polyline(q, poly) > tol) continue;
        // Inside a facet of a faceted curve too: the piece of the facet on each side counts as
        // one facet, on both ends of the sweep alike (a wall's bottom and top then have the
        // same counts); a closed loop made odd takes k = 2 (interval_facets.h).
        t.split_edge(oe.edge, q);
        return true;
      }
    return false;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (const SweepPlan& s : sweeps) {
      if (!t.body(s.cell).alive || !t.face(s.source).alive || !t.face(s.target).alive) continue;
      const kernel::Vec3 shift = s.length * s.direction;
      for (const kernel::Vec3& q : vertices_of(s.source)) changed = split_at(s.target, q + shift) || changed;
      for (const kernel::Vec3& q : vertices_of(s.target)) changed = split_at(s.source, q - shift) || changed;
    }
  }
}

/// Plans whose cells overlap (reasoners/cell_sides.h: two cells on one side of a face they
/// share, or a point inside both prisms) are dropped with a note: meshed, their hexes would
/// overlap (faces in four hexes).
void drop_inconsistent(const kernel::Model& design, const vt::AnalysisTopology& t, std::vector<SweepPlan>& plans,
                       std::vector<std::string>& notes) {
  const vt::Translator tr(design, t);
  const double tol = model_tolerance(design);
  std::set<vt::ABodyId> dropped;
  for (const OneSidedFace& o : one_sided_faces(t, tr, plans, tol)) {
    dropped.insert(o.a), dropped.insert(o.b);
    notes.push_back("cells " + std::to_string(o.a.value()) + " and " + std::to_string(o.b.value()) + " share face " +
                    std::to_string(o.face.value()) + " but do not lie on its two sides (they overlap); left residual");
  }
  for (const OverlappingCells& o : overlapping_cells(t, tr, plans, tol)) {
    dropped.insert(o.a), dropped.insert(o.b);
    notes.push_back("cells " + std::to_string(o.a.value()) + " and " + std::to_string(o.b.value()) +
                    " overlap (a point just inside face " + std::to_string(o.face.value()) + " lies in both); left residual");
  }
  for (const CoveredBoundaryFace& c : covered_boundary_faces(t, tr, plans, tol)) {
    dropped.insert(c.cell), dropped.insert(c.other);
    notes.push_back("cell " + std::to_string(c.cell.value()) + ": its boundary face " + std::to_string(c.face.value()) +
                    " reaches over cell " + std::to_string(c.other.value()) + " (a face not split where that cell stands on it); left residual");
  }
  std::erase_if(plans, [&](const SweepPlan& s) { return dropped.count(s.cell) > 0; });
}

}  // namespace

std::vector<std::string> available_reasoners() { return {"thin-sheet", "sweepable", "prism", "layers", "columns"}; }

namespace {

/// One sequence of reasoners on t, then the plans read again and the sweeps' ends matched.
Decomposition run_sequence(const kernel::Model& design, vt::AnalysisTopology& t, const std::vector<std::string>& sequence,
                           const DecomposeOptions& options) {
  Decomposition out;
  out.sequence = sequence;
  for (const std::string& r : sequence) {
    if (r == "thin-sheet") run_thin_sheet(design, t, out, options.thin_sheet);
    if (r == "sweepable") run_sweepable(design, t, out);
    if (r == "prism") run_prism(design, t, out);
    if (r == "layers") run_layers(design, t, out);
    if (r == "columns") run_layers(design, t, out, LayersOptions{true});
  }
  // Later operators may have split faces of a claimed cell (not the cell itself): read its
  // source, target and walls again from the cell's alive faces.
  std::vector<SweepPlan> fresh;
  for (const SweepPlan& s : out.sweeps) {
    if (!t.body(s.cell).alive) continue;
    if (auto r = refresh_plan(t, s)) fresh.push_back(*r);
    else
      out.notes.push_back("cell " + std::to_string(s.cell.value()) +
                          ": a later cut split its source or target, or left a wall that does not map along the sweep; left residual");
  }
  match_sources_and_targets(design, t, fresh);
  // A plan the sweep cannot mesh (reasoners/plan_check.h) leaves its cell residual.
  for (const PlanDefect& d : plan_defects(t, fresh, model_tolerance(design))) {
    out.notes.push_back("cell " + std::to_string(d.cell.value()) + ": not a sweep: " + d.reason + "; left residual");
    std::erase_if(fresh, [&](const SweepPlan& s) { return s.cell == d.cell; });
  }
  drop_inconsistent(design, t, fresh, out.notes);
  out.sweeps = std::move(fresh);
  std::sort(out.sweeps.begin(), out.sweeps.end(), [](const SweepPlan& a, const SweepPlan& b) { return a.cell < b.cell; });
  std::set<vt::ABodyId> claimed;
  for (const SweepPlan& s : out.sweeps) claimed.insert(s.cell);
  for (vt::ABodyId b : t.bodies())
    if (!claimed.count(b)) out.residual.push_back(b);
  return out;
}

}  // namespace

Decomposition decompose(const kernel::Model& design, vt::AnalysisTopology& t, const DecomposeOptions& options) {
  const auto known = available_reasoners();
  std::vector<const std::vector<std::string>*> sequences{&options.sequence};
  for (const auto& f : options.fallbacks) sequences.push_back(&f);
  for (const auto* seq : sequences)
    for (const std::string& r : *seq)
      if (std::find(known.begin(), known.end(), r) == known.end()) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        throw InputError("unknown reasoner '" + r + "' (known: " + list + ")");
      }
  const vt::AnalysisTopology start = t;
  Decomposition out = run_sequence(design, t, options.sequence, options);
  // Cells left residual: each fallback from the start, kept if it leaves fewer.
  for (const auto& fallback : options.fallbacks) {
    if (out.residual.empty()) break;
    if (fallback.empty() || fallback == options.sequence) continue;
    vt::AnalysisTopology again = start;
    Decomposition other = run_sequence(design, again, fallback, options);
    if (other.residual.size() >= out.residual.size()) continue;
    t = std::move(again);
    out = std::move(other);
  }
  return out;
}

}  // namespace vtm::reasoners
