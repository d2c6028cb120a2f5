// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/update_local.h"

#include <fmt/format.h>

#include <algorithm>
#include <future>
#include <iostream>
#include <map>
#include <set>

#include "app/cell_labels.h"
#include "app/mesh_cds.h"
#include "app/mesh_command.h"
#include "app/mesh_verification.h"
#include "app/update_cds.h"
#include "app/update_plan.h"
#include "hexmesh/cell_mesher.h"
#include "hexmesh/quality.h"
#include "io/bdf.h"
#include "io/cds_store.h"
#include "io/file_hash.h"
#include "io/stl.h"
#include "io/vtu.h"
#include "kernel/error.h"
#include "reasoners/recipe.h"
#include "reasoners/strategy_cds.h"
#include "vt/analysis_cds.h"
#include "vt/design_update.h"
#include "vt/translator.h"

namespace vtm::app {
namespace {

std::set<vt::AVertexId> vertices_of(const vt::AnalysisTopology& t, vt::ABodyId b) {
  std::set<vt::AVertexId> out;
  for (const auto& of : t.body(b).faces)
    for (const auto& l : t.face(of.face).loops)
      for (const auto& oe : l.edges) out.insert(t.edge(oe.edge).start), out.insert(t.edge(oe.edge).end);
  return out;
}

/// A step of the local update that cannot be done: the update falls back to a full re-mesh,
/// or, when `grow`, tries again with a ring of cells more (§5.1: "the region grows").
struct NotLocal {
  std::string why;
  bool grow = false;
};

/// The update's plan: the cells re-meshed (the others keep their mesh), and what the stored
/// run knew about the variant's entities.
struct Plan {
  Pipeline& p;
  const Correspondence& c;
  const StoredMesh& sm;
  const nlohmann::ordered_json& classification;  // report.json's update.classification
  const vt::DesignClassification& design;
  std::set<vt::ABodyId> remesh;

  bool kept(vt::ABodyId cell) const { return !remesh.count(cell); }
  /// The variant's cells in the order of a whole mesh: the sweeps', then the residual ones.
  std::vector<vt::ABodyId> cells() const {
    std::vector<vt::ABodyId> out;
    for (const auto& s : p.decomposition.sweeps) out.push_back(s.cell);
    out.insert(out.end(), p.decomposition.residual.begin(), p.decomposition.residual.end());
    return out;
  }
  /// The stored property id of a kept cell's face, or of a variant face that is a stored face.
  std::optional<std::uint32_t> stored_face_pid(vt::AFaceId f) const {
    const auto s = lookup(c.faces, f);
    return s ? lookup(sm.face_pid, *s) : std::nullopt;
  }
};

/// Residual cells (§3.5) join the re-meshed region when they touch it: every residual cell that
/// shares a vertex with a re-meshed cell is re-meshed, until none is left. Why: a kept cell's
/// mesh is frozen through the quads of its faces in interfaces.bdf; a residual cell's faces
/// that are not shared with hex cells carry triangles, which no deck keeps as a face mesh.
/// Two neighbouring residual cells are therefore re-meshed or kept together, and a residual
/// cell beside a re-meshed hex cell is re-meshed too: its triangles on the boundary end at
/// edges the hex cell's faces share, whose nodes only a frozen quad face would fix. A residual
/// cell touching no re-meshed cell keeps its pyramids and tets like any kept cell. Returns the
/// cells that joined.
std::vector<vt::ABodyId> join_residual(Plan& plan) {
  const vt::AnalysisTopology& t = plan.p.analysis;
  std::vector<vt::ABodyId> joined;
  for (bool changed = true; changed;) {
    changed = false;
    std::set<vt::AVertexId> touched;
    for (vt::ABodyId c : plan.remesh)
      for (vt::AVertexId v : vertices_of(t, c)) touched.insert(v);
    for (vt::ABodyId r : plan.p.decomposition.residual) {
      if (!plan.kept(r)) continue;
      const auto vs = vertices_of(t, r);
      if (std::none_of(vs.begin(), vs.end(), [&](vt::AVertexId v) { return touched.count(v) > 0; })) continue;
      plan.remesh.insert(r);
      joined.push_back(r);
      changed = true;
    }
  }
  return joined;
}

/// The edges' stored divisions of a kept cell, fixed in the recipe (§5.1).
void fix_divisions(const Plan& plan, vt::ABodyId cell, reasoners::RecipeOptions& ropt) {
  const Pipeline& p = plan.p;
  for (const auto& of : p.analysis.body(cell).faces)
    for (const auto& l : p.analysis.face(of.face).loops)
      for (const auto& oe : l.edges) {
        const auto e = lookup(plan.c.edges, oe.edge);
        const auto n = e ? lookup(plan.sm.divisions, *e) : std::nullopt;
        if (!n) throw NotLocal{fmt::format("edge {} of kept cell {} has no stored divisions", oe.edge.value(), cell.value())};
        ropt.fixed_divisions[oe.edge] = *n;
      }
}

/// §5.1: the recipe with the kept cells' values fixed; the region grows by the kept cells a
/// conflict names (and the cells of the edges it names) until it is solved.
reasoners::Recipe local_recipe(const CommandLine& variant, Plan& plan, Progress& progress) {
  const Pipeline& p = plan.p;
  for (;;) {
    join_residual(plan);
    reasoners::RecipeOptions ropt;
    ropt.size = variant.size;
    for (vt::ABodyId r : p.decomposition.residual)
      if (plan.kept(r)) fix_divisions(plan, r, ropt);  // a kept residual cell: its edges as stored
    for (const auto& s : p.decomposition.sweeps) {
      if (!plan.kept(s.cell)) continue;
      fix_divisions(plan, s.cell, ropt);
      auto bands = lookup(plan.sm.bands, plan.c.cells.at(s.cell));
      if (!bands) throw NotLocal{fmt::format("kept cell {} has no stored bands", s.cell.value())};
      for (vt::Band& b : *bands) b.cell = s.cell;
      ropt.fixed_bands[s.cell] = *bands;
    }
    auto recipe = reasoners::make_recipe(p.model, p.analysis, p.decomposition, ropt);
    if (recipe) return std::move(recipe).value();
    const auto conflict = reasoners::fixed_conflict(recipe.error());
    if (!conflict) throw NotLocal{"the recipe of the variant cannot be solved: " + recipe.error().message};
    std::set<vt::ABodyId> grow(conflict->cells.begin(), conflict->cells.end());
    for (vt::AEdgeId e : conflict->edges)
      for (vt::AFaceId f : p.analysis.faces_of(e))
        for (vt::ABodyId c : p.analysis.face(f).cells)
          if (c.valid()) grow.insert(c);
    std::string joined;
    for (vt::ABodyId c : grow)
      if (plan.remesh.insert(c).second) joined += (joined.empty() ? "" : ", ") + std::to_string(c.value());
    if (joined.empty()) throw NotLocal{"the recipe conflicts with cells already re-meshed: " + recipe.error().message};
    progress.finish();
    std::cerr << fmt::format("vtmesh: {}: re-meshing cells {} too: the recipe conflicts with their kept divisions or bands\n",
                             variant.run, joined);
  }
}

/// §5.3: the face meshes of the kept cells that touch a re-meshed one, with their nodes.
struct Frozen {
  hexmesh::MeshNumbering numbering;
  hexmesh::MeshSelection selection;
};

std::uint32_t max_element_id(const hexmesh::Mesh& m) {
  std::uint32_t n = 0;
  for (const hexmesh::Element& e : m.elements) n = std::max(n, e.id);
  return n;
}

Frozen frozen_faces(const Plan& plan, const io::BdfDeck& volume, const io::BdfDeck& faces) {
  const Pipeline& p = plan.p;
  std::set<vt::AVertexId> touched;
  for (vt::ABodyId c : plan.remesh)
    for (vt::AVertexId v : vertices_of(p.analysis, c)) touched.insert(v);
  std::map<std::uint32_t, vt::AFaceId> of_pid;
  for (const auto& s : p.decomposition.sweeps) {
    if (!plan.kept(s.cell)) continue;
    for (const auto& of : p.analysis.body(s.cell).faces) {
      bool touches = false;
      for (const auto& l : p.analysis.face(of.face).loops)
        for (const auto& oe : l.edges)
          touches = touches || touched.count(p.analysis.edge(oe.edge).start) || touched.count(p.analysis.edge(oe.edge).end);
      // A face without a stored mesh is a target its sweep made by translation (a boundary
      // face): its edges are edges of the cell's walls, which are frozen.
      if (!touches) continue;
      if (const auto pid = plan.stored_face_pid(of.face)) of_pid[*pid] = of.face;
    }
  }
  Frozen out;
  std::map<vt::AFaceId, std::vector<std::array<std::uint32_t, 4>>> quads;
  std::set<std::uint32_t> nodes;
  for (const hexmesh::Element& e : faces.mesh.elements)
    if (const auto it = of_pid.find(e.property); it != of_pid.end()) {
      quads[it->second].push_back({e.nodes[0], e.nodes[1], e.nodes[2], e.nodes[3]});
      nodes.insert(e.nodes.begin(), e.nodes.begin() + 4);
    }
  for (auto& [f, q] : quads) out.selection.frozen.push_back({f, std::move(q)});
  for (const hexmesh::Node& n : volume.mesh.nodes)
    if (nodes.count(n.id)) out.numbering.frozen.push_back(n);
  if (out.numbering.frozen.size() != nodes.size()) throw NotLocal{"interfaces.bdf uses nodes that mesh.bdf lacks"};
  out.numbering.first_node = plan.sm.max_node + 1;
  out.numbering.first_element = plan.sm.max_element + 1;
  for (vt::ABodyId cell : plan.cells())  // the re-meshed sweeps', then residual cells (hexmesh::MeshSelection)
    if (!plan.kept(cell)) out.selection.cells.push_back(cell);
  return out;
}

/// The kept cells whose frozen face is a wall of a re-meshed cell at other layer heights than
/// its nodes (a kept neighbour meshed the face with its own layers; the re-meshed cell's bands
/// moved: its layer nodes would miss the frozen ones). Such a cell must be re-meshed too.
std::set<vt::ABodyId> misfit_walls(const Plan& plan, const vt::MeshAttributes& attrs, const Frozen& fz) {
  const vt::AnalysisTopology& t = plan.p.analysis;
  std::map<vt::AFaceId, const hexmesh::FrozenFace*> frozen;
  for (const auto& f : fz.selection.frozen) frozen[f.face] = &f;
  std::map<std::uint32_t, kernel::Vec3> point;
  for (const hexmesh::Node& n : fz.numbering.frozen) point[n.id] = n.point;
  const auto box = plan.p.model.bounding_box();
  const double tol = 1e-6 * kernel::distance(box[0], box[1]);
  std::set<vt::ABodyId> out;
  for (const auto& s : attrs.sweeps) {
    if (plan.kept(s.cell)) continue;
    const std::vector<double> heights = hexmesh::layer_heights(attrs, s);
    for (vt::AFaceId w : s.walls) {
      const auto it = frozen.find(w);
      if (it == frozen.end()) continue;
      bool fits = true;
      for (const auto& q : it->second->quads)
        for (std::uint32_t n : q) {
          const double h = hexmesh::sweep_height(t, s, point.at(n));
          fits = fits && std::any_of(heights.begin(), heights.end(), [&](double x) { return std::abs(x - h) <= tol; });
        }
      if (fits) continue;
      for (vt::ABodyId c : t.face(w).cells)
        if (c.valid() && plan.kept(c)) out.insert(c);
    }
  }
  return out;
}

/// The property ids of the variant's collectors: a kept cell's and a kept face's are the
/// stored ones; a re-meshed cell or face that is a stored one (the same index, when the
/// decomposition continues the stored one) keeps its id; the others get new ids above the
/// largest stored one. Stored collectors that no kept entity holds are replaced.
struct Pids {
  std::map<vt::ABodyId, std::uint32_t> cell;
  std::map<vt::AFaceId, std::uint32_t> face;
  std::set<std::uint32_t> replaced_cells, replaced_faces;
};

Pids assign_pids(const Plan& plan, const hexmesh::CellMeshes& meshed) {
  Pids out;
  const Pipeline& p = plan.p;
  for (const auto& [c, pid] : plan.sm.cell_pid) out.replaced_cells.insert(pid);
  for (const auto& [f, pid] : plan.sm.face_pid) out.replaced_faces.insert(pid);
  std::uint32_t next_cell = plan.sm.max_cell_pid + 1, next_face = plan.sm.max_face_pid + 1;
  const std::vector<vt::ABodyId> cells = plan.cells();
  for (vt::ABodyId cell : cells) {
    const auto stored = lookup(plan.c.cells, cell);
    const auto pid = stored ? lookup(plan.sm.cell_pid, *stored) : std::nullopt;
    if (plan.kept(cell)) {
      if (!pid) throw NotLocal{fmt::format("kept cell {} has no stored collector", cell.value())};
      out.cell[cell] = *pid;
      out.replaced_cells.erase(*pid);
      for (const auto& of : p.analysis.body(cell).faces)
        if (const auto fp = plan.stored_face_pid(of.face)) out.face[of.face] = *fp, out.replaced_faces.erase(*fp);
    }
  }
  for (vt::ABodyId cell : cells) {
    if (plan.kept(cell)) continue;
    const auto stored = lookup(plan.c.cells, cell);
    const auto pid = plan.c.by_index && stored ? lookup(plan.sm.cell_pid, *stored) : std::nullopt;
    out.cell[cell] = pid ? *pid : next_cell++;
  }
  for (const auto& [f, quads] : meshed.faces) {
    const auto pid = plan.c.by_index ? plan.stored_face_pid(f) : std::nullopt;
    out.face[f] = pid && out.replaced_faces.count(*pid) ? *pid : next_face++;
  }
  return out;
}

/// §5.4: mesh.bdf spliced: the re-meshed cells' collectors replaced, their new nodes added.
io::BdfSpliceStats splice_volume(const StoredRun& stored, io::RunFolder& run, const hexmesh::CellMeshes& cm, const Frozen& fz,
                                 const Pids& pids, const vt::MeshAttributes& attrs) {
  io::BdfSplice sp;
  sp.drop_emptied_properties = true;  // a stored cell that is no cell of the variant
  sp.replaced_pids = pids.replaced_cells;
  // The re-meshed cells' collectors, their comments as vtmesh mesh writes them (the residual
  // cells' CPYRAM and CTETRA cards go with their collector like the sweeps' CHEXA).
  for (const auto& s : attrs.sweeps)
    if (std::find(cm.cells.begin(), cm.cells.end(), s.cell) != cm.cells.end()) {
      sp.replaced_pids.insert(pids.cell.at(s.cell));
      sp.properties.push_back({pids.cell.at(s.cell), "PSOLID", fmt::format("cell {} ({})", s.cell.value(), s.reasoner)});
    }
  for (vt::ABodyId r : attrs.residual)
    if (std::find(cm.cells.begin(), cm.cells.end(), r) != cm.cells.end()) {
      sp.replaced_pids.insert(pids.cell.at(r));
      sp.properties.push_back({pids.cell.at(r), "PSOLID", fmt::format("cell {} (residual)", r.value())});
    }
  for (const hexmesh::Node& n : cm.volume.nodes)
    if (n.id >= fz.numbering.first_node) sp.replacement.nodes.push_back(n);
  for (hexmesh::Element e : cm.volume.elements) {
    e.property = pids.cell.at(cm.cells[e.property - 1]);
    sp.replacement.elements.push_back(e);
  }
  return io::splice_bdf(stored.folder / "mesh.bdf", run.file("mesh.bdf"), sp);
}

/// interfaces.bdf spliced: the faces meshed now in their collectors, their quads numbered
/// above the deck's largest element id.
void splice_faces(const StoredRun& stored, io::RunFolder& run, const hexmesh::CellMeshes& cm, const Frozen& fz, const Pids& pids,
                  const io::BdfDeck& faces) {
  io::BdfSplice sp;
  sp.drop_emptied_properties = true;
  sp.replaced_pids = pids.replaced_faces;
  std::uint32_t next = max_element_id(faces.mesh) + 1;
  std::set<std::uint32_t> used;
  for (const auto& [f, quads] : cm.faces) {
    const std::uint32_t pid = pids.face.at(f);
    sp.replaced_pids.insert(pid);
    sp.properties.push_back({pid, "PSHELL", fmt::format("face {}", f.value())});
    for (const auto& q : quads) {
      hexmesh::Element e;
      e.id = next++;
      e.type = hexmesh::ElementType::Quad4;
      e.property = pid;
      std::copy(q.begin(), q.end(), e.nodes.begin());
      used.insert(q.begin(), q.end());
      sp.replacement.elements.push_back(e);
    }
  }
  for (const hexmesh::Node& n : cm.volume.nodes)
    if (n.id >= fz.numbering.first_node && used.count(n.id)) sp.replacement.nodes.push_back(n);
  io::splice_bdf(stored.folder / "interfaces.bdf", run.file("interfaces.bdf"), sp);
}

/// The whole spliced mesh as the meshers give theirs, for the self-check and the report:
/// cells in the order of the sweeps, properties renumbered 1..n in that order (`dense`);
/// `owners` maps the decks' property ids to cells and faces.
struct Whole {
  hexmesh::CellMeshes dense;
  OwnerOfPid cell_owners, face_owners;
  std::vector<std::uint32_t> pid;  // deck property id of dense.cells[i]
};

Whole whole_mesh(const io::BdfDeck& volume, const io::BdfDeck& old_faces, const hexmesh::CellMeshes& meshed, const Pids& pids,
                 const vt::MeshAttributes& attrs) {
  Whole w;
  std::map<std::uint32_t, std::uint32_t> dense_of;
  std::vector<vt::ABodyId> cells;  // mesh_report's order: the sweeps, then the residual cells
  for (const auto& s : attrs.sweeps) cells.push_back(s.cell);
  cells.insert(cells.end(), attrs.residual.begin(), attrs.residual.end());
  for (vt::ABodyId cell : cells) {
    const std::uint32_t pid = pids.cell.at(cell);
    dense_of[pid] = static_cast<std::uint32_t>(w.dense.cells.size() + 1);
    w.dense.cells.push_back(cell);
    w.pid.push_back(pid);
    w.cell_owners[pid] = cell.value();
  }
  for (const auto& [f, pid] : pids.face) w.face_owners[pid] = f.value();
  w.dense.volume = volume.mesh;
  for (hexmesh::Element& e : w.dense.volume.elements) {
    const auto it = dense_of.find(e.property);
    VTM_REQUIRE(it != dense_of.end(), fmt::format("update: element {} of the spliced deck has property {} of no cell", e.id, e.property));
    e.property = it->second;
  }
  // The face meshes (for the check's messages): the kept collectors of the old interfaces.bdf
  // and the faces meshed now.
  std::map<std::uint32_t, std::vector<std::array<std::uint32_t, 4>>> quads;
  for (const hexmesh::Element& e : old_faces.mesh.elements)
    if (!pids.replaced_faces.count(e.property)) quads[e.property].push_back({e.nodes[0], e.nodes[1], e.nodes[2], e.nodes[3]});
  for (const auto& [f, q] : meshed.faces) quads[pids.face.at(f)] = q;
  for (const auto& [pid, f] : w.face_owners) w.dense.faces.push_back({vt::AFaceId(f), quads[pid]});
  std::uint32_t max_node = 0;
  for (const hexmesh::Node& n : w.dense.volume.nodes) max_node = std::max(max_node, n.id);
  std::vector<kernel::Vec3> point(max_node + 1);  // read_bdf guarantees every element node exists
  for (const hexmesh::Node& n : w.dense.volume.nodes) point[n.id] = n.point;
  for (const hexmesh::Element& e : w.dense.volume.elements) {
    std::vector<kernel::Vec3> c;
    for (int k = 0; k < hexmesh::node_count(e.type); ++k) c.push_back(point[e.nodes[k]]);
    w.dense.scaled_jacobian.push_back(hexmesh::scaled_jacobian(e.type, c));
  }
  return w;
}

}  // namespace

int mesh_afresh(const CommandLine& variant, io::RunFolder& run, const StoredRun& stored, Pipeline& p,
                const vt::DesignClassification& dc, const std::string& why, Progress& progress,
                std::chrono::steady_clock::time_point t0, bool fresh_decomposition) {
  solve_recipe(variant, p, &progress);
  progress.stage(fmt::format("meshing all {} cells afresh", p.decomposition.sweeps.size()));
  const auto t_mesh0 = std::chrono::steady_clock::now();
  const vt::Translator tr(p.model, p.analysis);
  const vt::MeshAttributes attrs = p.recipe.attributes(p.decomposition);
  // §5.3: new ids above the stored run's largest, so that no id of RUN/previous is reused.
  const StoredMesh sm = stored_mesh(stored.cds);
  hexmesh::MeshNumbering numbering;
  numbering.first_node = sm.max_node + 1;
  numbering.first_element = sm.max_element + 1;
  auto meshed = hexmesh::mesh_cells(p.analysis, tr, attrs, numbering);
  if (!meshed && meshed.error().code == "residual" && !fresh_decomposition) {
    // A residual superset the carried decomposition made (invalid cells merged, §4.4) that
    // the filler refuses: the variant decomposed afresh, as `vtmesh mesh` would.
    decompose_built(p, &progress);
    return mesh_afresh(variant, run, stored, p, dc,
                       why + "; the carried decomposition's residual cell cannot be filled (" + meshed.error().message +
                           "), so the variant is decomposed afresh",
                       progress, t0, true);
  }
  if (!meshed) throw InputError(variant.model + ": meshing the variant: " + meshed.error().message);
  vt::Cds base = stored.cds;  // §4.2: the design entities keep their ids
  vt::update_design(base, p.model, dc);
  UpdateRecord record{stored.folder, {}, std::move(base)};
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  for (vt::ABodyId c : meshed.value().cells) cells.push_back(c.value());
  record.report["update"] = {{"from", stored.cds.source_hash},
                             {"correspondence", nlohmann::ordered_json()},
                             {"decomposition", nlohmann::ordered_json()},
                             {"classification", classification_json(dc, nullptr, nullptr, 0)},
                             {"cells_meshed", meshed.value().cells.size()},
                             {"remeshed_cells", cells},
                             {"elements_kept", 0},
                             {"elements_removed", stored_elements(stored.cds)},
                             {"elements_added", meshed.value().volume.elements.size()},
                             {"fallback", why}};
  std::optional<io::RunFolder> keep;
  const int rc = write_verified_run(variant, run, keep, {p, attrs, meshed.value(), seconds_since(t_mesh0), t0, &record}, progress);
  std::cerr << fmt::format("vtmesh: {}: meshed afresh: {}\n", variant.run, why);
  if (variant.json) std::cout << record.report["update"].dump(2) << "\n";
  return rc;
}

namespace {

/// The stored run's decks, read side by side: the frozen faces' quads (interfaces.bdf) and
/// the nodes' ids and coordinates as written (mesh.bdf).
struct StoredDecks {
  io::BdfDeck volume, faces;
};

StoredDecks read_decks(const StoredRun& stored) {
  auto faces = std::async(std::launch::async, [&] { return io::read_bdf(stored.folder / "interfaces.bdf"); });
  StoredDecks d;
  d.volume = io::read_bdf(stored.folder / "mesh.bdf");
  d.faces = faces.get();
  return d;
}

/// One try of the local update with the region plan.remesh: RUN.tmp written and committed.
/// Throws NotLocal when it cannot be done with this region.
int write_local(const CommandLine& variant, io::RunFolder& run, const StoredRun& stored, const StoredDecks& decks, Plan& plan,
                const std::string& grown, Progress& progress, std::chrono::steady_clock::time_point t0) {
  const io::BdfDeck &old_volume = decks.volume, &old_faces = decks.faces;
  Pipeline& p = plan.p;
  const Correspondence& c = plan.c;
  const auto t_recipe0 = std::chrono::steady_clock::now();
  Frozen fz;
  for (;;) {
    p.recipe = local_recipe(variant, plan, progress);
    fz = frozen_faces(plan, old_volume, old_faces);
    const std::set<vt::ABodyId> misfits = misfit_walls(plan, p.recipe.attributes(p.decomposition), fz);
    if (misfits.empty()) break;
    std::string cells;
    for (vt::ABodyId cell : misfits) cells += (cells.empty() ? "" : ", ") + std::to_string(cell.value()), plan.remesh.insert(cell);
    progress.finish();
    std::cerr << fmt::format("vtmesh: {}: re-meshing cells {} too: a re-meshed neighbour's layers do not meet their wall meshes\n",
                             variant.run, cells);
  }
  p.recipe_s = seconds_since(t_recipe0);
  progress.stage(fmt::format("re-meshing {} of {} cells", plan.remesh.size(), plan.cells().size()));
  const auto t_mesh0 = std::chrono::steady_clock::now();
  const vt::Translator tr(p.model, p.analysis);
  const vt::MeshAttributes attrs = p.recipe.attributes(p.decomposition);
  auto meshed = plan.remesh.empty() ? Expected<hexmesh::CellMeshes>(hexmesh::CellMeshes{})
                                    : hexmesh::mesh_cells(p.analysis, tr, attrs, fz.numbering, fz.selection);
  if (!meshed) throw NotLocal{"the re-meshed cells cannot be meshed against their frozen neighbours: " + meshed.error().message, true};
  const double mesh_s = seconds_since(t_mesh0);
  const Pids pids = assign_pids(plan, meshed.value());
  // §5.4: the decks spliced into RUN.tmp, then the whole mesh read back and checked.
  progress.stage("splicing mesh.bdf and interfaces.bdf");
  const auto t_write0 = std::chrono::steady_clock::now();
  run.start();
  copy_previous(run, stored.folder);
  auto faces_spliced = std::async(std::launch::async, [&] { splice_faces(stored, run, meshed.value(), fz, pids, old_faces); });
  const io::BdfSpliceStats stats = splice_volume(stored, run, meshed.value(), fz, pids, attrs);
  faces_spliced.get();
  const io::BdfDeck new_volume = io::read_bdf(run.file("mesh.bdf"));  // the check reads the deck as written
  const Whole whole = whole_mesh(new_volume, old_faces, meshed.value(), pids, attrs);
  // The rest of the run is written on a second thread while the spliced deck is checked here
  // (as `vtmesh mesh` does): neither reads what the other writes.
  nlohmann::ordered_json report;
  auto files = std::async(std::launch::async, [&] {
    std::vector<std::int64_t> cell_id;
    for (const auto& e : whole.dense.volume.elements) cell_id.push_back(whole.dense.cells[e.property - 1].value());
    io::write_vtu(run.file("mesh.vtu"), new_volume.mesh, {{"scaled_jacobian", whole.dense.scaled_jacobian}}, {{"cell_id", cell_id}});
    std::vector<std::array<std::uint32_t, 3>> tris;
    for (const auto& tri : p.model.triangles()) tris.push_back(tri.v);
    io::write_stl(run.file("model.stl"), p.model.points(), tris);
    vt::Cds cds = updated_cds(stored.cds, p, c.by_index, plan.design);
    store_mesh(cds, new_volume.mesh, whole.cell_owners, io::read_bdf(run.file("interfaces.bdf")).mesh, whole.face_owners, attrs);
    cds.files = {{"interfaces.bdf", io::file_hash(run.file("interfaces.bdf"))}, {"mesh.bdf", io::file_hash(run.file("mesh.bdf"))}};
    io::write_cds(run.file("cds.sqlite"), cds);
    const hexmesh::QualitySummary q = hex_quality(whole.dense);
    report = mesh_report(variant, p, whole.dense, attrs, q, nullptr);
    for (std::size_t i = 0; i < report["cells"].size(); ++i) report["cells"][i]["property_id"] = whole.pid[i];
    nlohmann::ordered_json cells = nlohmann::ordered_json::array();
    for (vt::ABodyId cell : meshed.value().cells) cells.push_back(cell.value());
    report["update"] = {{"from", stored.cds.source_hash},
                        {"correspondence", c.by_index ? "by index" : "by geometry"},
                        {"decomposition", c.decomposition},
                        {"classification", plan.classification},
                        {"cells_meshed", meshed.value().cells.size()},
                        {"remeshed_cells", cells},
                        {"elements_kept", stats.kept_elements},
                        {"elements_removed", stats.removed_elements},
                        {"elements_added", stats.added_elements},
                        {"region_grown", grown.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(grown)},
                        {"fallback", nlohmann::ordered_json()}};
    write_json(run.file("report.json"), report);
  });
  progress.stage(fmt::format("checking {} hexes", whole.dense.volume.elements.size()));
  MeshVerdict verdict;
  try {
    hexmesh::ReferenceSurface ref{p.model.points(), {}};
    for (const auto& tri : p.model.triangles()) ref.triangles.push_back(tri.v);
    verdict = verify_mesh(whole.dense, ref, [&p](vt::AFaceId f) { return face_label(p.model, p.analysis, f); });
    files.get();  // rethrows what writing threw
  } catch (...) {
    if (files.valid()) files.wait();
    throw;
  }
  if (!verdict.valid()) {
    run.abandon();
    throw NotLocal{"the spliced mesh fails its self-check:\n" + verdict.message, true};
  }
  write_json(run.file("timings.json"), {{"total_s", seconds_since(t0)}, {"brep_s", p.brep_s}, {"decompose_s", p.decompose_s},
                                        {"recipe_s", p.recipe_s}, {"mesh_s", mesh_s}, {"check_s", verdict.seconds},
                                        {"write_s", seconds_since(t_write0)}});
  run.commit();
  progress.finish();
  if (variant.json) {
    std::cout << report["update"].dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{}: updated {}: {} of {} cells re-meshed; {} elements kept, {} removed, {} added\n", variant.model,
                           variant.run, meshed.value().cells.size(), plan.cells().size(), stats.kept_elements,
                           stats.removed_elements, stats.added_elements);
  return 0;
}

/// The ring of cells around the region: every swept cell sharing a vertex with it.
std::set<vt::ABodyId> ring(const Pipeline& p, const std::set<vt::ABodyId>& region) {
  std::set<vt::AVertexId> touched;
  for (vt::ABodyId c : region)
    for (vt::AVertexId v : vertices_of(p.analysis, c)) touched.insert(v);
  std::set<vt::ABodyId> out;
  for (const auto& s : p.decomposition.sweeps)
    if (!region.count(s.cell))
      for (vt::AVertexId v : vertices_of(p.analysis, s.cell))
        if (touched.count(v)) {
          out.insert(s.cell);
          break;
        }
  return out;
}

}  // namespace

int report_no_change(const CommandLine& variant, const StoredRun& stored, Progress& progress) {
  progress.finish();
  if (variant.json)
    std::cout << nlohmann::ordered_json({{"from", stored.cds.source_hash}, {"changed", false}, {"cells_meshed", 0},
                                         {"remeshed_cells", nlohmann::ordered_json::array()},
                                         {"elements_kept", stored_elements(stored.cds)}, {"elements_removed", 0},
                                         {"elements_added", 0}, {"fallback", nullptr}})
                     .dump(2)
              << "\n";
  else std::cout << fmt::format("{}: no change; {} left as it was\n", variant.model, variant.run);
  return 0;
}

int update_locally(const CommandLine& variant, io::RunFolder& run, const StoredRun& stored, const vt::AnalysisTopology& before,
                   const Correspondence& c, const vt::DesignClassification& dc, Pipeline& p, Progress& progress,
                   std::chrono::steady_clock::time_point t0) {
  const double tol = unchanged_tolerance(p.model);
  const StoredMesh sm = stored_mesh(stored.cds);
  const std::vector<reasoners::SweepPlan> stored_sweeps = reasoners::load_sweeps(stored.cds);
  auto fates = cell_fates(before, stored_sweeps, p.analysis, p.decomposition, c, tol);
  mark_recipe_drift(variant, p, c, sm, fates);
  add_residual_fates(before, stored_sweeps, p.analysis, p.decomposition, c, tol, fates);
  const nlohmann::ordered_json classification = classification_json(dc, &fates, &c, sm.cell_pid.size());
  Plan plan{p, c, sm, classification, dc, {}};
  for (const CellFate& f : fates)
    if (!f.kept()) plan.remesh.insert(f.cell);
  const bool same_cells = c.by_index && sm.cell_pid.size() == p.decomposition.sweeps.size() + p.decomposition.residual.size();
  if (plan.remesh.empty() && same_cells && p.source.source_hash == stored.cds.source_hash)
    return report_no_change(variant, stored, progress);
  const StoredDecks decks = read_decks(stored);  // once: every try of the region reads them
  std::string grown;
  for (;;) {
    try {
      return write_local(variant, run, stored, decks, plan, grown, progress, t0);
    } catch (const NotLocal& n) {
      run.abandon();
      progress.finish();
      const std::set<vt::ABodyId> more = n.grow ? ring(p, plan.remesh) : std::set<vt::ABodyId>{};
      if (more.empty()) return mesh_afresh(variant, run, stored, p, dc, n.why, progress, t0);
      std::string cells;
      for (vt::ABodyId cell : more) cells += (cells.empty() ? "" : ", ") + std::to_string(cell.value()), plan.remesh.insert(cell);
      const std::string first_line = n.why.substr(0, n.why.find('\n'));
      grown += (grown.empty() ? "" : "; ") + fmt::format("cells {} joined: {}", cells, first_line);
      std::cerr << fmt::format("vtmesh: {}: re-meshing a ring of cells more ({}): {}\n", variant.run, cells, first_line);
    }
  }
}

}  // namespace vtm::app
