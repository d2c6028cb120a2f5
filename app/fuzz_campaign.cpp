// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/fuzz_campaign.h"
#include "app/fuzz_update.h"
#include "app/progress.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <fstream>
#include <mutex>
#include <string.h>
#include <thread>

#include "io/atomic_write.h"
#include "io/run_program.h"
#include "kernel/error.h"

namespace vtm::app {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;


std::string signal_name(int sig) {
  const char* abbrev = ::sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : fmt::format("signal {}", sig);
}

// The message of a failed vtmesh command: the first line after "vtmesh...: error: " (or
// "internal error: "), else the last line of its output.
std::string error_message(const std::string& output) {
  for (const char* marker : {"internal error: ", "error: "}) {
    const auto at = output.find(marker);
    if (at != std::string::npos) {
      const auto begin = at + std::strlen(marker);
      return output.substr(begin, output.find('\n', begin) - begin);
    }
  }
  std::string s = output;
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s.substr(s.rfind('\n') == std::string::npos ? 0 : s.rfind('\n') + 1);
}

void write_text(const fs::path& file, const std::string& text) { io::write_text_atomically(file, text, "vtmesh fuzz"); }

Json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return Json();
  try {
    return Json::parse(in);
  } catch (const Json::exception&) {
    return Json();
  }
}

// Runs one step with what is left of the sample's time; `seconds` gets its wall time.
io::ProgramResult run_step(const std::vector<std::string>& argv, double timeout_s, double& seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  io::ProgramResult p = io::run_program(argv, {.unset_env = {}, .timeout_s = std::max(timeout_s, 1e-3)});
  seconds = seconds_since(t0);
  return p;
}

// Fills crash fields for a step that ended by a signal or timeout; true if it did.
bool killed(const io::ProgramResult& p, const char* step, double timeout_s, SampleResult& r) {
  if (p.timed_out) {
    r.outcome = "crashed";
    r.signal = signal_name(p.signal);
    r.reason = fmt::format("timeout: {} still running after the sample's {} s (killed)", step, timeout_s);
    return true;
  }
  if (p.signal != 0) {
    r.outcome = "crashed";
    r.signal = signal_name(p.signal);
    r.reason = fmt::format("{} killed by {}", step, r.signal);
    return true;
  }
  return false;
}

// The first step: `mesh`, or `update` with --update.
void classify_mesh(const io::ProgramResult& p, const char* step, SampleResult& r) {
  const std::string msg = error_message(p.output);
  switch (p.exit_code) {
    case 1: r.outcome = "refused", r.reason = msg; break;
    case 3: r.environment_failure = msg, r.reason = "environment failure: " + msg; break;
    case 4: r.outcome = "crashed", r.reason = fmt::format("{}: internal error: {}", step, msg); break;
    default: r.outcome = "crashed", r.reason = fmt::format("{} exited {}: {}", step, p.exit_code, msg); break;
  }
}

void classify_check(const io::ProgramResult& p, const Json& report, SampleResult& r) {
  switch (p.exit_code) {
    case 0: r.outcome = "valid"; break;
    case 1:
      r.outcome = "invalid";
      if (report.contains("checks"))
        for (const auto& [name, c] : report["checks"].items())
          if (c.is_object() && c.value("ok", true) == false) r.failed_checks.push_back(name);
      r.reason = "failed checks: " + fmt::format("{}", fmt::join(r.failed_checks, ", "));
      break;
    case 2: r.outcome = "crashed", r.reason = "check: unusable input (exit 2): " + error_message(p.output); break;
    case 3: r.environment_failure = error_message(p.output), r.reason = "environment failure: " + r.environment_failure; break;
    default:
      r.outcome = "crashed", r.reason = fmt::format("check exited {}: {}", p.exit_code, error_message(p.output));
  }
}

Json counts_of(const Json& mesh_report, const Json& check_report) {
  Json c = Json::object();
  if (mesh_report.contains("elements")) c["hexes"] = mesh_report["elements"].value("CHEXA", 0);
  if (mesh_report.contains("nodes")) c["nodes"] = mesh_report["nodes"];
  if (mesh_report.contains("cells")) c["cells"] = mesh_report["cells"].size();
  if (mesh_report.contains("quality"))
    c["scaled_jacobian_min"] = mesh_report["quality"].value("scaled_jacobian_min", 0.0);
  if (check_report.contains("used_nodes")) c["used_nodes"] = check_report["used_nodes"];
  if (check_report.contains("elements")) c["elements"] = check_report["elements"];
  return c;
}

// A valid sample keeps its small files: report.json moves up, the run folder goes.
void drop_heavy_files(const fs::path& dir) {
  std::error_code ec;
  fs::rename(dir / "run" / "report.json", dir / "report.json", ec);
  fs::remove_all(dir / "run", ec);
}

// --update, after a valid check: the update's figures, the diff step and its judgement
// (app/fuzz_update.h). The sample's time left is what update and check did not use.
// The sample's report.json; that of an unchanged update if the update left the run as it was.
Json update_report(const FuzzConfig& cfg, std::size_t index) {
  const fs::path run = sample_dir(cfg, index) / "run";
  Json report = read_json(run / "report.json");
  std::error_code ec;
  if (report.is_object() && !report.contains("update") && !fs::exists(run / "previous", ec))
    report = unchanged_report(std::move(report));
  return report;
}

void diff_and_judge(const FuzzConfig& cfg, std::size_t index, SampleResult& r) {
  const fs::path dir = sample_dir(cfg, index);
  const Json report = update_report(cfg, index);
  r.update = update_figures(report);
  if (!r.update) {
    r.outcome = "crashed", r.reason = "update: run/report.json has no \"update\" object";
    return;
  }
  const io::ProgramResult diff = run_step(diff_argv(cfg, index), cfg.timeout_s - r.mesh_s - r.check_s, r.diff_s);
  write_text(dir / "diff.log", diff.output);
  if (killed(diff, "diff", cfg.timeout_s, r)) return;
  r.diff_exit = diff.exit_code;
  if (diff.exit_code == 3) {
    r.environment_failure = error_message(diff.output), r.reason = "environment failure: " + r.environment_failure;
    r.outcome.clear();
    return;
  }
  if (diff.exit_code != 0) {
    r.outcome = "crashed", r.reason = fmt::format("diff exited {}: {}", diff.exit_code, error_message(diff.output));
    return;
  }
  const std::vector<std::string> problems = update_problems(report, read_json(dir / "diff.json"));
  if (!problems.empty()) r.outcome = "invalid", r.reason = "update: " + fmt::format("{}", fmt::join(problems, "; "));
}

}  // namespace

fs::path sample_dir(const FuzzConfig& cfg, std::size_t index) {
  return cfg.dir / "samples" / fmt::format("{:04d}", index);
}

std::vector<std::string> mesh_argv(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines) {
  std::vector<std::string> argv{cfg.program, "mesh", cfg.model};
  for (const std::string& d : defines) argv.insert(argv.end(), {"-D", d});
  if (cfg.size) argv.insert(argv.end(), {"--size", fmt::format("{}", *cfg.size)});
  argv.insert(argv.end(), {"-o", (sample_dir(cfg, index) / "run").string()});
  return argv;
}

std::vector<std::string> check_argv(const FuzzConfig& cfg, std::size_t index) {
  const fs::path dir = sample_dir(cfg, index);
  std::vector<std::string> argv = cfg.check_program;
  argv.insert(argv.end(), {(dir / "run" / "mesh.bdf").string(), "--ref", (dir / "run" / "model.stl").string(),
                           "--json", (dir / "check.json").string()});
  return argv;
}

std::string shell_command(const std::vector<std::string>& argv) {
  std::string out;
  for (const std::string& a : argv) {
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789_-+=.,/:@%") == std::string::npos;
    std::string q = a;
    if (!plain) {
      q = "'";
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      q += "'";
    }
    out += (out.empty() ? "" : " ") + q;
  }
  return out;
}

SampleResult run_sample(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines) {
  SampleResult r;
  r.index = index;
  r.defines = defines;
  const fs::path dir = sample_dir(cfg, index);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("vtmesh fuzz: cannot create '{}': {}", dir.string(), ec.message()));
  const char* step = cfg.update ? "update" : "mesh";
  const auto margv = cfg.update ? update_argv(cfg, index, defines) : mesh_argv(cfg, index, defines);
  const auto cargv = check_argv(cfg, index);
  r.command = cfg.update ? update_sample_command(cfg, index, defines, cargv) : shell_command(margv) + " && " + shell_command(cargv);
  if (cfg.update) copy_base_run(cfg, index);

  const io::ProgramResult mesh = run_step(margv, cfg.timeout_s, r.mesh_s);
  write_text(dir / fmt::format("{}.log", step), mesh.output);
  if (!killed(mesh, step, cfg.timeout_s, r)) r.mesh_exit = mesh.exit_code;
  if (!r.outcome.empty()) return r;
  if (mesh.exit_code != 0) {
    classify_mesh(mesh, step, r);
    return r;
  }
  const double left = cfg.timeout_s - r.mesh_s;
  const io::ProgramResult check = run_step(cargv, left, r.check_s);
  write_text(dir / "check.log", check.output);
  if (!killed(check, "check", cfg.timeout_s, r)) r.check_exit = check.exit_code;
  const Json report = read_json(dir / "check.json");
  r.counts = counts_of(read_json(dir / "run" / "report.json"), report);
  if (!r.outcome.empty()) return r;
  classify_check(check, report, r);
  if (cfg.update && r.outcome == "valid") diff_and_judge(cfg, index, r);
  else if (cfg.update && r.outcome == "invalid") r.update = update_figures(update_report(cfg, index));
  if (r.outcome == "valid") drop_heavy_files(dir);
  return r;
}

BaseRun run_base(const FuzzConfig& cfg, const std::vector<std::string>& pins) {
  const fs::path dir = base_run_dir(cfg).parent_path();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("vtmesh fuzz: cannot create '{}': {}", dir.string(), ec.message()));
  const auto argv = base_argv(cfg, pins);
  BaseRun b;
  b.command = shell_command(argv);
  const io::ProgramResult p = run_step(argv, cfg.timeout_s, b.seconds);
  write_text(dir / "mesh.log", p.output);
  if (p.timed_out)
    b.failure = fmt::format("still running after {} s (killed)", cfg.timeout_s);
  else if (p.signal != 0)
    b.failure = "killed by " + signal_name(p.signal);
  else if (p.exit_code != 0)
    b.failure = fmt::format("exit {}: {}", p.exit_code, error_message(p.output));
  b.environment = p.exit_code == 3;
  return b;
}

std::vector<SampleResult> run_campaign(const FuzzConfig& cfg, const std::vector<std::vector<std::string>>& samples,
                                       const std::function<void(const SampleResult&, std::size_t)>& done) {
  VTM_REQUIRE(cfg.jobs >= 1, "run_campaign: jobs must be >= 1");
  std::vector<std::optional<SampleResult>> results(samples.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::size_t finished = 0;
  std::exception_ptr error;
  const auto worker = [&] {
    for (std::size_t i; !stop && (i = next++) < samples.size();) {
      try {
        SampleResult r = run_sample(cfg, i, samples[i]);
        const std::lock_guard lock(mutex);
        if (!r.environment_failure.empty()) stop = true;
        results[i] = std::move(r);
        done(*results[i], ++finished);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(cfg.jobs, static_cast<int>(std::max<std::size_t>(samples.size(), 1))); ++j)
    threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  std::vector<SampleResult> out;
  for (auto& r : results)
    if (r) out.push_back(std::move(*r));
  return out;
}

}  // namespace vtm::app
