// SPDX-License-Identifier: AGPL-3.0-or-later
/// The samples of `vtmesh fuzz` run as child processes, J at a time, and their outcomes.
///
/// A sample NNNN (4 digits, its index) runs in DIR/samples/NNNN/:
///   vtmesh mesh MODEL -D ... [--size H] -o DIR/samples/NNNN/run        output: mesh.log
///   vtmesh check run/mesh.bdf --ref run/model.stl --json check.json    output: check.log
/// each in a process group of its own, killed when the sample's --timeout is used up.
/// Outcomes, by exit code:
///   valid    mesh 0, check 0
///   invalid  mesh 0, check 1 (failed_checks: the checks whose "ok" is false)
///   refused  mesh 1 (bad input: the reason is its error message)
///   crashed  a signal (named, e.g. SIGSEGV), a timeout, mesh 4 (internal error), mesh 2 or
///            check 2 (unusable deck) or any other code; the reason says which
/// Exit 3 (environment failure, e.g. openscad missing) is no outcome: the campaign stops.
/// A valid sample keeps only its small files (report.json, check.json, the logs); every
/// other sample keeps its whole folder.
/// With cfg.update (`vtmesh fuzz --update`, app/fuzz_update.h) the first step is an update of
/// a copy of the campaign's base run instead of `vtmesh mesh`, and a diff step follows the
/// check; the outcomes gain the update's own invalid cases (see there).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vtm::app {

struct FuzzConfig {
  std::string program;                          // the vtmesh binary
  std::vector<std::string> check_program;       // argv before DECK: {program, "check"}
  std::string model;                            // as given
  std::optional<double> size;                   // --size H, if given
  double timeout_s = 600;                       // per sample, all its steps together
  std::filesystem::path dir;                    // the campaign folder
  int jobs = 1;
  bool update = false;                          // --update (app/fuzz_update.h)
  std::vector<std::string> diff_program;        // argv before OLD NEW: {program, "diff"}
};

/// What the update of a sample did (report.json "update"), its kept share and, for a local
/// update, the diff's figures (fuzz --update only).
struct UpdateFigures {
  std::optional<std::string> fallback;  // none: updated locally; else the reason it meshed afresh
  std::size_t cells_meshed = 0, cells = 0;
  std::size_t kept = 0, removed = 0, added = 0;  // elements, as report.json counts them
  double kept_share = 0;                         // kept / (kept + added), 0 if both are 0
  bool unchanged = false;                        // the variant was the base's: nothing rewritten
};

struct SampleResult {
  std::size_t index = 0;
  std::vector<std::string> defines;   // NAME=VALUE
  std::string outcome;                // valid, invalid, refused, crashed
  std::string reason;                 // refused / crashed: why
  std::vector<std::string> failed_checks;
  std::string signal;                 // e.g. "SIGSEGV", if a step was killed by one
  std::optional<int> mesh_exit, check_exit;  // none if it did not run or ended by a signal
  std::optional<int> diff_exit;       // --update only; mesh_exit is then the update's
  std::string command;                // the shell command that reproduces the sample
  double mesh_s = 0, check_s = 0, diff_s = 0;
  std::optional<UpdateFigures> update;  // --update: the update ran and wrote its report
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  std::string environment_failure;    // exit 3: the message (the campaign stops)
};

/// The folder of sample `index`: dir/samples/NNNN.
std::filesystem::path sample_dir(const FuzzConfig& cfg, std::size_t index);
/// argv of the mesh and check steps of a sample (with cfg.update: the update step).
std::vector<std::string> mesh_argv(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines);
std::vector<std::string> check_argv(const FuzzConfig& cfg, std::size_t index);
/// argv as one POSIX shell command (arguments quoted where needed).
std::string shell_command(const std::vector<std::string>& argv);

/// --update: the mesh of the defaults in DIR/base/run (app/fuzz_update.h, base_argv), its
/// output in DIR/base/mesh.log. `failure` is empty when it was meshed, else why not (exit
/// code or signal and the message); `environment` when it exited 3.
struct BaseRun {
  std::string command, failure;
  bool environment = false;
  double seconds = 0;
};
BaseRun run_base(const FuzzConfig& cfg, const std::vector<std::string>& pins);

/// Runs one sample (see above). Throws IoError only if its folder cannot be made.
SampleResult run_sample(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines);

/// Runs every sample, cfg.jobs at a time, and returns the results by index. `done` is called
/// (one call at a time) after each sample with the number finished so far. After a sample
/// with an environment failure no new sample starts; the returned list then ends early
/// (the samples not run are missing) and one of its results has environment_failure.
std::vector<SampleResult> run_campaign(const FuzzConfig& cfg, const std::vector<std::vector<std::string>>& samples,
                                       const std::function<void(const SampleResult&, std::size_t)>& done);

}  // namespace vtm::app
