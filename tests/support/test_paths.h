// SPDX-License-Identifier: AGPL-3.0-or-later
/// Where tests find the sources, the models, the vtmesh binary and Debian's python3.
/// The values come from CMake (tests/CMakeLists.txt), never from machine paths in sources.
#pragma once

#include <filesystem>
#include <string>

namespace vtm::test {

inline std::filesystem::path source_dir() { return VTM_SOURCE_DIR; }
inline std::filesystem::path models_dir() { return VTM_MODELS_DIR; }
inline std::filesystem::path vtmesh_binary() { return VTM_BINARY; }
inline std::string python3() { return VTM_PYTHON3; }

/// A fresh, empty temporary folder, removed when the object goes out of scope.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "vtm-test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The bytes of a file ("" if it cannot be read).
std::string read_bytes(const std::filesystem::path& file);

/// Runs a shell command, returns {exit code, stdout + stderr}.
struct CommandResult {
  int exit_code = -1;
  std::string output;
};
CommandResult run_command(const std::string& command);

}  // namespace vtm::test
