// SPDX-License-Identifier: AGPL-3.0-or-later
/// Runs an external program without a shell and captures what it prints.
#pragma once

#include <string>
#include <vector>

namespace vtm::io {

struct ProgramResult {
  int exit_code = -1;  // -1 if it was killed by a signal
  int signal = 0;      // the signal that ended it, 0 if it exited
  std::string output;  // stdout and stderr, interleaved as written
  bool timed_out = false;  // killed (SIGKILL to its process group) after options.timeout_s
};

struct RunOptions {
  std::vector<std::string> unset_env;  // variables removed from the child's environment
  /// If > 0: the child runs in a process group of its own (its children too, unless they
  /// leave it) and, if it has not ended after this many seconds, the whole group is killed
  /// with SIGKILL; the result then has timed_out, signal SIGKILL and the output so far.
  double timeout_s = 0;
};

/// Runs argv[0] (looked up on PATH unless it contains a '/') with arguments argv[1..] via
/// posix_spawnp, stdin from /dev/null, stdout and stderr into one pipe; waits for it.
/// Pre: argv is not empty; options.timeout_s finite and >= 0.
/// Thread-safe: may run in several threads at once (nothing shared but the environment).
/// Throws vtm::IoError if the program cannot be started; the message names it and, for a
/// program that is not found, says "not found on PATH".
ProgramResult run_program(const std::vector<std::string>& argv, const RunOptions& options = {});

}  // namespace vtm::io
