// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/stored_run.h"

#include <fmt/format.h>

#include <algorithm>

#include "io/cds_store.h"
#include "io/file_hash.h"
#include "io/run_folder.h"
#include "kernel/error.h"

namespace vtm::app {

std::size_t stored_elements(const vt::Cds& cds) {
  std::size_t n = 0;
  for (const vt::CollectorRow& c : cds.collectors)
    if (vt::entity(cds, c.cell).type == vt::EntityType::Body) n += c.element_count;
  return n;
}

StoredMesh stored_mesh(const vt::Cds& cds) {
  StoredMesh m;
  auto index = [&](vt::EntityId id) { return vt::entity(cds, id).analysis_index; };
  for (const vt::RecipeRow& r : cds.recipe)
    if (r.key == "divisions" && std::holds_alternative<std::int64_t>(r.value))
      m.divisions[vt::AEdgeId(index(r.entity))] = static_cast<int>(std::get<std::int64_t>(r.value));
  for (const vt::BandRow& b : cds.bands) {
    const vt::ABodyId c(index(b.cell));
    m.bands[c].push_back({c, b.from, b.to, static_cast<int>(b.layers)});
  }
  for (const vt::CollectorRow& c : cds.collectors) {
    const vt::Entity& e = vt::entity(cds, c.cell);
    if (e.type == vt::EntityType::Body) {
      m.cell_pid[vt::ABodyId(e.analysis_index)] = c.property_id;
      m.max_cell_pid = std::max(m.max_cell_pid, c.property_id);
      m.max_element = std::max(m.max_element, c.last_element);
      if (!c.nodes.empty()) m.max_node = std::max(m.max_node, c.nodes.back());  // ascending
    } else {
      m.face_pid[vt::AFaceId(e.analysis_index)] = c.property_id;
      m.max_face_pid = std::max(m.max_face_pid, c.property_id);
    }
  }
  return m;
}

StoredRun read_stored_run(const std::filesystem::path& run, const std::set<std::string>& run_files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(run, ec))
    throw InputError(run.string() + ": no such run folder (make one with `vtmesh mesh MODEL -o " + run.string() + "`)");
  if (!io::is_run_folder(run, run_files))
    throw InputError(run.string() + ": not a vtmesh run folder (no .vtmesh-run marker, or files vtmesh did not write in it)");
  if (!fs::exists(run / "cds.sqlite", ec))
    throw InputError(run.string() + ": the run has no cds.sqlite; mesh it again with `vtmesh mesh`");
  StoredRun out{run, io::read_cds(run / "cds.sqlite"), {}};
  if (out.cds.collectors.empty())
    throw InputError((run / "cds.sqlite").string() + ": the CDS records no mesh; mesh the model with `vtmesh mesh`");
  for (const char* deck : {"mesh.bdf", "interfaces.bdf"}) {
    const auto it = std::find_if(out.cds.files.begin(), out.cds.files.end(), [&](const vt::RunFile& f) { return f.name == deck; });
    const fs::path file = run / deck;
    if (it == out.cds.files.end()) {
      out.decks_changed = fmt::format("{} records no hash of {}", (run / "cds.sqlite").string(), deck);
    } else if (!fs::exists(file, ec)) {
      out.decks_changed = fmt::format("{} is missing", file.string());
    } else if (const std::string h = io::file_hash(file); h != it->hash) {
      out.decks_changed = fmt::format("{} was changed since vtmesh wrote it (its hash is {}, the CDS recorded {})",
                                      file.string(), h, it->hash);
    }
    if (!out.decks_changed.empty()) break;
  }
  return out;
}

}  // namespace vtm::app
