// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/mesh_command.h"
#include "app/pipeline.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <nlohmann/json.hpp>

#include "hexmesh/cell_mesher.h"
#include "hexmesh/quality.h"
#include "io/bdf.h"
#include "io/cds_store.h"
#include "io/openscad.h"
#include "io/stl.h"
#include "io/vtu.h"
#include "kernel/build_model.h"
#include "kernel/error.h"
#include "reasoners/decompose.h"
#include "reasoners/recipe.h"
#include "reasoners/strategy_cds.h"
#include "vt/analysis_cds.h"

namespace vtm::app {
namespace {

namespace fs = std::filesystem;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Writes into a fresh folder beside `run`, then puts it in place of `run`.
class RunFolder {
 public:
  explicit RunFolder(const fs::path& run) : run_(fs::absolute(run)) {
    tmp_ = run_.parent_path() / (run_.filename().string() + ".tmp");
    std::error_code ec;
    fs::remove_all(tmp_, ec);
    if (!fs::create_directories(tmp_, ec) || ec) throw IoError("cannot create the folder " + tmp_.string());
  }
  ~RunFolder() {
    std::error_code ec;
    if (!committed_) fs::remove_all(tmp_, ec);
  }
  fs::path file(const std::string& name) const { return tmp_ / name; }
  void commit() {
    std::error_code ec;
    const fs::path old = run_.parent_path() / (run_.filename().string() + ".old");
    fs::remove_all(old, ec);
    if (fs::exists(run_)) fs::rename(run_, old);
    fs::rename(tmp_, run_);
    fs::remove_all(old, ec);
    committed_ = true;
  }

 private:
  fs::path run_, tmp_;
  bool committed_ = false;
};

}  // namespace

int run_mesh(const CommandLine& cl) {
  if (cl.run.empty()) throw InputError("vtmesh mesh: -o RUN is required");
  const auto t0 = std::chrono::steady_clock::now();
  Progress progress = Progress::on_terminal(7);
  const Pipeline p = run_pipeline(cl, &progress);
  const kernel::Model& m = p.model;
  const vt::AnalysisTopology& t = p.analysis;
  const reasoners::Decomposition& d = p.decomposition;
  if (!d.residual.empty()) {
    progress.finish();
    std::string cells;
    for (vt::ABodyId b : d.residual) cells += (cells.empty() ? "" : ", ") + std::to_string(b.value());
    std::string why;
    for (const std::string& n : d.notes) why += "\n  " + n;
    throw InputError(cl.model + ": no hex-meshing strategy for residual cell(s) " + cells +
                     "; refusing to write a mesh with holes in it (meshing residual cells is not supported yet)" + why);
  }
  const vt::MeshAttributes attrs = p.recipe.attributes(d);
  progress.stage(fmt::format("meshing {} cells", attrs.sweeps.size()));
  const auto t_mesh0 = std::chrono::steady_clock::now();
  const vt::Translator tr(m, t);
  const auto meshed = hexmesh::mesh_cells(t, tr, attrs);
  if (!meshed) throw InputError(cl.model + ": meshing: " + meshed.error().message);
  const hexmesh::CellMeshes& cm = meshed.value();
  const double t_mesh = since(t_mesh0);

  progress.stage(fmt::format("writing mesh.bdf ({} hexes)", cm.volume.elements.size()));
  RunFolder run(cl.run);
  // mesh.bdf: one PSOLID per analysis cell (the mesh collectors of §5).
  std::vector<io::BdfProperty> props;
  for (std::size_t i = 0; i < cm.cells.size(); ++i)
    props.push_back({static_cast<std::uint32_t>(i + 1), "PSOLID",
                     fmt::format("cell {} ({})", cm.cells[i].value(), attrs.sweeps[i].reasoner)});
  // mesh.vtu (VTK's writer, io/vtu.h) is written on a second thread while the decks are
  // written here: on two cores its time leaves the total. Separate files: same bytes.
  std::vector<std::int64_t> cell_id;
  for (const auto& e : cm.volume.elements) cell_id.push_back(cm.cells[e.property - 1].value());
  auto vtu = std::async(std::launch::async, [&] {
    io::write_vtu(run.file("mesh.vtu"), cm.volume, {{"scaled_jacobian", cm.scaled_jacobian}}, {{"cell_id", cell_id}});
  });
  io::write_bdf(run.file("mesh.bdf"), cm.volume, props);
  // interfaces.bdf: the face meshes, one PID per face.
  hexmesh::Mesh faces;
  faces.nodes = cm.volume.nodes;
  std::vector<io::BdfProperty> fprops;
  for (std::size_t i = 0; i < cm.faces.size(); ++i) {
    const auto pid = static_cast<std::uint32_t>(i + 1);
    fprops.push_back({pid, "PSHELL", fmt::format("face {}", cm.faces[i].first.value())});
    for (const auto& q : cm.faces[i].second) {
      hexmesh::Element e;
      e.id = static_cast<std::uint32_t>(faces.elements.size() + 1);
      e.type = hexmesh::ElementType::Quad4;
      e.property = pid;
      std::copy(q.begin(), q.end(), e.nodes.begin());
      faces.elements.push_back(e);
    }
  }
  progress.stage("writing interfaces.bdf");
  io::write_bdf(run.file("interfaces.bdf"), faces, fprops);
  progress.stage("writing mesh.vtu, model.stl, cds.sqlite");
  vtu.get();  // rethrows what write_vtu threw
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (const auto& tri : m.triangles()) tris.push_back(tri.v);
  io::write_stl(run.file("model.stl"), m.points(), tris);
  io::write_cds(run.file("cds.sqlite"), pipeline_cds(p));

  nlohmann::ordered_json report;
  report["model"] = cl.model;
  report["elements"] = {{"CHEXA", cm.volume.elements.size()}, {"CPENTA", 0}, {"CPYRAM", 0}, {"CTETRA", 0}};
  report["nodes"] = cm.volume.nodes.size();
  report["cells"] = nlohmann::ordered_json::array();
  std::vector<std::size_t> per(cm.cells.size(), 0);
  for (const auto& e : cm.volume.elements) ++per[e.property - 1];
  for (std::size_t i = 0; i < cm.cells.size(); ++i)
    report["cells"].push_back({{"id", cm.cells[i].value()}, {"name", fmt::format("cell {}", cm.cells[i].value())},
                               {"strategy", "sweep"}, {"reasoner", attrs.sweeps[i].reasoner},
                               {"property_id", i + 1}, {"elements", per[i]}});
  const auto q = hexmesh::summarize(cm.scaled_jacobian);
  // The distribution: 20 equal bins over [-1, 1] (the last ten hold every valid hex).
  report["quality"] = {{"scaled_jacobian_min", q.min}, {"scaled_jacobian_mean", q.mean}, {"scaled_jacobian_p05", q.p05},
                       {"scaled_jacobian_histogram", {{"from", -1}, {"to", 1}, {"counts", q.histogram}}}};
  report["timings_s"] = {{"total", since(t0)}, {"brep", p.brep_s}, {"decompose", p.decompose_s}, {"recipe", p.recipe_s}, {"mesh", t_mesh}};
  std::ofstream(run.file("report.json")) << report.dump(2) << "\n";
  run.commit();
  progress.finish();
  std::cout << fmt::format("{}: {} cells, {} hexes, {} nodes, scaled Jacobian min {:.3f} mean {:.3f}; written to {}\n",
                           cl.model, cm.cells.size(), cm.volume.elements.size(), cm.volume.nodes.size(), q.min, q.mean,
                           cl.run);
  return 0;
}

}  // namespace vtm::app
