// SPDX-License-Identifier: AGPL-3.0-or-later
/// The run an update starts from (paper §5: the mesh and its CDS are the update's input):
/// RUN/cds.sqlite read and checked, and its decks checked against the hashes the CDS recorded
/// when they were written, so that a deck edited since is never spliced into.
#pragma once

#include <filesystem>
#include <set>
#include <string>

#include "vt/cds.h"

namespace vtm::app {

struct StoredRun {
  std::filesystem::path folder;
  vt::Cds cds;
  /// Empty when every deck has the hash the CDS recorded; else why not (a deck edited by
  /// hand, a deck missing, a CDS that recorded no hash), naming the file.
  std::string decks_changed;
};

/// Reads RUN (a folder `vtmesh mesh` or `vtmesh update` wrote).
/// Throws InputError naming RUN when it is not a vtmesh run folder or holds no cds.sqlite,
/// and read_cds's InputError for a corrupt or foreign CDS. IoError if a deck cannot be read.
StoredRun read_stored_run(const std::filesystem::path& run, const std::set<std::string>& run_files);

}  // namespace vtm::app
