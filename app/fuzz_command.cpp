// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/fuzz_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>

#include "app/fuzz_campaign.h"
#include "app/fuzz_update.h"
#include "app/progress.h"
#include "io/atomic_write.h"
#include "io/fuzz_sampler.h"
#include "io/openscad.h"
#include "io/scad_params.h"
#include "kernel/error.h"

namespace vtm::app {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kOutcomes[] = {"valid", "refused", "invalid", "crashed"};
constexpr int kShownCommands = 3;

// An error of the command line or the output folder: message and exit 2.
int usage_error(const std::string& message) {
  std::cerr << "vtmesh fuzz: error: " << message << "\n";
  return 2;
}

std::optional<std::string> bad_arguments(const CommandLine& cl) {
  if (cl.fuzz.samples < 0) return fmt::format("-n {}: the number of samples must be >= 0", cl.fuzz.samples);
  if (cl.fuzz.jobs < 1) return fmt::format("--jobs {}: must be >= 1", cl.fuzz.jobs);
  if (!(std::isfinite(cl.fuzz.timeout_s) && cl.fuzz.timeout_s > 0))
    return fmt::format("--timeout {}: must be a positive number of seconds", cl.fuzz.timeout_s);
  if (cl.size != 0 && !(std::isfinite(cl.size) && cl.size > 0))
    return fmt::format("--size {}: must be a positive finite length", cl.size);
  return std::nullopt;
}

bool is_campaign_folder(const fs::path& dir) {
  std::ifstream in(dir / "fuzz.json");
  if (!in) return false;
  try {
    return Json::parse(in).contains("vtmesh_fuzz");
  } catch (const Json::exception&) {
    return false;
  }
}

// Makes DIR ready; an error message if it may not be used.
std::optional<std::string> prepare_folder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return fmt::format("-o {}: exists and is not a folder", dir.string());
    if (is_campaign_folder(dir)) {
      std::cerr << fmt::format("vtmesh fuzz: replacing the earlier campaign in {}\n", dir.string());
      fs::remove_all(dir / "samples", ec);
      fs::remove_all(dir / "base", ec);
      fs::remove(dir / "fuzz.json", ec);
    } else if (!fs::is_empty(dir, ec)) {
      return fmt::format("-o {}: the folder exists and is not a vtmesh fuzz campaign (it has no fuzz.json "
                         "of one); refusing to write into it",
                         dir.string());
    }
  }
  fs::create_directories(dir / "samples", ec);
  if (ec) throw IoError(fmt::format("vtmesh fuzz: cannot create '{}': {}", (dir / "samples").string(), ec.message()));
  return std::nullopt;
}

Json update_json(const std::optional<UpdateFigures>& u) {
  if (!u) return nullptr;
  return {{"fallback", u->fallback ? Json(*u->fallback) : Json(nullptr)},
          {"cells_meshed", u->cells_meshed},
          {"cells", u->cells},
          {"elements", {{"kept", u->kept}, {"removed", u->removed}, {"added", u->added}}},
          {"kept_share", u->kept_share},
          {"unchanged", u->unchanged}};
}

Json sample_json(const SampleResult& r, bool update) {
  auto opt = [](const std::optional<int>& v) { return v ? Json(*v) : Json(nullptr); };
  Json j = {{"index", r.index},
            {"defines", r.defines},
            {"outcome", r.outcome},
            {"reason", r.reason},
            {"failed_checks", r.failed_checks},
            {"signal", r.signal.empty() ? Json(nullptr) : Json(r.signal)}};
  if (!update) {
    j["exit_codes"] = {{"mesh", opt(r.mesh_exit)}, {"check", opt(r.check_exit)}};
    j["command"] = r.command;
    j["times_s"] = {{"mesh", r.mesh_s}, {"check", r.check_s}};
  } else {
    j["exit_codes"] = {{"update", opt(r.mesh_exit)}, {"check", opt(r.check_exit)}, {"diff", opt(r.diff_exit)}};
    j["command"] = r.command;
    j["times_s"] = {{"update", r.mesh_s}, {"check", r.check_s}, {"diff", r.diff_s}};
    j["update"] = update_json(r.update);
  }
  j["counts"] = r.counts;
  return j;
}

Json campaign_json(const CommandLine& cl, const std::vector<io::Override>& pins, const std::string& status) {
  Json pin_list = Json::array();
  for (const io::Override& p : pins) pin_list.push_back(p.name + "=" + p.value);
  return {{"vtmesh_fuzz", 1},
          {"status", status},
          {"model", cl.model},
          {"seed", cl.fuzz.seed},
          {"n", cl.fuzz.samples},
          {"size", cl.size > 0 ? Json(cl.size) : Json(nullptr)},
          {"pins", pin_list},
          {"jobs", cl.fuzz.jobs},
          {"timeout_s", cl.fuzz.timeout_s},
          {"update", cl.fuzz.update}};
}

void write_json(const fs::path& file, const Json& j) { io::write_text_atomically(file, j.dump(1) + "\n", "vtmesh fuzz"); }

std::string summary_lines(const std::vector<SampleResult>& results) {
  std::string out;
  for (const char* outcome : kOutcomes) {
    std::vector<const SampleResult*> of;
    for (const SampleResult& r : results)
      if (r.outcome == outcome) of.push_back(&r);
    out += fmt::format("  {:<8} {:>5}", outcome, of.size());
    const bool failure = std::string(outcome) == "invalid" || std::string(outcome) == "crashed";
    if (failure && !of.empty()) {
      out += "  reproduce:";
      for (std::size_t k = 0; k < of.size() && k < kShownCommands; ++k)
        out += fmt::format(" [{:04d}: {}] {}", of[k]->index, of[k]->reason, of[k]->command);
    } else if (!of.empty() && std::string(outcome) == "refused") {
      out += fmt::format("  e.g. sample {:04d}: {}", of[0]->index, of[0]->reason);
    }
    out += "\n";
  }
  return out;
}

FuzzConfig make_config(const CommandLine& cl) {
  FuzzConfig cfg;
  cfg.program = fs::read_symlink("/proc/self/exe").string();
  cfg.check_program = cl.fuzz.check_command.empty() ? std::vector<std::string>{cfg.program, "check"}
                                                    : std::vector<std::string>{cl.fuzz.check_command};
  cfg.diff_program = cl.fuzz.diff_command.empty() ? std::vector<std::string>{cfg.program, "diff"}
                                                  : std::vector<std::string>{cl.fuzz.diff_command};
  cfg.model = fs::absolute(cl.model).lexically_normal().string();  // commands that run from anywhere
  if (cl.size > 0) cfg.size = cl.size;
  cfg.timeout_s = cl.fuzz.timeout_s;
  cfg.dir = fs::absolute(cl.run).lexically_normal();
  cfg.jobs = cl.fuzz.jobs;
  cfg.update = cl.fuzz.update;
  return cfg;
}

// --update: meshes the defaults into DIR/base/run; on failure writes fuzz.json, says why and
// returns the exit code (3 for an environment failure, else 1).
std::optional<int> mesh_base(const CommandLine& cl, const FuzzConfig& cfg, const std::vector<io::Override>& pins, Json& base) {
  std::vector<std::string> pin_list;
  for (const io::Override& p : pins) pin_list.push_back(p.name + "=" + p.value);
  const BaseRun b = run_base(cfg, pin_list);
  base = {{"command", b.command}, {"failure", b.failure.empty() ? Json(nullptr) : Json(b.failure)}, {"time_s", b.seconds}};
  if (b.failure.empty()) return std::nullopt;
  const std::string why = fmt::format("--update: meshing the model's defaults (the base run of every sample) failed: {}; "
                                      "see {} (reproduce: {})",
                                      b.failure, (cfg.dir / "base" / "mesh.log").string(), b.command);
  Json j = campaign_json(cl, pins, "stopped: base run failed: " + b.failure);
  j["base"] = base;
  write_json(cfg.dir / "fuzz.json", j);
  if (b.environment) throw IoError("vtmesh fuzz: campaign stopped: " + why);
  std::cerr << "vtmesh fuzz: error: " << why << "\n";
  return 1;
}

}  // namespace

void add_fuzz_command(CLI::App& app, CommandLine& cl) {
  auto* fuzz = app.add_subcommand("fuzz", "a perturbation campaign: mesh and check samples of the model's parameter ranges");
  fuzz->add_option("MODEL", cl.model, "an OpenSCAD model (.scad)")->required();
  fuzz->add_option("-n", cl.fuzz.samples, "number of samples (default 10)");
  fuzz->add_option("--seed", cl.fuzz.seed, "seed of the random samples (default 1)");
  fuzz->add_option("-D", cl.defines, "pin a parameter: -D NAME=VALUE")->type_name("NAME=VALUE")->allow_extra_args(false);
  fuzz->add_option("--jobs", cl.fuzz.jobs, "samples run at a time (default 1)");
  fuzz->add_option("--size", cl.size, "target element size passed to vtmesh mesh");
  fuzz->add_option("--timeout", cl.fuzz.timeout_s, "seconds after which a sample is killed (default 600)");
  fuzz->add_option("-o", cl.run, "the campaign folder")->required();
  fuzz->add_flag("--update", cl.fuzz.update,
                 "mesh the defaults once, then each sample as a `vtmesh update` of that run, checked and diffed");
  fuzz->add_option("--check-command", cl.fuzz.check_command, "program run instead of `vtmesh check` (tests)")->group("");
  fuzz->add_option("--diff-command", cl.fuzz.diff_command, "program run instead of `vtmesh diff` (tests)")->group("");
  fuzz->callback([&cl] { cl.command = "fuzz"; });
}

int run_fuzz(const CommandLine& cl) {
  const auto t0 = std::chrono::steady_clock::now();
  if (const auto bad = bad_arguments(cl)) return usage_error(*bad);
  const auto params = io::read_parameters(cl.model);
  std::vector<io::Override> pins;
  for (const std::string& d : cl.defines) pins.push_back(io::parse_override(d));
  io::validate_pins(params, pins, cl.model);
  const auto samples = io::draw_samples(params, pins, cl.fuzz.seed, static_cast<std::size_t>(cl.fuzz.samples));
  if (const auto bad = prepare_folder(cl.run)) return usage_error(*bad);

  const FuzzConfig cfg = make_config(cl);
  write_json(cfg.dir / "fuzz.json", campaign_json(cl, pins, "running"));
  Json base;
  if (cfg.update)
    if (const auto rc = mesh_base(cl, cfg, pins, base)) return *rc;

  Progress progress = Progress::on_terminal(cl.fuzz.samples);
  std::map<std::string, int> tally;
  const auto results = run_campaign(cfg, samples, [&](const SampleResult& r, std::size_t) {
    ++tally[r.outcome];
    progress.stage(fmt::format("{} valid, {} refused, {} invalid, {} crashed", tally["valid"], tally["refused"],
                               tally["invalid"], tally["crashed"]));
  });
  progress.finish();

  std::string environment;
  for (const SampleResult& r : results)
    if (!r.environment_failure.empty() && environment.empty())
      environment = fmt::format("sample {:04d}: {}", r.index, r.environment_failure);
  Json j = campaign_json(cl, pins, environment.empty() ? "done" : "stopped: " + environment);
  if (cfg.update) j["base"] = base;
  j["samples"] = Json::array();
  Json summary = Json::object();
  for (const char* o : kOutcomes) summary[o] = {{"count", 0}, {"samples", Json::array()}};
  for (const SampleResult& r : results) {
    j["samples"].push_back(sample_json(r, cfg.update));
    if (!r.outcome.empty()) {
      summary[r.outcome]["count"] = summary[r.outcome]["count"].get<int>() + 1;
      summary[r.outcome]["samples"].push_back(r.index);
    }
  }
  if (cfg.update) summary["update"] = update_summary(results);
  j["summary"] = summary;
  const double total = seconds_since(t0);
  j["time_s"] = total;
  write_json(cfg.dir / "fuzz.json", j);
  if (!environment.empty()) throw IoError("vtmesh fuzz: campaign stopped: " + environment);

  std::cout << fmt::format("{}: {} samples (seed {}), {} at a time, {:.1f} s; {}\n", cl.model, results.size(), cl.fuzz.seed,
                           cl.fuzz.jobs, total, (cfg.dir / "fuzz.json").string())
            << summary_lines(results);
  if (cfg.update) std::cout << "  update   " << update_summary_line(summary["update"]) << "\n";
  return summary["invalid"]["count"].get<int>() + summary["crashed"]["count"].get<int>() > 0 ? 1 : 0;
}

}  // namespace vtm::app
