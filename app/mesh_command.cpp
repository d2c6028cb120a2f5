// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/mesh_command.h"
#include "app/cell_labels.h"
#include "app/mesh_cds.h"
#include "app/mesh_size.h"
#include "app/mesh_verification.h"
#include "app/pipeline.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "hexmesh/cell_mesher.h"
#include "hexmesh/quality.h"
#include "io/atomic_write.h"
#include "io/bdf.h"
#include "io/cds_store.h"
#include "io/file_hash.h"
#include "io/openscad.h"
#include "io/run_folder.h"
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

/// The files of a mesh run (io/run_folder.h: nothing else may be in a run folder), and
/// mesh.png, the picture `vtmesh render RUN` writes into it by default.
const std::set<std::string> kRunFiles = {"mesh.bdf",    "interfaces.bdf", "mesh.vtu",     "model.stl",
                                         "cds.sqlite",  "report.json",    "timings.json", "mesh.png"};


/// interfaces.bdf: the face meshes, one PSHELL per face, with only the GRIDs their quads use
/// (under the ids they have in mesh.bdf).
hexmesh::Mesh interface_mesh(const hexmesh::CellMeshes& cm, std::vector<io::BdfProperty>& props) {
  hexmesh::Mesh faces;
  std::uint32_t max_node = 0;  // ids need not be 1..n (an update's fallback numbers above the old ones)
  for (const hexmesh::Node& n : cm.volume.nodes) max_node = std::max(max_node, n.id);
  std::vector<bool> used(max_node + 1, false);
  for (std::size_t i = 0; i < cm.faces.size(); ++i) {
    const auto pid = static_cast<std::uint32_t>(i + 1);
    props.push_back({pid, "PSHELL", fmt::format("face {}", cm.faces[i].first.value())});
    for (const auto& q : cm.faces[i].second) {
      hexmesh::Element e;
      e.id = static_cast<std::uint32_t>(faces.elements.size() + 1);
      e.type = hexmesh::ElementType::Quad4;
      e.property = pid;
      std::copy(q.begin(), q.end(), e.nodes.begin());
      for (std::uint32_t n : q) used[n] = true;
      faces.elements.push_back(e);
    }
  }
  for (const hexmesh::Node& n : cm.volume.nodes)
    if (used[n.id]) faces.nodes.push_back(n);
  return faces;
}

}  // namespace

void write_json(const std::filesystem::path& file, const nlohmann::ordered_json& j) {
  io::write_text_atomically(file, j.dump(2) + "\n", "vtmesh mesh");
}

namespace {

/// The strategy of the i-th meshed cell of a whole mesh (the sweeps first, then the residual
/// cells): its sweep's reasoner, or "residual".
std::string cell_strategy(const vt::MeshAttributes& attrs, std::size_t i) {
  return i < attrs.sweeps.size() ? attrs.sweeps[i].reasoner : "residual";
}

/// A residual cell's figures for report.json (§3.5): its pyramids and tets and their quality
/// (pyramids: scaled Jacobian; tets: radius ratio 3 r_in / r_circ and smallest dihedral angle).
struct ResidualFigures {
  std::size_t pyramids = 0, tets = 0;
  double pyramid_min = 1, ratio_min = 1, ratio_sum = 0, dihedral_min = 180;

  void add_tet(const std::array<kernel::Vec3, 4>& c) {
    const double r = hexmesh::tet_radius_ratio(c);
    ++tets, ratio_sum += r, ratio_min = std::min(ratio_min, r), dihedral_min = std::min(dihedral_min, hexmesh::tet_min_dihedral(c));
  }
  nlohmann::ordered_json json() const {
    return {{"pyramids", pyramids}, {"tets", tets}, {"pyramid_scaled_jacobian_min", pyramids ? pyramid_min : 0.0},
            {"tet_radius_ratio_min", tets ? ratio_min : 0.0}, {"tet_radius_ratio_mean", tets ? ratio_sum / tets : 0.0},
            {"tet_min_dihedral_deg", tets ? dihedral_min : 0.0}};
  }
};

}  // namespace

hexmesh::QualitySummary hex_quality(const hexmesh::CellMeshes& cm) {
  std::vector<double> sj;
  sj.reserve(cm.scaled_jacobian.size());
  for (std::size_t k = 0; k < cm.volume.elements.size(); ++k)
    if (cm.volume.elements[k].type == hexmesh::ElementType::Hex8) sj.push_back(cm.scaled_jacobian[k]);
  return hexmesh::summarize(std::move(sj));
}

nlohmann::ordered_json mesh_report(const CommandLine& cl, const Pipeline& p, const hexmesh::CellMeshes& cm,
                                   const vt::MeshAttributes& attrs, const hexmesh::QualitySummary& q,
                                   const MeshVerdict* check) {
  nlohmann::ordered_json report;
  report["model"] = cl.model;
  report["size"] = {{"used", p.recipe.size}, {"from", cl.size > 0 ? "--size" : p.coarse_default > 0 ? "finer than the default" : "default"}};
  if (p.coarse_default > 0) report["size"].update({{"default", p.coarse_default}, {"too_coarse_for", p.coarse_face}});
  report["reasoners"] = p.decomposition.sequence;
  using hexmesh::ElementType;
  std::map<ElementType, std::size_t> count;
  for (const hexmesh::Element& e : cm.volume.elements) ++count[e.type];
  // One pass for the volumes and the residual cells' figures.
  double volume = 0, hex_volume = 0;
  std::vector<ResidualFigures> residual(cm.cells.size());
  {
    std::vector<kernel::Vec3> point(cm.volume.nodes.empty() ? 1 : cm.volume.nodes.back().id + 1);
    for (const hexmesh::Node& n : cm.volume.nodes) point[n.id] = n.point;
    for (std::size_t k = 0; k < cm.volume.elements.size(); ++k) {
      const hexmesh::Element& e = cm.volume.elements[k];
      std::vector<kernel::Vec3> c;
      for (int i = 0; i < hexmesh::node_count(e.type); ++i) c.push_back(point[e.nodes[i]]);
      const double v = hexmesh::signed_volume(e.type, c);
      volume += v;
      if (e.type == ElementType::Hex8) hex_volume += v;
      ResidualFigures& f = residual[e.property - 1];
      if (e.type == ElementType::Pyramid5) ++f.pyramids, f.pyramid_min = std::min(f.pyramid_min, cm.scaled_jacobian[k]);
      if (e.type == ElementType::Tet4) f.add_tet({c[0], c[1], c[2], c[3]});
    }
  }
  report["elements"] = {{"CHEXA", count[ElementType::Hex8]}, {"CPENTA", count[ElementType::Wedge6]},
                        {"CPYRAM", count[ElementType::Pyramid5]}, {"CTETRA", count[ElementType::Tet4]}};
  // The hex share (§3.5: hex-dominant), by element count and by volume.
  report["hex_share"] = {{"by_count", cm.volume.elements.empty() ? 0.0 : double(count[ElementType::Hex8]) / cm.volume.elements.size()},
                         {"by_volume", volume > 0 ? hex_volume / volume : 0.0}};
  report["nodes"] = cm.volume.nodes.size();
  report["cells"] = nlohmann::ordered_json::array();
  std::vector<std::size_t> per(cm.cells.size(), 0);
  for (const auto& e : cm.volume.elements) ++per[e.property - 1];
  for (std::size_t i = 0; i < cm.cells.size(); ++i) {
    const bool swept = i < attrs.sweeps.size();
    nlohmann::ordered_json c = {{"id", cm.cells[i].value()}, {"name", fmt::format("cell {}", cm.cells[i].value())},
                                {"strategy", swept ? "sweep" : "residual"}, {"reasoner", swept ? attrs.sweeps[i].reasoner : ""},
                                {"property_id", i + 1}, {"elements", per[i]}};
    if (!swept) c["quality"] = residual[i].json();
    report["cells"].push_back(std::move(c));
  }
  // The distribution: 20 equal bins over [-1, 1] (the last ten hold every valid hex).
  report["quality"] = {{"scaled_jacobian_min", q.min}, {"scaled_jacobian_mean", q.mean}, {"scaled_jacobian_p05", q.p05},
                       {"scaled_jacobian_histogram", {{"from", -1}, {"to", 1}, {"counts", q.histogram}}}};
  if (check) report["check"] = verdict_json(*check);
  return report;
}

namespace {

/// Every file of the run but timings.json, into the open run folder (`check`: see mesh_report).
/// `progress` may be null (the files written on a thread of their own).
void write_run(io::RunFolder& run, const CommandLine& cl, const Pipeline& p, const hexmesh::CellMeshes& cm,
               const vt::MeshAttributes& attrs, const hexmesh::QualitySummary& q, Progress* progress,
               const MeshVerdict* check = nullptr, const UpdateRecord* update = nullptr) {
  if (update) copy_previous(run, update->previous);
  if (progress) progress->stage(fmt::format("writing mesh.bdf ({} hexes)", cm.volume.elements.size()));
  // mesh.bdf: one PSOLID per analysis cell (the mesh collectors of §5).
  std::vector<io::BdfProperty> props;
  for (std::size_t i = 0; i < cm.cells.size(); ++i)
    props.push_back({static_cast<std::uint32_t>(i + 1), "PSOLID",
                     fmt::format("cell {} ({})", cm.cells[i].value(), cell_strategy(attrs, i))});
  // mesh.vtu (VTK's writer, io/vtu.h) is written on a second thread while the decks are
  // written here: on two cores its time leaves the total. Separate files: same bytes.
  std::vector<std::int64_t> cell_id;
  for (const auto& e : cm.volume.elements) cell_id.push_back(cm.cells[e.property - 1].value());
  auto vtu = std::async(std::launch::async, [&] {
    io::write_vtu(run.file("mesh.vtu"), cm.volume, {{"scaled_jacobian", cm.scaled_jacobian}}, {{"cell_id", cell_id}});
  });
  io::write_bdf(run.file("mesh.bdf"), cm.volume, props);
  if (progress) progress->stage("writing interfaces.bdf");
  std::vector<io::BdfProperty> fprops;
  const hexmesh::Mesh faces = interface_mesh(cm, fprops);
  io::write_bdf(run.file("interfaces.bdf"), faces, fprops);
  if (progress) progress->stage("writing mesh.vtu, model.stl, cds.sqlite");
  vtu.get();  // rethrows what write_vtu threw
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (const auto& tri : p.model.triangles()) tris.push_back(tri.v);
  io::write_stl(run.file("model.stl"), p.model.points(), tris);
  vt::Cds cds = update ? record_pipeline(update->base, p) : pipeline_cds(p);
  store_mesh(cds, cm.volume, cell_owners(cm), faces, face_owners(cm), attrs);
  cds.files = {{"interfaces.bdf", io::file_hash(run.file("interfaces.bdf"))}, {"mesh.bdf", io::file_hash(run.file("mesh.bdf"))}};
  io::write_cds(run.file("cds.sqlite"), cds);
  nlohmann::ordered_json report = mesh_report(cl, p, cm, attrs, q, check);
  if (update) report.update(update->report);
  write_json(run.file("report.json"), report);
}

/// The refusal of a model whose residual cells (no hex-meshing strategy) cannot be filled with
/// pyramids and tets: what the filler said, the region no strategy covers, cell by cell.
[[noreturn]] void refuse_residual(const CommandLine& cl, const Pipeline& p, const Diagnostic& d) {
  std::string cells;
  for (vt::ABodyId b : p.decomposition.residual) cells += "\n  " + cell_region(p.model, p.analysis, b);
  std::string why;
  for (const std::string& n : p.decomposition.notes) why += "\n  note: " + n;
  throw InputError(cl.model + ": " + d.message + "; refusing to write a mesh with holes in it. The region no strategy covers:" +
                   cells + why);
}

/// The nodes as mesh.bdf will hold them (io::as_written), converted on two threads: a fixed
/// split, each node converted alone, so the same result whichever finishes first.
std::vector<hexmesh::Node> written_nodes(const std::vector<hexmesh::Node>& nodes) {
  std::vector<hexmesh::Node> out(nodes.size());
  const auto convert = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) out[i] = {nodes[i].id, io::as_written(nodes[i].point)};
  };
  const std::size_t half = nodes.size() / 2;
  auto second = std::async(std::launch::async, convert, half, nodes.size());
  convert(0, half);
  second.get();
  return out;
}

/// The self-check (app/mesh_verification.h) against the model's own surface, of the nodes as
/// mesh.bdf will hold them. Its seconds include the conversion of the nodes.
MeshVerdict verify(const Pipeline& p, const hexmesh::CellMeshes& cm) {
  const auto t0 = std::chrono::steady_clock::now();
  hexmesh::ReferenceSurface ref{p.model.points(), {}};
  for (const auto& tri : p.model.triangles()) ref.triangles.push_back(tri.v);
  MeshVerdict v = verify_mesh(cm, written_nodes(cm.volume.nodes), ref,
                              [&p](vt::AFaceId f) { return face_label(p.model, p.analysis, f); });
  v.seconds = seconds_since(t0);
  return v;
}

/// An invalid mesh: written into --keep-invalid DIR if given, then refused as an internal
/// error (vtmesh exits 4); RUN is never started.
[[noreturn]] void refuse_invalid(const CommandLine& cl, const Pipeline& p, const hexmesh::CellMeshes& cm,
                                 const vt::MeshAttributes& attrs, const MeshVerdict& v, std::optional<io::RunFolder>& keep,
                                 Progress& progress) {
  std::string kept = "; run with --keep-invalid DIR to keep the invalid mesh for inspection";
  if (keep) {
    keep->start();
    write_run(*keep, cl, p, cm, attrs, hex_quality(cm), &progress, &v);
    write_json(keep->file("timings.json"), {{"check_s", v.seconds}});
    keep->commit();
    kept = fmt::format("; the invalid mesh was written to {} (report.json has the check)", cl.keep_invalid);
  }
  progress.finish();
  throw ContractError(fmt::format("{}: vtmesh mesh produced an invalid mesh (a bug in vtmesh), nothing was written to {}{}\n{}",
                                  cl.model, cl.run, kept, v.message));
}

/// --keep-invalid DIR: a run folder of its own (io/run_folder.h), checked before any work.
std::optional<io::RunFolder> keep_folder(const CommandLine& cl) {
  if (cl.keep_invalid.empty()) return std::nullopt;
  namespace fs = std::filesystem;
  if (fs::weakly_canonical(fs::absolute(cl.keep_invalid)) == fs::weakly_canonical(fs::absolute(cl.run)))
    throw UsageError("vtmesh mesh: --keep-invalid " + cl.keep_invalid + " must not be the run folder -o " + cl.run);
  return std::optional<io::RunFolder>(std::in_place, cl.keep_invalid, mesh_run_files());
}

/// An "unpaved" face at the recipe's size: the size's fault if a finer one meshes (refused
/// with the size that works when the user gave --size; without it, the model is meshed at that
/// size, said on stderr and recorded in `p`), else vtmesh's (ContractError).
hexmesh::CellMeshes mesh_finer(const CommandLine& cl, Pipeline& p, const Diagnostic& unpaved, Progress& progress) {
  progress.stage("looking for a size that meshes");
  auto finer = largest_meshing_size(p, cl.model);
  if (!finer) throw ContractError(cl.model + ": meshing: " + unpaved.message + " (at every size tried)");
  if (cl.size > 0) throw InputError(too_coarse_message(p, unpaved, cl.model, finer->recipe.size));
  p.coarse_default = p.recipe.size;
  p.coarse_face = unpaved_face_name(p, unpaved);
  p.recipe = std::move(finer->recipe);
  progress.finish();  // the note on a line of its own
  std::cerr << fmt::format("vtmesh: {}: the default size {:g} is too coarse for {}; meshed with {:.3g} (the quad mesher at {:g}: {})\n",
                           cl.model, p.coarse_default, p.coarse_face, p.recipe.size, p.coarse_default, unpaved.message);
  return std::move(finer->meshes);
}

/// The self-check's verdict, and the seconds RUN.tmp's files took to write.
struct CheckedWrite {
  MeshVerdict verdict;
  double write_s = 0;
};

/// Starts `run` and writes its files (all but timings.json) on a thread of their own while the
/// self-check runs here: neither reads what the other writes, and the verdict decides only
/// whether RUN.tmp becomes RUN. If either throws, RUN.tmp is removed once the writing has
/// stopped, and the exception (the check's first) goes on.
CheckedWrite check_while_writing(io::RunFolder& run, const CommandLine& cl, const MeshedRun& m,
                                 const hexmesh::QualitySummary& q) {
  run.start();
  const auto t0 = std::chrono::steady_clock::now();
  auto files = std::async(std::launch::async, [&] {
    write_run(run, cl, m.pipeline, m.meshes, m.attributes, q, nullptr, nullptr, m.update);
    return seconds_since(t0);
  });
  try {
    CheckedWrite w{verify(m.pipeline, m.meshes)};
    w.write_s = files.get();  // rethrows what writing threw
    return w;
  } catch (...) {
    if (files.valid()) files.wait();
    run.abandon();
    throw;
  }
}

}  // namespace

const std::set<std::string>& mesh_run_files() { return kRunFiles; }

void copy_previous(io::RunFolder& run, const std::filesystem::path& from) {
  namespace fs = std::filesystem;
  for (const std::string& name : kRunFiles) {
    std::error_code ec;
    if (!fs::is_regular_file(from / name, ec)) continue;
    fs::copy_file(from / name, run.previous_file(name), fs::copy_options::overwrite_existing, ec);
    if (ec) throw IoError("cannot copy " + (from / name).string() + " into " + run.previous_file(name).string() + ": " + ec.message());
  }
}

int run_mesh(const CommandLine& cl) {
  if (cl.run.empty()) throw UsageError("vtmesh mesh: -o RUN is required");
  io::RunFolder run(cl.run, mesh_run_files());  // refuses a user's folder before any work
  std::optional<io::RunFolder> keep = keep_folder(cl);
  const auto t0 = std::chrono::steady_clock::now();
  Progress progress = Progress::on_terminal(8);
  Pipeline p = run_pipeline(cl, &progress);
  progress.stage(fmt::format("meshing {} cells", p.decomposition.sweeps.size() + p.decomposition.residual.size()));
  const auto t_mesh0 = std::chrono::steady_clock::now();
  const vt::Translator tr(p.model, p.analysis);
  auto meshed = hexmesh::mesh_cells(p.analysis, tr, p.recipe.attributes(p.decomposition));
  if (!meshed && (meshed.error().code == "residual" || meshed.error().code == "tapered")) {
    progress.finish();
    refuse_residual(cl, p, meshed.error());
  }
  if (!meshed) meshed = mesh_finer(cl, p, meshed.error(), progress);
  const vt::MeshAttributes attrs = p.recipe.attributes(p.decomposition);
  return write_verified_run(cl, run, keep, {p, attrs, meshed.value(), seconds_since(t_mesh0), t0}, progress);
}

int write_verified_run(const CommandLine& cl, io::RunFolder& run, std::optional<io::RunFolder>& keep, const MeshedRun& m,
                       Progress& progress) {
  const Pipeline& p = m.pipeline;
  const hexmesh::CellMeshes& cm = m.meshes;
  const vt::MeshAttributes& attrs = m.attributes;
  progress.stage(fmt::format("checking and writing {} hexes", cm.volume.elements.size()));
  const hexmesh::QualitySummary q = hex_quality(cm);
  const CheckedWrite w = check_while_writing(run, cl, m, q);
  if (!w.verdict.valid()) {
    run.abandon();  // RUN is left as it was
    refuse_invalid(cl, p, cm, attrs, w.verdict, keep, progress);
  }
  // timings.json: the one file of the run that differs between two runs of the same input.
  // check_s and write_s overlap (the two run side by side).
  write_json(run.file("timings.json"), {{"total_s", seconds_since(m.started)}, {"brep_s", p.brep_s}, {"decompose_s", p.decompose_s},
                                        {"recipe_s", p.recipe_s}, {"mesh_s", m.mesh_s}, {"residual_s", cm.residual_s},
                                        {"check_s", w.verdict.seconds}, {"write_s", w.write_s}});
  const bool replaced = run.commit();
  progress.finish();
  if (replaced && !m.update) std::cerr << "vtmesh: replaced the earlier run in " << cl.run << "\n";
  if (m.update && cl.json) return 0;  // vtmesh update --json prints its own report
  std::size_t hexes = 0;
  for (const hexmesh::Element& e : cm.volume.elements) hexes += e.type == hexmesh::ElementType::Hex8;
  const std::size_t others = cm.volume.elements.size() - hexes;
  std::cout << fmt::format("{}: {} cells, {} hexes{}, {} nodes{}; written to {}\n", cl.model, cm.cells.size(), hexes,
                           others ? fmt::format(" and {} pyramids and tets (residual cells)", others) : std::string(),
                           cm.volume.nodes.size(),
                           hexes ? fmt::format(", scaled Jacobian min {:.3f} mean {:.3f}", q.min, q.mean) : std::string(), cl.run);
  return 0;
}

}  // namespace vtm::app
