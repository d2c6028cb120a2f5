// SPDX-License-Identifier: AGPL-3.0-or-later
/// The run an update starts from (paper §5: the mesh and its CDS are the update's input):
/// RUN/cds.sqlite read and checked, and its decks checked against the hashes the CDS recorded
/// when they were written, so that a deck edited since is never spliced into.
#pragma once

#include <filesystem>
#include <set>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vt/cds.h"
#include "vt/mesh_attributes.h"

namespace vtm::app {

struct StoredRun {
  std::filesystem::path folder;
  vt::Cds cds;
  /// Empty when every deck has the hash the CDS recorded; else why not (a deck edited by
  /// hand, a deck missing, a CDS that recorded no hash), naming the file.
  std::string decks_changed;
};

/// What the stored run recorded, in its analysis ids: every edge's divisions, every cell's
/// bands, the property id of every cell (mesh.bdf) and face (interfaces.bdf).
struct StoredMesh {
  std::map<vt::AEdgeId, int> divisions;
  std::map<vt::ABodyId, std::vector<vt::Band>> bands;
  std::map<vt::ABodyId, std::uint32_t> cell_pid;
  std::map<vt::AFaceId, std::uint32_t> face_pid;
  std::uint32_t max_cell_pid = 0, max_face_pid = 0;
  std::uint32_t max_node = 0, max_element = 0;  // the largest GRID and element ids of mesh.bdf
};

/// The stored run's mesh in its analysis ids (cds's collectors, bands and divisions rows).
StoredMesh stored_mesh(const vt::Cds& cds);

/// The element count of the stored run's cells (its cell collectors).
std::size_t stored_elements(const vt::Cds& cds);

/// m's value for k, if it has one.
template <class K, class V>
std::optional<V> lookup(const std::map<K, V>& m, K k) {
  const auto it = m.find(k);
  if (it == m.end()) return std::nullopt;
  return it->second;
}


/// Reads RUN (a folder `vtmesh mesh` or `vtmesh update` wrote).
/// Throws InputError naming RUN when it is not a vtmesh run folder or holds no cds.sqlite,
/// and read_cds's InputError for a corrupt or foreign CDS. IoError if a deck cannot be read.
StoredRun read_stored_run(const std::filesystem::path& run, const std::set<std::string>& run_files);

}  // namespace vtm::app
