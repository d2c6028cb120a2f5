// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/diff_command.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "io/atomic_write.h"
#include "kernel/error.h"

namespace vtm::app {
namespace {

using Json = nlohmann::ordered_json;

Json pid_json(const io::PidDiff& p) {
  return {{"old", p.old_count},
          {"new", p.new_count},
          {"kept", p.kept},
          {"moved", p.moved},
          {"reused_id", p.reused_id},
          {"removed", p.removed},
          {"added", p.added},
          {"pid_changed_out", p.pid_changed_out},
          {"pid_changed_in", p.pid_changed_in},
          {"nodes", {{"kept", p.nodes_kept}, {"moved", p.nodes_moved}, {"removed", p.nodes_removed},
                     {"added", p.nodes_added}}},
          {"untouched", p.untouched()}};
}

}  // namespace

void add_diff_command(CLI::App& app, CommandLine& cl) {
  auto* diff = app.add_subcommand("diff", "compare two bulk-data decks by GRID and element id (what of OLD survives in NEW)");
  diff->add_option("OLD", cl.diff.old_deck, "the old deck (.bdf)")->required();
  diff->add_option("NEW", cl.diff.new_deck, "the new deck (.bdf)")->required();
  diff->add_option("--tol", cl.diff.tol, "coordinate tolerance (default 1e-6 x the bounding-box diagonal of OLD)");
  diff->add_option("--json", cl.diff.json_file, "also write every figure to this JSON file");
  diff->callback([&cl] { cl.command = "diff"; });
}

std::string diff_text(const io::BdfDiff& d, const std::string& old_deck, const std::string& new_deck) {
  const io::NodeDiff& n = d.nodes;
  const io::ElementDiff& e = d.elements;
  std::string out = fmt::format("{} -> {} (tol {:.3g})\n", old_deck, new_deck, d.tol);
  out += fmt::format("  nodes:    old {}, new {}: kept {}, moved {} (max {:.3g}), removed {}, added {}\n", n.old_count,
                     n.new_count, n.kept, n.moved, n.max_move, n.removed, n.added);
  out += fmt::format(
      "  elements: old {}, new {}: kept {}, changed {} (moved {}, pid changed {}, id reused {}), removed {}, added {}\n",
      e.old_count, e.new_count, e.kept, e.changed(), e.moved, e.pid_changed, e.reused_id, e.removed, e.added);
  out += "  per property id (elements; pid_out/pid_in: same element, other PID):\n";
  out += fmt::format("    {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}\n", "pid", "old", "new", "kept",
                     "moved", "reused", "removed", "added", "pid_out", "pid_in");
  for (const auto& [pid, p] : d.pids)
    out += fmt::format("    {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}{}\n", pid, p.old_count,
                       p.new_count, p.kept, p.moved, p.reused_id, p.removed, p.added, p.pid_changed_out,
                       p.pid_changed_in, p.untouched() ? "  untouched" : "");
  std::size_t untouched = 0;
  for (const auto& [pid, p] : d.pids) untouched += p.untouched();
  out += fmt::format("  {} of {} property ids untouched\n", untouched, d.pids.size());
  return out;
}

std::string diff_json(const io::BdfDiff& d, const std::string& old_deck, const std::string& new_deck) {
  const io::NodeDiff& n = d.nodes;
  const io::ElementDiff& e = d.elements;
  Json j;
  j["old_file"] = old_deck;
  j["new_file"] = new_deck;
  j["tol"] = d.tol;
  j["nodes"] = {{"old", n.old_count}, {"new", n.new_count}, {"kept", n.kept},         {"moved", n.moved},
                {"removed", n.removed}, {"added", n.added},  {"max_move", n.max_move}, {"moved_examples", n.moved_examples}};
  j["elements"] = {{"old", e.old_count},
                   {"new", e.new_count},
                   {"kept", e.kept},
                   {"changed", e.changed()},
                   {"moved", e.moved},
                   {"pid_changed", e.pid_changed},
                   {"reused_id", e.reused_id},
                   {"removed", e.removed},
                   {"added", e.added},
                   {"moved_examples", e.moved_examples},
                   {"pid_changed_examples", e.pid_changed_examples},
                   {"reused_examples", e.reused_examples}};
  Json props = Json::object(), untouched = Json::array(), changed = Json::array();
  for (const auto& [pid, p] : d.pids) {
    props[std::to_string(pid)] = pid_json(p);
    (p.untouched() ? untouched : changed).push_back(pid);
  }
  j["properties"] = props;
  j["untouched_properties"] = untouched;
  j["changed_properties"] = changed;
  return j.dump(1) + "\n";
}

int run_diff(const CommandLine& cl) {
  if (cl.diff.tol && !(std::isfinite(*cl.diff.tol) && *cl.diff.tol >= 0)) {
    std::cerr << fmt::format("vtmesh diff: error: --tol {} is not a finite number >= 0\n", *cl.diff.tol);
    return 2;
  }
  io::BdfDiff d;
  try {
    d = io::diff_bdf(cl.diff.old_deck, cl.diff.new_deck, {.tol = cl.diff.tol});
  } catch (const InputError& e) {
    std::cerr << "vtmesh diff: error: " << e.what() << "\n";
    return 2;
  } catch (const IoError& e) {
    std::cerr << "vtmesh diff: error: " << e.what() << "\n";
    return 2;
  }
  if (!cl.diff.json_file.empty()) {
    io::write_text_atomically(cl.diff.json_file, diff_json(d, cl.diff.old_deck, cl.diff.new_deck), "vtmesh diff --json");
  }
  std::cout << diff_text(d, cl.diff.old_deck, cl.diff.new_deck);
  return 0;
}

}  // namespace vtm::app
