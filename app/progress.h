// SPDX-License-Identifier: AGPL-3.0-or-later
/// Progress of a long command on a terminal: one status line on stderr, rewritten at every
/// stage ("vtmesh: [3/8] meshing recipe (lp_solve) ... 1.2 s") and cleared at the end. Off
/// when stderr is not a terminal, so that logs, pipes and tests see only the command's output.
#pragma once

#include <chrono>
#include <ostream>
#include <string>

namespace vtm::app {

/// Seconds of wall time since `t0` (the stage times of timings.json and the JSON reports).
inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class Progress {
 public:
  /// Writes to `out` when `enabled`; `stages` is the number of stage() calls to expect.
  Progress(std::ostream& out, bool enabled, int stages) : out_(out), enabled_(enabled), stages_(stages) {}
  /// On stderr, enabled when it is a terminal.
  static Progress on_terminal(int stages);
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Starts the next stage.
  void stage(const std::string& what);
  /// Clears the status line (also done by the destructor).
  void finish();

 private:
  std::ostream& out_;
  bool enabled_;
  int stages_, done_ = 0;
  bool shown_ = false;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace vtm::app
