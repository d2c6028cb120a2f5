// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/update_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "kernel/error.h"
#include "kernel/polyline.h"
#include "reasoners/decompose.h"
#include "reasoners/recipe.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/strategy_cds.h"
#include "vt/carry_forward.h"

namespace vtm::app {
namespace {

using vt::AnalysisTopology;

/// The design entities' names per kernel index, as the CDS holds them.
std::string design_names_gap(const vt::Cds& cds, const kernel::Model& design) {
  std::map<std::pair<vt::EntityType, std::uint32_t>, const std::string*> stored;
  for (const vt::Entity& e : cds.entities)
    if (e.origin == vt::Origin::Design) stored[{e.type, e.design_index}] = &e.name;
  auto check = [&](vt::EntityType type, std::size_t count, auto name_of) -> std::string {
    const std::string kind(vt::to_string(type));
    const std::string kinds = type == vt::EntityType::Vertex ? "vertices" : type == vt::EntityType::Body ? "bodies" : kind + "s";
    const auto n = std::count_if(stored.begin(), stored.end(), [&](const auto& kv) { return kv.first.first == type; });
    if (static_cast<std::size_t>(n) != count) return fmt::format("the stored design has {} {}, the variant {}", n, kinds, count);
    for (std::size_t i = 0; i < count; ++i) {
      const auto it = stored.find({type, static_cast<std::uint32_t>(i)});
      if (it == stored.end()) return fmt::format("design {} {} is not in the stored design", kind, i);
      if (*it->second != name_of(i))
        return fmt::format("design {} {} is '{}' in the stored design and '{}' in the variant", kind, i, *it->second, name_of(i));
    }
    return {};
  };
  using kernel::EdgeId, kernel::FaceId, kernel::BodyId;
  for (const std::string& gap :
       {check(vt::EntityType::Vertex, design.num_vertices(), [](std::size_t) { return std::string(); }),
        check(vt::EntityType::Edge, design.num_edges(), [&](std::size_t i) { return design.edge(EdgeId(static_cast<std::uint32_t>(i))).name; }),
        check(vt::EntityType::Face, design.num_faces(), [&](std::size_t i) { return design.face(FaceId(static_cast<std::uint32_t>(i))).name; }),
        check(vt::EntityType::Body, design.num_bodies(), [&](std::size_t i) { return design.body(BodyId(static_cast<std::uint32_t>(i))).name; })})
    if (!gap.empty()) return gap;
  return {};
}

bool close(kernel::Vec3 a, kernel::Vec3 b, double tol) { return kernel::distance(a, b) <= tol; }

using kernel::same_polyline;

std::string edge_moved(const AnalysisTopology& stored, const AnalysisTopology& fresh, vt::ABodyId cell, const Correspondence& c,
                       double tol);

/// Why cell s of the variant has another mesh than the stored one ("" if it has the same).
std::string moved(const AnalysisTopology& stored, const AnalysisTopology& fresh, const reasoners::SweepPlan& s,
                  const reasoners::SweepPlan* before, const Correspondence& c, double tol) {
  if (!before) return "it is a new cell";
  auto stored_face = [&](vt::AFaceId f) {
    const auto it = c.faces.find(f);
    return it == c.faces.end() ? vt::AFaceId() : it->second;
  };
  std::vector<vt::AFaceId> walls;
  for (vt::AFaceId w : s.walls) walls.push_back(stored_face(w));
  std::sort(walls.begin(), walls.end());
  if (before->source != stored_face(s.source) || before->target != stored_face(s.target) || before->walls != walls ||
      before->reasoner != s.reasoner)
    return "its sweep has other faces";
  if (!close(before->direction, s.direction, 1e-9) || std::abs(before->length - s.length) > tol) return "its sweep moved";
  return edge_moved(stored, fresh, s.cell, c, tol);
}

/// Why a cell's edges are not the stored ones ("" when each is a stored edge, not moved).
std::string edge_moved(const AnalysisTopology& stored, const AnalysisTopology& fresh, vt::ABodyId cell, const Correspondence& c,
                       double tol) {
  for (const vt::AOrientedFace& of : fresh.body(cell).faces)
    for (const vt::ALoop& l : fresh.face(of.face).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        const auto it = c.edges.find(oe.edge);
        if (it == c.edges.end()) return fmt::format("its edge {} is new", oe.edge.value());
        const vt::AEdge &e = fresh.edge(oe.edge), &o = stored.edge(it->second);
        const bool same = same_polyline(e.polyline, o.polyline, tol) ||
                          same_polyline(e.polyline, {o.polyline.rbegin(), o.polyline.rend()}, tol);
        if (!same) return fmt::format("its edge {} moved", oe.edge.value());
      }
  return {};
}

/// Stored alive edges by the grid cell of their ends' midpoint.
class EdgeGrid {
 public:
  EdgeGrid(const AnalysisTopology& t, double cell) : t_(t), cell_(cell) {
    for (vt::AEdgeId e : t.edges()) grid_[key(mid(t, e))].push_back(e);
  }
  /// The stored edge with polyline p (either way), if any.
  std::optional<vt::AEdgeId> find(const std::vector<kernel::Vec3>& p, kernel::Vec3 m, double tol) const {
    const auto k = key(m);
    const std::vector<kernel::Vec3> reversed(p.rbegin(), p.rend());
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = grid_.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid_.end()) continue;
          for (vt::AEdgeId e : it->second)
            if (same_polyline(t_.edge(e).polyline, p, tol) || same_polyline(t_.edge(e).polyline, reversed, tol)) return e;
        }
    return std::nullopt;
  }
  static kernel::Vec3 mid(const AnalysisTopology& t, vt::AEdgeId e) {
    return 0.5 * (t.vertex(t.edge(e).start).point + t.vertex(t.edge(e).end).point);
  }

 private:
  std::array<long, 3> key(kernel::Vec3 p) const {
    return {std::lround(std::floor(p.x / cell_)), std::lround(std::floor(p.y / cell_)), std::lround(std::floor(p.z / cell_))};
  }
  const AnalysisTopology& t_;
  double cell_;
  std::map<std::array<long, 3>, std::vector<vt::AEdgeId>> grid_;
};

/// The one stored entity bounded by exactly the stored entities `parts` (one of `candidates`).
template <class Id, class PartsOf>
std::optional<Id> bounded_by(const std::vector<Id>& candidates, std::vector<std::uint32_t> parts, PartsOf parts_of) {
  std::sort(parts.begin(), parts.end());
  for (Id c : candidates) {
    std::vector<std::uint32_t> mine = parts_of(c);
    std::sort(mine.begin(), mine.end());
    if (mine == parts) return c;
  }
  return std::nullopt;
}

}  // namespace

double unchanged_tolerance(const kernel::Model& design) {
  const auto box = design.bounding_box();
  return 1e-9 * std::max(kernel::distance(box[0], box[1]), 1e-300);
}

Correspondence same_indices(const AnalysisTopology& fresh) {
  Correspondence c;
  c.by_index = true;
  for (vt::AEdgeId e : fresh.edges()) c.edges[e] = e;
  for (vt::AFaceId f : fresh.faces()) c.faces[f] = f;
  for (vt::ABodyId b : fresh.bodies()) c.cells[b] = b;
  return c;
}

Correspondence same_geometry(const AnalysisTopology& stored, const AnalysisTopology& fresh, double tol) {
  Correspondence c;
  const EdgeGrid grid(stored, std::max(1e3 * tol, 1e-300));
  for (vt::AEdgeId e : fresh.edges())
    if (const auto s = grid.find(fresh.edge(e).polyline, EdgeGrid::mid(fresh, e), tol)) c.edges[e] = *s;
  auto edges_of = [](const AnalysisTopology& t, vt::AFaceId f) {
    std::vector<std::uint32_t> out;
    for (const vt::ALoop& l : t.face(f).loops)
      for (const vt::AOrientedEdge& oe : l.edges) out.push_back(oe.edge.value());
    return out;
  };
  for (vt::AFaceId f : fresh.faces()) {
    std::vector<std::uint32_t> mapped;
    for (std::uint32_t e : edges_of(fresh, f))
      if (const auto it = c.edges.find(vt::AEdgeId(e)); it != c.edges.end()) mapped.push_back(it->second.value());
    if (mapped.empty() || mapped.size() != edges_of(fresh, f).size()) continue;
    const auto s = bounded_by(stored.faces_of(vt::AEdgeId(mapped[0])), mapped, [&](vt::AFaceId g) { return edges_of(stored, g); });
    if (s) c.faces[f] = *s;
  }
  for (vt::ABodyId b : fresh.bodies()) {
    std::vector<std::uint32_t> mapped;
    for (const vt::AOrientedFace& of : fresh.body(b).faces)
      if (const auto it = c.faces.find(of.face); it != c.faces.end()) mapped.push_back(it->second.value());
    if (mapped.size() != fresh.body(b).faces.size()) continue;
    std::vector<vt::ABodyId> candidates;
    for (vt::ABodyId s : stored.face(vt::AFaceId(mapped[0])).cells)
      if (s.valid()) candidates.push_back(s);
    const auto s = bounded_by(candidates, mapped, [&](vt::ABodyId g) {
      std::vector<std::uint32_t> out;
      for (const vt::AOrientedFace& of : stored.body(g).faces) out.push_back(of.face.value());
      return out;
    });
    if (s) c.cells[b] = *s;
  }
  return c;
}

std::string continuation_gap(const vt::Cds& cds, const AnalysisTopology& stored, const kernel::Model& design,
                             const AnalysisTopology& fresh) {
  if (std::string gap = design_names_gap(cds, design); !gap.empty()) return gap;
  if (std::string gap = vt::structure_gap(stored, fresh); !gap.empty()) return gap;
  if (stored.history() != fresh.history()) return "the VT history differs (the reasoners split the variant otherwise)";
  return {};
}

CarriedDecomposition carry_decomposition(const vt::Cds& cds, const AnalysisTopology& stored, const vt::DesignMap& design,
                                         Pipeline& p) {
  const auto t0 = std::chrono::steady_clock::now();
  // By index when the design entities are the stored ones, index for index and name for
  // name; else through the classification.
  const bool by_index = design_names_gap(cds, p.model).empty();
  const vt::DesignMap map = by_index ? vt::DesignMap{} : design;
  const double tol = reasoners::model_tolerance(p.model);
  Expected<vt::CarriedTopology> carried = vt::carry_forward(stored, p.model, map, tol);
  if (!carried) return {false, false, carried.error().message};
  vt::CarriedTopology c = std::move(carried).value();
  const std::size_t skipped = c.skipped.size();
  Expected<reasoners::Decomposition> d = reasoners::continue_decomposition(p.model, stored, c, reasoners::load_sweeps(cds), p.options);
  if (!d) return {false, false, "the carried decomposition leaves a cell without a strategy: " + d.error().message};
  p.analysis = std::move(c.topology);
  p.decomposition = std::move(d).value();
  p.decompose_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t again = 0;
  for (const std::string& n : p.decomposition.notes) again += n.ends_with("decomposed again");
  std::string text = "carried forward";
  if (skipped + again > 0)
    text += fmt::format(" ({} operations not replayed, {} stored cells decomposed again; first: {})", skipped, again,
                        p.decomposition.notes.front());
  return {true, skipped + again > 0, text};
}

std::vector<std::pair<kernel::FaceId, kernel::FaceId>> stored_pairs(const vt::Cds& cds, const AnalysisTopology& stored,
                                                                    const vt::DesignMap& design) {
  const auto& faces = design.to[2];  // stored kernel face -> the variant's
  auto fresh_face = [&](vt::AFaceId f) -> std::optional<kernel::FaceId> {
    const vt::Host h = stored.design_host(2, f.value());
    if (!h.design || h.id >= faces.size() || !faces[h.id]) return std::nullopt;
    return kernel::FaceId(*faces[h.id]);
  };
  std::vector<std::pair<kernel::FaceId, kernel::FaceId>> out;
  for (const reasoners::SweepPlan& s : reasoners::load_sweeps(cds)) {
    if (s.reasoner != "thin-sheet") continue;
    const auto a = fresh_face(s.source), b = fresh_face(s.target);
    if (!a || !b) continue;
    const std::pair<kernel::FaceId, kernel::FaceId> key(std::min(*a, *b), std::max(*a, *b));
    if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
  }
  return out;
}

std::vector<CellFate> cell_fates(const AnalysisTopology& stored, const std::vector<reasoners::SweepPlan>& stored_sweeps,
                                 const AnalysisTopology& fresh, const reasoners::Decomposition& decomposition,
                                 const Correspondence& c, double tol) {
  std::map<vt::ABodyId, const reasoners::SweepPlan*> before;
  for (const auto& s : stored_sweeps) before[s.cell] = &s;
  std::vector<CellFate> out;
  for (const auto& s : decomposition.sweeps) {
    const auto cell = c.cells.find(s.cell);
    const auto it = cell == c.cells.end() ? before.end() : before.find(cell->second);
    out.push_back({s.cell, moved(stored, fresh, s, it == before.end() ? nullptr : it->second, c, tol)});
  }
  return out;
}

void add_residual_fates(const AnalysisTopology& stored, const std::vector<reasoners::SweepPlan>& stored_sweeps,
                        const AnalysisTopology& fresh, const reasoners::Decomposition& decomposition, const Correspondence& c,
                        double tol, std::vector<CellFate>& fates) {
  std::set<vt::ABodyId> swept;
  for (const auto& s : stored_sweeps) swept.insert(s.cell);
  for (vt::ABodyId r : decomposition.residual) {
    const auto cell = c.cells.find(r);
    if (cell == c.cells.end()) {
      fates.push_back({r, "it is a new cell"});
      continue;
    }
    if (swept.count(cell->second)) {
      fates.push_back({r, residual_now});
      continue;
    }
    std::vector<vt::AFaceId> faces, before;
    for (const vt::AOrientedFace& of : fresh.body(r).faces) {
      const auto f = c.faces.find(of.face);
      faces.push_back(f == c.faces.end() ? vt::AFaceId() : f->second);
    }
    for (const vt::AOrientedFace& of : stored.body(cell->second).faces) before.push_back(of.face);
    std::sort(faces.begin(), faces.end());
    std::sort(before.begin(), before.end());
    fates.push_back({r, faces != before ? "its faces are other faces" : edge_moved(stored, fresh, r, c, tol)});
  }
}

/// §4.1, "inferred through ... the meshing constraints": a cell whose geometry is unchanged but
/// whose mesh the variant's own recipe would make otherwise is re-meshed too, so that the
/// update stays close to a fresh mesh of the variant: when its bands there have other heights
/// (a level a removed feature had put through it), or its layers or the divisions round its
/// source differ by more than a tenth (a thinner wall elsewhere asks for more layers through
/// a sheet it shares a band with). The variant's recipe is solved without fixed values at the
/// stored size; if it cannot be, nothing is marked.
void mark_recipe_drift(const CommandLine& variant, const Pipeline& p, const Correspondence& c, const StoredMesh& sm,
                       std::vector<CellFate>& fates) {
  reasoners::RecipeOptions ropt;
  ropt.size = variant.size;
  const auto fresh = reasoners::make_recipe(p.model, p.analysis, p.decomposition, ropt);
  if (!fresh) return;
  const double tol = reasoners::model_tolerance(p.model);
  std::map<vt::ABodyId, std::vector<vt::Band>> fresh_bands;
  for (const vt::Band& b : fresh.value().bands) fresh_bands[b.cell].push_back(b);
  std::map<vt::ABodyId, vt::AFaceId> source;
  for (const auto& s : p.decomposition.sweeps) source[s.cell] = s.source;
  for (CellFate& f : fates) {
    if (!f.kept()) continue;
    const auto stored = lookup(sm.bands, c.cells.at(f.cell));
    const std::vector<vt::Band>& now = fresh_bands[f.cell];
    if (!stored || stored->size() != now.size()) {
      f.remesh_because = "the variant's recipe gives it other bands";
      continue;
    }
    int layers_then = 0, layers_now = 0;
    bool same_heights = true;
    for (std::size_t i = 0; i < now.size(); ++i) {
      layers_then += (*stored)[i].layers, layers_now += now[i].layers;
      same_heights = same_heights && std::abs((*stored)[i].from - now[i].from) <= tol && std::abs((*stored)[i].to - now[i].to) <= tol;
    }
    double around_then = 0, around_now = 0;
    for (const auto& l : p.analysis.face(source.at(f.cell)).loops)
      for (const auto& oe : l.edges) {
        const auto e = lookup(c.edges, oe.edge);
        const auto n = e ? lookup(sm.divisions, *e) : std::nullopt;
        if (n) around_then += *n, around_now += fresh.value().edge_divisions[oe.edge.value()];
      }
    if (!same_heights) f.remesh_because = "the variant's recipe gives its bands other heights";
    else if (std::abs(layers_now - layers_then) > 0.1 * layers_then)
      f.remesh_because = fmt::format("the variant's recipe gives it {} layers, not {}", layers_now, layers_then);
    else if (std::abs(around_now - around_then) > 0.1 * around_then)
      f.remesh_because = fmt::format("the variant's recipe divides its source's boundary in {}, not {}", around_now, around_then);
  }
}

/// report.json's update.classification (§4.1): the design's vertices, edges, faces and bodies
/// (original, modified, new, deprecated; faces also split and merged), and the analysis cells: original (kept), modified
/// (re-meshed), invalid (their sweep no longer holds: other faces), new, deprecated (stored
/// cells that are no cell of the variant). `fates` null: the cells are not classified (the
/// variant is meshed afresh).
nlohmann::ordered_json classification_json(const vt::DesignClassification& dc, const std::vector<CellFate>* fates,
                                           const Correspondence* c, std::size_t stored_cells) {
  nlohmann::ordered_json j;
  const std::pair<const char*, vt::EntityType> types[] = {{"vertices", vt::EntityType::Vertex}, {"edges", vt::EntityType::Edge},
                                                          {"faces", vt::EntityType::Face}, {"bodies", vt::EntityType::Body}};
  for (const auto& [key, type] : types) {
    const vt::ChangeCounts& n = vt::counts_of(dc, type);
    j[key] = {{"original", n.original}, {"modified", n.modified}, {"new", n.added}, {"deprecated", n.deprecated}};
  }
  j["faces"]["split"] = dc.splits.size();    // stored faces a change cut into several (Figure 8)
  j["faces"]["merged"] = dc.merges.size();   // new faces several stored ones became
  if (!fates) return j;
  std::size_t kept = 0, modified = 0, invalid = 0, fresh = 0, recipe = 0;
  for (const CellFate& f : *fates) {
    if (f.kept()) ++kept;
    else if (!c->cells.count(f.cell)) ++fresh;
    else if (f.remesh_because == "its sweep has other faces" || f.remesh_because == residual_now) ++invalid;
    else if (f.remesh_because.rfind("the variant's recipe", 0) == 0) ++recipe;
    else ++modified;
  }
  j["cells"] = {{"original", kept}, {"modified", modified}, {"recipe_changed", recipe}, {"invalid", invalid}, {"new", fresh},
                {"deprecated", stored_cells - std::min(stored_cells, c->cells.size())}};
  return j;
}

}  // namespace vtm::app
