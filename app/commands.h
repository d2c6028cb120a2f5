// SPDX-License-Identifier: AGPL-3.0-or-later
/// The vtmesh commands:
///   vtmesh params  MODEL [--json]                          the model's parameters
///   vtmesh inspect MODEL [-D NAME=VALUE]... [--json] [--cds FILE]
///                                                         the design topology (and its CDS)
///   vtmesh decompose MODEL [-D NAME=VALUE]... [--reasoners LIST] [--size H] [--json] [--cds FILE]
///                                                         cells, strategies, meshing recipe
///   vtmesh check DECK [--ref STL] [--tol T] [--json FILE]   verify a deck (app/check_command.h)
#pragma once

#include <CLI/CLI.hpp>

#include "app/check_command.h"

#include <string>
#include <vector>

namespace vtm::app {

struct CommandLine {
  std::string command;              // "params", "inspect"
  std::string model;
  std::vector<std::string> defines;  // -D NAME=VALUE, in the order given
  bool json = false;
  bool timings = false;             // stage times on stderr (for scripts/bench)
  std::string cds;                  // inspect/decompose --cds FILE: also write the CDS there
  std::string reasoners;            // decompose --reasoners thin-sheet,sweepable,prism
  double size = 0;                  // decompose/mesh --size H (0: diagonal / 40)
  std::string run;                  // mesh -o RUN
  // vtmesh check
  CheckArgs check;
};

void add_commands(CLI::App& app, CommandLine& cl);

/// Runs the parsed command; returns the exit code. Throws vtm::InputError / IoError.
int run(const CommandLine& cl);

}  // namespace vtm::app
