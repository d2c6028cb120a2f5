// SPDX-License-Identifier: AGPL-3.0-or-later
/// vtmesh fuzz MODEL [-n N] [--seed S] [-D NAME=VALUE]... [--jobs J] [--size H]
///                   [--timeout SECONDS] -o DIR
/// A perturbation campaign: N samples of the model's Customizer parameters
/// (io/fuzz_sampler.h; -D pins a parameter), each meshed and checked against its own
/// surface by child processes (app/fuzz_campaign.h). Writes DIR/fuzz.json (the campaign's
/// settings, every sample with its -D list, outcome, reason, failed checks, signal, exit
/// codes, reproducing command, times and counts, and a summary per outcome) and prints one
/// line per outcome. DIR must be absent, empty or an earlier campaign's folder (whose
/// fuzz.json and samples/ are replaced; nothing else in it is touched); any other existing
/// path is refused with exit 2.
/// Exit: 0 every sample valid or refused, 1 some invalid or crashed (or a bad model or -D),
/// 2 bad command line or DIR, 3 environment failure (the campaign stops).
#pragma once

#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace vtm::app {

void add_fuzz_command(CLI::App& app, CommandLine& cl);
int run_fuzz(const CommandLine& cl);

}  // namespace vtm::app
