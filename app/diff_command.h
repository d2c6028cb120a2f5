// SPDX-License-Identifier: AGPL-3.0-or-later
/// vtmesh diff OLD.bdf NEW.bdf [--tol T] [--json FILE]
/// What of OLD survives in NEW (io/bdf_diff.h): a summary table on stdout, every figure in
/// the JSON file. Exit 0 on success whatever the decks' differences, 2 if a deck is unusable
/// (missing, unreadable, an id twice) or the tolerance is not a finite number >= 0.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "app/commands.h"
#include "io/bdf_diff.h"

namespace vtm::app {

void add_diff_command(CLI::App& app, CommandLine& cl);
int run_diff(const CommandLine& cl);

/// The summary table (one line for nodes, one for elements, one per PID).
std::string diff_text(const io::BdfDiff& d, const std::string& old_deck, const std::string& new_deck);
/// Every figure, keys as in the table's header (snake_case), PIDs as strings in ascending order.
std::string diff_json(const io::BdfDiff& d, const std::string& old_deck, const std::string& new_deck);

}  // namespace vtm::app
