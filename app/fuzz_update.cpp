// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/fuzz_update.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "kernel/error.h"

namespace vtm::app {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::size_t count_at(const Json& j, const char* object, const char* key) {
  if (!j.contains(object) || !j[object].is_object()) return 0;
  const Json& v = j[object].value(key, Json());
  return v.is_number_unsigned() || v.is_number_integer() ? v.get<std::size_t>() : 0;
}

// The kept cells of report.json whose property id the diff does not list as untouched.
std::vector<std::string> untouched_problems(const Json& report, const Json& diff) {
  std::set<std::int64_t> remeshed, untouched;
  for (const Json& c : report["update"].value("remeshed_cells", Json::array())) remeshed.insert(c.get<std::int64_t>());
  for (const Json& p : diff.value("untouched_properties", Json::array())) untouched.insert(p.get<std::int64_t>());
  std::vector<std::string> out;
  for (const Json& cell : report.value("cells", Json::array())) {
    const std::int64_t id = cell.value("id", std::int64_t{-1}), pid = cell.value("property_id", std::int64_t{-1});
    if (remeshed.count(id) || untouched.count(pid)) continue;
    const Json p = diff.contains("properties") ? diff["properties"].value(std::to_string(pid), Json::object()) : Json::object();
    out.push_back(fmt::format("kept cell {} (PID {}) is not untouched in the diff: {} of its {} old elements kept, {} in "
                              "the new deck",
                              id, pid, p.value("kept", 0), p.value("old", 0), p.value("new", 0)));
  }
  return out;
}

}  // namespace

fs::path base_run_dir(const FuzzConfig& cfg) { return cfg.dir / "base" / "run"; }

std::vector<std::string> base_argv(const FuzzConfig& cfg, const std::vector<std::string>& pins) {
  std::vector<std::string> argv{cfg.program, "mesh", cfg.model};
  for (const std::string& d : pins) argv.insert(argv.end(), {"-D", d});
  if (cfg.size) argv.insert(argv.end(), {"--size", fmt::format("{}", *cfg.size)});
  argv.insert(argv.end(), {"-o", base_run_dir(cfg).string()});
  return argv;
}

std::vector<std::string> update_argv(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines) {
  std::vector<std::string> argv{cfg.program, "update", (sample_dir(cfg, index) / "run").string(), cfg.model};
  for (const std::string& d : defines) argv.insert(argv.end(), {"-D", d});
  return argv;
}

std::vector<std::string> diff_argv(const FuzzConfig& cfg, std::size_t index) {
  const fs::path run = sample_dir(cfg, index) / "run";
  std::error_code ec;
  const fs::path previous = run / "previous" / "mesh.bdf";
  const fs::path old = fs::exists(run / "mesh.bdf", ec) && !fs::exists(previous, ec) ? base_run_dir(cfg) / "mesh.bdf" : previous;
  std::vector<std::string> argv = cfg.diff_program;
  argv.insert(argv.end(), {old.string(), (run / "mesh.bdf").string(), "--json", (sample_dir(cfg, index) / "diff.json").string()});
  return argv;
}

std::string update_sample_command(const FuzzConfig& cfg, std::size_t index, const std::vector<std::string>& defines,
                                  const std::vector<std::string>& check) {
  const std::string run = (sample_dir(cfg, index) / "run").string();
  return shell_command({"rm", "-rf", run}) + " && " + shell_command({"cp", "-r", base_run_dir(cfg).string(), run}) + " && " +
         shell_command(update_argv(cfg, index, defines)) + " && " + shell_command(check) + " && " +
         shell_command(diff_argv(cfg, index));
}

void copy_base_run(const FuzzConfig& cfg, std::size_t index) {
  const fs::path run = sample_dir(cfg, index) / "run";
  std::error_code ec;
  fs::remove_all(run, ec);
  if (!ec) fs::copy(base_run_dir(cfg), run, fs::copy_options::recursive, ec);
  if (ec)
    throw IoError(fmt::format("vtmesh fuzz: cannot copy the base run '{}' to '{}': {}", base_run_dir(cfg).string(),
                              run.string(), ec.message()));
}

Json unchanged_report(Json report) {
  std::size_t elements = 0;
  const Json counts = report.value("elements", Json::object());
  for (const auto& [card, n] : counts.items())
    if (n.is_number_unsigned()) elements += n.get<std::size_t>();
  report["update"] = {{"cells_meshed", 0},      {"remeshed_cells", Json::array()}, {"elements_kept", elements},
                      {"elements_removed", 0}, {"elements_added", 0},             {"fallback", nullptr},
                      {"unchanged", true}};
  return report;
}

std::optional<UpdateFigures> update_figures(const Json& report) {
  if (!report.is_object() || !report.contains("update") || !report["update"].is_object()) return std::nullopt;
  const Json& u = report["update"];
  UpdateFigures f;
  const Json why = u.value("fallback", Json());
  if (!why.is_null()) f.fallback = why.is_string() ? why.get<std::string>() : why.dump();
  f.cells_meshed = count_at(report, "update", "cells_meshed");
  f.cells = report.value("cells", Json::array()).size();
  f.kept = count_at(report, "update", "elements_kept");
  f.removed = count_at(report, "update", "elements_removed");
  f.added = count_at(report, "update", "elements_added");
  f.unchanged = u.value("unchanged", false);
  f.kept_share = f.kept + f.added == 0 ? 0.0 : static_cast<double>(f.kept) / static_cast<double>(f.kept + f.added);
  return f;
}

std::vector<std::string> update_problems(const Json& report, const Json& diff) {
  const auto f = update_figures(report);
  VTM_REQUIRE(f.has_value(), "update_problems: the report has no \"update\" object");
  // A fallback numbers its mesh above the stored run's ids too: no id is reused either way.
  std::vector<std::string> out;
  if (const std::size_t reused = count_at(diff, "elements", "reused_id"); reused > 0) {
    const Json examples = diff["elements"].value("reused_examples", Json::array());
    out.push_back(fmt::format("{} element ids reused (e.g. {})", reused, examples.dump()));
  }
  const auto kept = untouched_problems(report, diff);
  out.insert(out.end(), kept.begin(), kept.end());
  const std::pair<const char*, std::size_t> figures[] = {{"kept", f->kept}, {"removed", f->removed}, {"added", f->added}};
  for (const auto& [name, reported] : figures)
    if (count_at(diff, "elements", name) != reported)
      out.push_back(fmt::format("report.json elements_{} {} but the diff counts {}", name, reported,
                                count_at(diff, "elements", name)));
  return out;
}

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

Json update_summary(const std::vector<SampleResult>& results) {
  std::vector<double> all, local;
  std::map<std::string, int> reasons;
  for (const SampleResult& r : results) {
    if (!r.update) continue;
    all.push_back(r.update->kept_share);
    if (r.update->fallback)
      ++reasons[*r.update->fallback];
    else
      local.push_back(r.update->kept_share);
  }
  auto opt = [](const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); };
  Json why = Json::object();
  for (const auto& [reason, count] : reasons) why[reason] = count;
  const auto unchanged = std::count_if(results.begin(), results.end(), [](const SampleResult& r) { return r.update && r.update->unchanged; });
  return {{"updated", all.size()},
          {"local", local.size()},
          {"unchanged", unchanged},
          {"fell_back", all.size() - local.size()},
          {"fallback_reasons", why},
          {"kept_share_median", opt(median(all))},
          {"kept_share_median_local", opt(median(local))}};
}

std::string update_summary_line(const Json& summary) {
  const Json& m = summary["kept_share_median"];
  std::string out = fmt::format("kept share median {}, {} of {} updated locally",
                                m.is_null() ? std::string("-") : fmt::format("{:.1f} %", 100 * m.get<double>()),
                                summary["local"].get<std::size_t>(), summary["updated"].get<std::size_t>());
  if (summary["fell_back"].get<std::size_t>() > 0) {
    out += fmt::format(", {} fell back:", summary["fell_back"].get<std::size_t>());
    for (const auto& [reason, count] : summary["fallback_reasons"].items()) out += fmt::format(" [{}x] {};", count.get<int>(), reason);
    out.pop_back();
  }
  return out;
}

}  // namespace vtm::app
