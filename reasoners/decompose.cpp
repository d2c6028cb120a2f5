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

std::vector<kernel::Vec3> vertices_of(const vt::AnalysisTopology& t, vt::AFaceId f) {
  std::vector<kernel::Vec3> out;
  for (const vt::ALoop& l : t.face(f).loops)
    for (const vt::AOrientedEdge& oe : l.edges) out.push_back(t.vertex(t.start_of(oe)).point);
  return out;
}

/// The edge of face f that a vertex must split at q for f to have a vertex there: none when
/// one is there already (within tol) or q lies on no edge of f.
std::optional<vt::AEdgeId> edge_to_split(const vt::AnalysisTopology& t, vt::AFaceId f, kernel::Vec3 q, double tol) {
  for (const vt::ALoop& l : t.face(f).loops)
    for (const vt::AOrientedEdge& oe : l.edges) {
      const vt::AEdge& e = t.edge(oe.edge);
      if (kernel::distance(t.vertex(e.start).point, q) <= tol || kernel::distance(t.vertex(e.end).point, q) <= tol)
        return std::nullopt;  // a vertex is there already
    }
  for (const vt::ALoop& l : t.face(f).loops)
    for (const vt::AOrientedEdge& oe : l.edges)
      if (dist_to_polyline(q, t.edge(oe.edge).polyline) <= tol) return oe.edge;
  return std::nullopt;
}

/// The vertices of each sweep's source, moved along the sweep, are vertices of its target,
/// and the other way round (§3.4, §3.5: a one-to-one sweep maps the source's edges onto the
/// target's). Where one falls inside an edge of the other face, a parasite vertex splits that
/// edge (split_edge); splits are shared with every face using the edge, so this runs until
/// nothing changes. Without it a target stepped where its source is not (a floor cut beside a
/// rib's foot) would take nodes the wall between them does not have.
void match_sources_and_targets(const kernel::Model& design, vt::AnalysisTopology& t, const std::vector<SweepPlan>& sweeps) {
  const double tol = model_tolerance(design);
  // Inside a facet of a faceted curve too: the piece of the facet on each side counts as one
  // facet, on both ends of the sweep alike (a wall's bottom and top then have the same
  // counts); a closed loop made odd takes k = 2 (interval_facets.h).
  auto split_at = [&](vt::AFaceId f, kernel::Vec3 q) {
    const auto e = edge_to_split(t, f, q, tol);
    if (e) t.split_edge(*e, q);
    return e.has_value();
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (const SweepPlan& s : sweeps) {
      if (!t.body(s.cell).alive || !t.face(s.source).alive || !t.face(s.target).alive) continue;
      const kernel::Vec3 shift = s.length * s.direction;
      for (const kernel::Vec3& q : vertices_of(t, s.source)) changed = split_at(s.target, q + shift) || changed;
      for (const kernel::Vec3& q : vertices_of(t, s.target)) changed = split_at(s.source, q - shift) || changed;
    }
  }
}

/// Whether s's source and target match (match_sources_and_targets would split nothing).
bool ends_match(const vt::AnalysisTopology& t, const SweepPlan& s, double tol) {
  const kernel::Vec3 shift = s.length * s.direction;
  for (const kernel::Vec3& q : vertices_of(t, s.source))
    if (edge_to_split(t, s.target, q + shift, tol)) return false;
  for (const kernel::Vec3& q : vertices_of(t, s.target))
    if (edge_to_split(t, s.source, q - shift, tol)) return false;
  return true;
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

namespace vtm::reasoners {

namespace {

/// Whether any point of cell b (its faces' edges, their polylines, and its faces' surfaces)
/// lies elsewhere in t than in `before` (beyond tol).
bool cell_moved(const vt::AnalysisTopology& before, const vt::AnalysisTopology& t, vt::ABodyId b, double tol) {
  for (const vt::AOrientedFace& of : t.body(b).faces) {
    if (!kernel::same_surface(t.face(of.face).surface, before.face(of.face).surface, 1e-9, tol)) return true;
    for (const vt::ALoop& l : t.face(of.face).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        const auto& now = t.edge(oe.edge).polyline;
        const auto& was = before.edge(oe.edge).polyline;
        if (now.size() != was.size()) return true;
        for (std::size_t i = 0; i < now.size(); ++i)
          if (kernel::distance(now[i], was[i]) > tol) return true;
      }
  }
  return false;
}

}  // namespace

Expected<Decomposition> continue_decomposition(const kernel::Model& design, const vt::AnalysisTopology& before,
                                               const vt::AnalysisTopology& t, const std::vector<SweepPlan>& stored,
                                               const std::vector<std::string>& sequence) {
  const double tol = model_tolerance(design);
  auto refused = [](vt::ABodyId cell, const std::string& why) {
    return Diagnostic{"not_carried", "cell " + std::to_string(cell.value()) + ": " + why, {}};
  };
  Decomposition out;
  out.sequence = sequence;
  std::vector<SweepPlan> moved;  // checked again: a cell none of whose points moved passed when it was made
  std::set<vt::ABodyId> near;    // the moved cells and the cells across their faces
  for (const SweepPlan& s : stored) {
    if (!t.body(s.cell).alive) return refused(s.cell, "the stored cell is not a cell of the variant");
    std::optional<SweepPlan> plan = refresh_plan(t, s);
    if (!plan) return refused(s.cell, "its source, target or walls no longer make a sweep");
    // The sweep's length on the variant: from the source's plane to the target's along the
    // stored direction (plan_defect checks that both lie in those planes).
    const kernel::Vec3 from = vertices_of(t, plan->source).front(), to = vertices_of(t, plan->target).front();
    plan->length = kernel::dot(to - from, plan->direction);
    if (!(plan->length > tol)) return refused(s.cell, "its target no longer lies beyond its source along the sweep");
    if (cell_moved(before, t, s.cell, tol)) {
      if (!ends_match(t, *plan, tol))
        return refused(s.cell, "a vertex of its source, moved along the sweep, falls inside an edge of its target");
      if (auto d = plan_defect(t, *plan, tol)) return refused(s.cell, "not a sweep: " + d->reason);
      moved.push_back(*plan);
      for (const vt::AOrientedFace& of : t.body(s.cell).faces)
        for (vt::ABodyId c : t.face(of.face).cells)
          if (c.valid()) near.insert(c);
    }
    out.sweeps.push_back(std::move(*plan));
  }
  std::sort(out.sweeps.begin(), out.sweeps.end(), [](const SweepPlan& a, const SweepPlan& b) { return a.cell < b.cell; });
  std::set<vt::ABodyId> claimed;
  for (const SweepPlan& s : out.sweeps) claimed.insert(s.cell);
  for (vt::ABodyId b : t.bodies())
    if (!claimed.count(b)) return refused(b, "a cell of the carried decomposition has no stored strategy");
  std::vector<SweepPlan> around;
  for (const SweepPlan& s : out.sweeps)
    if (near.count(s.cell)) around.push_back(s);
  std::vector<std::string> notes;
  drop_inconsistent(design, t, around, notes);
  if (!notes.empty()) return Diagnostic{"not_carried", notes.front(), {}};
  return out;
}

}  // namespace vtm::reasoners
