// SPDX-License-Identifier: AGPL-3.0-or-later
/// vtmesh fuzz MODEL [-n N] [--seed S] [-D NAME=VALUE]... [--jobs J] [--size H]
///                   [--timeout SECONDS] [--update] -o DIR
/// A perturbation campaign: N samples of the model's Customizer parameters
/// (io/fuzz_sampler.h; -D pins a parameter), each meshed and checked against its own
/// surface by child processes (app/fuzz_campaign.h). Writes DIR/fuzz.json (the campaign's
/// settings, every sample with its -D list, outcome, reason, failed checks, signal, exit
/// codes, reproducing command, times and counts, and a summary per outcome) and prints one
/// line per outcome. With --update (app/fuzz_update.h) the defaults are meshed once into
/// DIR/base/run and every sample is an update of a copy of it, checked and diffed; fuzz.json
/// then has "base", each sample's "update" figures (fallback, cells_meshed, cells, elements
/// kept / removed / added, kept_share) and summary "update" (updated locally vs. fell back
/// with the reasons counted, kept share medians), and one more line is printed: "kept share
/// median X %, N of M updated locally". A base run that fails ends the campaign (exit 1, or 3
/// for an environment failure) before any sample. DIR must be absent, empty or an earlier
/// campaign's folder (whose fuzz.json, samples/ and base/ are replaced; nothing else in it is
/// touched); any other existing path is refused with exit 2.
/// Exit: 0 every sample valid or refused, 1 some invalid or crashed (or a bad model or -D),
/// 2 bad command line or DIR, 3 environment failure (the campaign stops).
#pragma once

#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace vtm::app {

void add_fuzz_command(CLI::App& app, CommandLine& cl);
int run_fuzz(const CommandLine& cl);

}  // namespace vtm::app
