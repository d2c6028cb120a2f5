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
  double timeout_s = 600;                       // per sample, mesh and check together
  std::filesystem::path dir;                    // the campaign folder
  int jobs = 1;
};

struct SampleResult {
  std::size_t index = 0;
  std::vector<std::string> defines;   // NAME=VALUE
  std::string outcome;                // valid, invalid, refused, crashed
  std::string reason;                 // refused / crashed: why
  std::vector<std::string> failed_checks;
  std::string signal;                 // e.g. "SIGSEGV", if a step was killed by one
  std::optional<int> mesh_exit, check_exit;  // none if it did not run or ended by a signal
  std::string command;                // the shell command that reproduces the sample
  double mesh_s = 0, check_s = 0;
  nlohmann::ordered_json counts = nlohmann::ordered_json::object();
  std::string environment_failure;    // exit 3: the message (the campaign stops)
};

/// The folder of sample `index`: dir/samples/NNNN.
std::filesystem::path sample_dir(const FuzzConfig& cfg, std::size_t index);
/// argv of the mesh and check steps of a sample.
std::vector<std::string> mesh_argv(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines);
std::vector<std::string> check_argv(const FuzzConfig& cfg, std::size_t index);
/// argv as one POSIX shell command (arguments quoted where needed).
std::string shell_command(const std::vector<std::string>& argv);

/// Runs one sample (see above). Throws IoError only if its folder cannot be made.
SampleResult run_sample(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines);

/// Runs every sample, cfg.jobs at a time, and returns the results by index. `done` is called
/// (one call at a time) after each sample with the number finished so far. After a sample
/// with an environment failure no new sample starts; the returned list then ends early
/// (the samples not run are missing) and one of its results has environment_failure.
std::vector<SampleResult> run_campaign(const FuzzConfig& cfg, const std::vector<std::vector<std::string>>& samples,
                                       const std::function<void(const SampleResult&, std::size_t)>& done);

}  // namespace vtm::app
