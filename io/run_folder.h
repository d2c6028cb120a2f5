// SPDX-License-Identifier: AGPL-3.0-or-later
/// A run folder RUN (`vtmesh mesh -o RUN`, later `update` and `fuzz`), written whole or not at
/// all, and never at the cost of a user's files.
///
/// A folder is a vtmesh run when it holds the marker file `.vtmesh-run` (written first into
/// every run), or — a run written before the marker existed — a report.json whose top-level
/// object has "model" and "elements"; and when, besides, every entry in it is a regular file
/// whose name the caller lists as a run file (or such a file's leftover of an interrupted
/// atomic write, "NAME.tmp" or "NAME.tmp-journal"), or the folder `previous` holding only run
/// files (the run an update started from, `vtmesh update`). Anything else in it (a user's
/// notes, another subfolder) makes it a user's folder.
///
///   RUN        absent, an empty folder, or a vtmesh run (replaced: "replacing" on stderr)
///   RUN.tmp    the new run while it is written; renamed to RUN by commit()
///   RUN.old    the previous run during the two renames of commit(); removed after them
///
/// A crash can leave RUN.tmp (an unfinished run: removed when ours) or RUN.old (ours: if RUN
/// is missing, the crash came between the renames and RUN.old is put back as RUN; else it is
/// removed). A RUN, RUN.tmp or RUN.old that is not ours — or is not a folder; for RUN.tmp and
/// RUN.old, an empty folder too — is refused with UsageError (vtmesh exits 2) naming it, and
/// nothing on disk is changed.
#pragma once

#include <filesystem>
#include <set>

#include "io/usage_error.h"
#include <string>

namespace vtm::io {

/// The name of the marker file, and its contents (the same bytes in every run).
inline constexpr const char* kRunMarker = ".vtmesh-run";
/// The subfolder of a run that holds the files of the run it was updated from.
inline constexpr const char* kPreviousFolder = "previous";

/// Whether `dir` is a vtmesh run folder holding only names from `files` (and the marker), as
/// defined above. False for a missing path, a file, an empty folder or a user's folder.
bool is_run_folder(const std::filesystem::path& dir, const std::set<std::string>& files);

class RunFolder {
 public:
  /// Checks RUN, RUN.tmp and RUN.old (above) without changing anything on disk.
  /// Pre: `files` names the files the run may hold (not the marker).
  /// Throws UsageError naming the folder that is not a vtmesh run.
  RunFolder(const std::filesystem::path& run, std::set<std::string> files);
  ~RunFolder();  // removes RUN.tmp unless committed
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// Checks RUN.tmp and RUN.old again (UsageError as above), repairs what a crash left
  /// (above), then creates RUN.tmp with the marker in it.
  /// Throws IoError if a folder cannot be created, renamed or removed.
  void start();
  /// The path of one run file inside RUN.tmp. Pre: start() was called; `name` is in `files`.
  std::filesystem::path file(const std::string& name) const;
  /// The path of one run file inside RUN.tmp/previous (created on the first call).
  /// Pre: as for file(). Throws IoError if the folder cannot be created.
  std::filesystem::path previous_file(const std::string& name) const;
  /// Puts RUN.tmp in place of RUN. Returns true if an earlier run was replaced.
  /// Pre: start() was called. Throws IoError if a rename fails (RUN is then the earlier run,
  /// or RUN.old holds it and the next start() puts it back).
  bool commit();
  /// Removes RUN.tmp (a run found unfit after it was written: nothing of it stays on disk); the
  /// folder may be started again. No-op if not started. Never throws.
  void abandon() noexcept;

 private:
  void check_beside() const;  // RUN.tmp, RUN.old: absent or ours, else UsageError

  std::filesystem::path run_, tmp_, old_;
  std::set<std::string> files_;
  bool started_ = false, committed_ = false;
};

}  // namespace vtm::io
