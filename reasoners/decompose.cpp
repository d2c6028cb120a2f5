// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/decompose.h"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>

#include "kernel/error.h"
#include "kernel/polyline.h"
#include "reasoners/cell_sides.h"
#include "reasoners/layers.h"
#include "reasoners/long_slender.h"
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

std::vector<std::string> available_reasoners() { return {"thin-sheet", "sweepable", "prism", "layers", "columns", "long-slender"}; }

namespace {

void run_reasoners(const kernel::Model& design, vt::AnalysisTopology& t, const std::vector<std::string>& sequence,
                   const DecomposeOptions& options, Decomposition& out) {
  for (const std::string& r : sequence) {
    if (r == "thin-sheet") run_thin_sheet(design, t, out, options.thin_sheet);
    if (r == "sweepable") run_sweepable(design, t, out);
    if (r == "prism") run_prism(design, t, out);
    if (r == "layers") run_layers(design, t, out);
    if (r == "columns") run_layers(design, t, out, LayersOptions{true});
    if (r == "long-slender") run_long_slender(design, t, out);
  }
}

/// The plans read again and the sweeps' ends matched, then checked (plan_check.h, overlaps),
/// and the residual cells listed. Plans of cells in `trusted` (checked when they were made,
/// and not moved since) are not checked again, but the cells beside an untrusted one are
/// checked for overlaps with it.
void settle(const kernel::Model& design, vt::AnalysisTopology& t, Decomposition& out, const std::set<vt::ABodyId>& trusted) {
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
  std::vector<SweepPlan> untrusted;
  std::set<vt::ABodyId> near;  // the untrusted cells and the cells across their faces
  for (const SweepPlan& s : fresh)
    if (!trusted.count(s.cell)) {
      untrusted.push_back(s);
      for (const vt::AOrientedFace& of : t.body(s.cell).faces)
        for (vt::ABodyId c : t.face(of.face).cells)
          if (c.valid()) near.insert(c);
    }
  for (const PlanDefect& d : plan_defects(t, untrusted, model_tolerance(design))) {
    out.notes.push_back("cell " + std::to_string(d.cell.value()) + ": not a sweep: " + d.reason + "; left residual");
    std::erase_if(fresh, [&](const SweepPlan& s) { return s.cell == d.cell; });
  }
  std::vector<SweepPlan> around;
  for (const SweepPlan& s : fresh)
    if (near.count(s.cell)) around.push_back(s);
  std::vector<SweepPlan> consistent = around;
  drop_inconsistent(design, t, consistent, out.notes);
  std::set<vt::ABodyId> dropped;
  for (const SweepPlan& s : around) dropped.insert(s.cell);
  for (const SweepPlan& s : consistent) dropped.erase(s.cell);
  std::erase_if(fresh, [&](const SweepPlan& s) { return dropped.count(s.cell) > 0; });
  out.sweeps = std::move(fresh);
  std::sort(out.sweeps.begin(), out.sweeps.end(), [](const SweepPlan& a, const SweepPlan& b) { return a.cell < b.cell; });
  std::set<vt::ABodyId> claimed;
  for (const SweepPlan& s : out.sweeps) claimed.insert(s.cell);
  out.residual.clear();
  for (vt::ABodyId b : t.bodies())
    if (!claimed.count(b)) out.residual.push_back(b);
}

/// One sequence of reasoners on t, then the plans settled.
Decomposition run_sequence(const kernel::Model& design, vt::AnalysisTopology& t, const std::vector<std::string>& sequence,
                           const DecomposeOptions& options) {
  Decomposition out;
  out.sequence = sequence;
  run_reasoners(design, t, sequence, options, out);
  settle(design, t, out, {});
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

/// Whether cell b of the carried topology t is the stored cell it carries, point for point:
/// every face and edge of it a carried stored one (`stored_of`: carried id -> stored id, per
/// dimension) with the stored surface and polyline (within tol).
bool cell_moved(const vt::AnalysisTopology& before, const vt::AnalysisTopology& t, vt::ABodyId b,
                const std::array<std::map<std::uint32_t, std::uint32_t>, 4>& stored_of, double tol) {
  for (const vt::AOrientedFace& of : t.body(b).faces) {
    const auto f = stored_of[2].find(of.face.value());
    if (f == stored_of[2].end()) return true;
    if (!kernel::same_surface(t.face(of.face).surface, before.face(vt::AFaceId(f->second)).surface, 1e-9, tol)) return true;
    for (const vt::ALoop& l : t.face(of.face).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        const auto e = stored_of[1].find(oe.edge.value());
        if (e == stored_of[1].end()) return true;
        if (!kernel::same_polyline(t.edge(oe.edge).polyline, before.edge(vt::AEdgeId(e->second)).polyline, tol)) return true;
      }
  }
  return false;
}

/// A stored plan on the carried topology: its cell and faces as carried, or nullopt.
std::optional<SweepPlan> carried_plan(const SweepPlan& s, const std::array<std::map<std::uint32_t, std::uint32_t>, 4>& ids) {
  auto face = [&](vt::AFaceId f) -> std::optional<vt::AFaceId> {
    const auto it = ids[2].find(f.value());
    return it == ids[2].end() ? std::nullopt : std::optional(vt::AFaceId(it->second));
  };
  const auto cell = ids[3].find(s.cell.value());
  const auto source = face(s.source), target = face(s.target);
  if (cell == ids[3].end() || !source || !target) return std::nullopt;
  SweepPlan p = s;
  p.cell = vt::ABodyId(cell->second), p.source = *source, p.target = *target, p.walls.clear();
  for (vt::AFaceId w : s.walls) {
    const auto x = face(w);
    if (!x) return std::nullopt;
    p.walls.push_back(*x);
  }
  std::sort(p.walls.begin(), p.walls.end());
  return p;
}

/// §4.4: connected cells without a strategy merged into one superset across the virtual
/// faces between them (merge_bodies), keeping the imprints of the cells beside them; then the
/// superset's own faces cleaned of the virtual edges and vertices no kept cell needs (what a
/// skipped split left behind: merge_faces across a parasite edge between two pieces of one
/// face of the superset alone, merge_edges at a parasite vertex that only the superset's
/// faces see), so that the reasoners see the superset as the variant's design has it.
void merge_unclaimed(vt::AnalysisTopology& t, const Decomposition& d, double tol) {
  std::set<vt::ABodyId> claimed;
  for (const SweepPlan& s : d.sweeps) claimed.insert(s.cell);
  auto free = [&](vt::AFaceId f) {
    return std::none_of(t.face(f).cells.begin(), t.face(f).cells.end(), [&](vt::ABodyId c) { return c.valid() && claimed.count(c); });
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (vt::AFaceId f : t.faces()) {
      const auto c = t.face(f).cells;
      if (t.face(f).kind == vt::Kind::Original || !c[0].valid() || !c[1].valid() || c[0] == c[1] || !free(f)) continue;
      t.merge_bodies(f);
      merged = true;
      break;
    }
  }
  auto shared = [&](vt::AFaceId a, vt::AFaceId b) {
    std::size_t n = 0;
    for (const vt::ALoop& la : t.face(a).loops)
      for (const vt::AOrientedEdge& x : la.edges)
        for (const vt::ALoop& lb : t.face(b).loops)
          for (const vt::AOrientedEdge& y : lb.edges) n += x.edge == y.edge;
    return n;
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (vt::AEdgeId e : t.edges()) {
      if (t.edge(e).kind != vt::Kind::Parasite || t.edge(e).host.dim != 2) continue;
      const auto fs = t.faces_of(e);
      if (fs.size() != 2 || !free(fs[0]) || !free(fs[1]) || t.face(fs[0]).cells != t.face(fs[1]).cells) continue;
      if (t.design_host(2, fs[0].value()) != t.design_host(2, fs[1].value()) || shared(fs[0], fs[1]) != 1 ||
          !kernel::same_surface(t.face(fs[0]).surface, t.face(fs[1]).surface, 1e-9, tol))
        continue;
      t.merge_faces(e);
      merged = true;
      break;
    }
  }
  for (vt::AVertexId v : t.vertices()) {
    if (t.vertex(v).kind != vt::Kind::Parasite) continue;
    const auto es = t.edges_of(v);
    if (es.size() != 2 || es[0] == es[1] || t.edge(es[0]).start == t.edge(es[0]).end || t.edge(es[1]).start == t.edge(es[1]).end)
      continue;
    bool only_free = true;
    for (vt::AEdgeId e : es)
      for (vt::AFaceId f : t.faces_of(e)) only_free = only_free && free(f);
    if (only_free) t.merge_edges(v);
  }
}

}  // namespace

Expected<Decomposition> continue_decomposition(const kernel::Model& design, const vt::AnalysisTopology& before,
                                               vt::CarriedTopology& carried, const std::vector<SweepPlan>& stored,
                                               const DecomposeOptions& options) {
  vt::AnalysisTopology& t = carried.topology;
  const double tol = model_tolerance(design);
  std::array<std::map<std::uint32_t, std::uint32_t>, 4> stored_of;  // carried id -> stored id
  for (std::size_t d = 0; d < 4; ++d)
    for (const auto& [from, to] : carried.ids[d]) stored_of[d][to] = from;
  Decomposition out;
  out.sequence = options.sequence;
  out.notes = carried.skipped;
  std::set<vt::ABodyId> trusted;  // cells carried point for point: their plans stand as checked
  for (const SweepPlan& s : stored) {
    std::optional<SweepPlan> plan = carried_plan(s, carried.ids);
    if (plan && t.body(plan->cell).alive) plan = refresh_plan(t, *plan);
    else plan.reset();
    if (!plan) {
      out.notes.push_back("stored cell " + std::to_string(s.cell.value()) + " is not carried whole; decomposed again");
      continue;
    }
    // The sweep's length on the variant: from the source's plane to the target's along the
    // stored direction (plan_defect checks that both lie in those planes).
    const kernel::Vec3 from = vertices_of(t, plan->source).front(), to = vertices_of(t, plan->target).front();
    plan->length = kernel::dot(to - from, plan->direction);
    const bool moved = cell_moved(before, t, plan->cell, stored_of, tol);
    std::string why;
    if (!(plan->length > tol)) why = "its target no longer lies beyond its source along the sweep";
    else if (moved && !ends_match(t, *plan, tol)) why = "a vertex of its source, moved along the sweep, falls inside an edge of its target";
    else if (const auto d = moved ? plan_defect(t, *plan, tol) : std::nullopt) why = "not a sweep: " + d->reason;
    if (!why.empty()) {  // §4.4: an invalid cell, decomposed again
      out.notes.push_back("cell " + std::to_string(plan->cell.value()) + ": " + why + "; decomposed again");
      continue;
    }
    if (!moved) trusted.insert(plan->cell);
    out.sweeps.push_back(std::move(*plan));
  }
  if (out.sweeps.size() < t.bodies().size()) {
    merge_unclaimed(t, out, tol);
    run_reasoners(design, t, options.sequence, options, out);
  }
  settle(design, t, out, trusted);
  // A cell no reasoner claims stays residual (§3.5: pyramids and tets fill it), as in a fresh
  // decomposition; the note says which and why (the note before it: the cell whose carried
  // plan no longer held, merged with its unclaimed neighbours and decomposed again).
  const std::string last = out.notes.size() > carried.skipped.size() ? " (" + out.notes.back() + ")" : std::string();
  for (vt::ABodyId b : out.residual)
    out.notes.push_back("cell " + std::to_string(b.value()) + " is left residual: no reasoner claims it" + last);
  return out;
}

}  // namespace vtm::reasoners
