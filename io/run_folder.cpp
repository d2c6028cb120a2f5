// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/run_folder.h"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "kernel/error.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarkerText = "This folder is a vtmesh run; vtmesh replaces it whole.\n";

bool is_empty_folder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::is_empty(dir, ec) && !ec;
}

/// A run written before the marker: its report.json has vtmesh's top-level keys.
bool has_vtmesh_report(const fs::path& dir) {
  std::ifstream in(dir / "report.json");
  if (!in) return false;
  const auto j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.contains("model") && j.contains("elements");
}

/// A run file, or what its atomic write leaves if the process dies (mesh.bdf.tmp,
/// cds.sqlite.tmp-journal: io/atomic_write.h).
bool is_run_file(const std::string& name, const std::set<std::string>& files) {
  if (files.count(name)) return true;
  const std::size_t dot = name.find(".tmp");
  return dot != std::string::npos && files.count(name.substr(0, dot)) &&
         (name.size() == dot + 4 || name.substr(dot + 4) == "-journal");
}

enum class Kind { absent, empty, ours, foreign };

Kind kind_of(const fs::path& p, const std::set<std::string>& files) {
  std::error_code ec;
  const auto st = fs::symlink_status(p, ec);
  if (ec || st.type() == fs::file_type::not_found) return Kind::absent;
  if (st.type() != fs::file_type::directory) return Kind::foreign;
  if (is_empty_folder(p)) return Kind::empty;
  return is_run_folder(p, files) ? Kind::ours : Kind::foreign;
}

UsageError refused(const fs::path& p, const std::string& role) {
  return UsageError(p.string() + ": " + role +
                    " exists and is not a vtmesh run folder (no " + kRunMarker +
                    " marker, files of other names in it, or not a folder); "
                    "vtmesh leaves it untouched: move it away or choose another -o");
}

void remove_folder(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
  if (ec) throw IoError("cannot remove the folder " + p.string() + ": " + ec.message());
}

/// RUN/previous: regular run files only.
bool is_previous_folder(const fs::path& dir, const std::set<std::string>& files) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.symlink_status().type() != fs::file_type::regular || !is_run_file(e.path().filename().string(), files)) return false;
  return !ec;
}

}  // namespace

bool is_run_folder(const fs::path& dir, const std::set<std::string>& files) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  bool marker = false;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name == kPreviousFolder && e.symlink_status().type() == fs::file_type::directory) {
      if (!is_previous_folder(e.path(), files)) return false;
      continue;
    }
    if (e.symlink_status().type() != fs::file_type::regular) return false;
    if (name == kRunMarker) marker = true;
    else if (!is_run_file(name, files)) return false;
  }
  return !ec && (marker || has_vtmesh_report(dir));
}

RunFolder::RunFolder(const fs::path& run, std::set<std::string> files)
    : run_(fs::absolute(run).lexically_normal()), files_(std::move(files)) {
  if (run_.filename().empty()) run_ = run_.parent_path();  // "out/" names the folder out
  tmp_ = run_.parent_path() / (run_.filename().string() + ".tmp");
  old_ = run_.parent_path() / (run_.filename().string() + ".old");
  if (kind_of(run_, files_) == Kind::foreign) throw refused(run, "the run folder");
  check_beside();
}

void RunFolder::check_beside() const {
  // An empty RUN.tmp or RUN.old is not known to be ours either: it is left alone too.
  for (const auto& [p, role] : {std::pair{tmp_, "the temporary run folder"}, std::pair{old_, "the previous run folder"}}) {
    const Kind k = kind_of(p, files_);
    if (k == Kind::foreign || k == Kind::empty) throw refused(p, role);
  }
}

RunFolder::~RunFolder() { abandon(); }

void RunFolder::abandon() noexcept {
  if (!started_ || committed_) return;
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  started_ = false;
}

void RunFolder::start() {
  VTM_REQUIRE(!started_, "RunFolder::start: called twice");
  check_beside();  // again: a folder may have appeared since the constructor looked
  // What a crash left: an unfinished RUN.tmp goes; RUN.old is the earlier run if RUN is gone.
  if (kind_of(tmp_, files_) != Kind::absent) remove_folder(tmp_);
  if (kind_of(old_, files_) != Kind::absent) {
    if (kind_of(run_, files_) == Kind::absent) {
      std::error_code ec;
      fs::rename(old_, run_, ec);
      if (ec) throw IoError("cannot put the earlier run " + old_.string() + " back as " + run_.string());
    } else {
      remove_folder(old_);
    }
  }
  std::error_code ec;
  fs::create_directories(tmp_, ec);
  if (ec || !fs::is_directory(tmp_)) throw IoError("cannot create the folder " + tmp_.string());
  started_ = true;
  std::ofstream marker(tmp_ / kRunMarker, std::ios::binary);
  marker << kMarkerText;
  if (!marker.flush()) throw IoError("cannot write " + (tmp_ / kRunMarker).string());
}

fs::path RunFolder::file(const std::string& name) const {
  VTM_REQUIRE(started_ && !committed_, "RunFolder::file: the folder is not open");
  VTM_REQUIRE(files_.count(name), "RunFolder::file: " + name + " is not a run file");
  return tmp_ / name;
}

fs::path RunFolder::previous_file(const std::string& name) const {
  const fs::path dir = file(name).parent_path() / kPreviousFolder;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw IoError("cannot create the folder " + dir.string());
  return dir / name;
}

bool RunFolder::commit() {
  VTM_REQUIRE(started_ && !committed_, "RunFolder::commit: the folder is not open");
  const Kind before = kind_of(run_, files_);
  std::error_code ec;
  if (before == Kind::ours) {
    fs::rename(run_, old_, ec);
    if (ec) throw IoError("cannot move the earlier run " + run_.string() + " aside: " + ec.message());
  } else if (before != Kind::absent && before != Kind::empty) {
    throw refused(run_, "the run folder");  // appeared while we meshed
  }
  fs::rename(tmp_, run_, ec);  // over an empty folder: rename(2) replaces it
  if (ec) throw IoError("cannot rename " + tmp_.string() + " to " + run_.string() + ": " + ec.message());
  committed_ = true;
  if (before == Kind::ours) remove_folder(old_);
  return before == Kind::ours;
}

}  // namespace vtm::io
