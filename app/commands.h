// SPDX-License-Identifier: AGPL-3.0-or-later
/// The vtmesh commands:
///   vtmesh params  MODEL [--json]                          the model's parameters
///   vtmesh inspect MODEL [-D NAME=VALUE]... [--json] [--cds FILE]
///                                                         the design topology (and its CDS)
///   vtmesh decompose MODEL [-D NAME=VALUE]... [--reasoners LIST] [--size H] [--json] [--cds FILE]
///                                                         cells, strategies, meshing recipe
///   vtmesh check DECK [--ref STL] [--tol T] [--json FILE]   verify a deck (app/check_command.h)
///   vtmesh render RUN [-o PICTURE.png] [--color cell|quality] [--view iso|x|y|z] [--size WxH]
///                                                         a picture of RUN/mesh.vtu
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
  struct Render {                   // render RUN (in run above), app/render_command.h
    std::string picture;            // -o PICTURE.png ("" : RUN/mesh.png)
    std::string color = "cell";     // --color cell|quality
    std::string view = "iso";       // --view iso|x|y|z
    std::string size = "1200x900";  // --size WxH
  } render;
};

void add_commands(CLI::App& app, CommandLine& cl);

/// Runs the parsed command; returns the exit code. Throws vtm::InputError / IoError.
int run(const CommandLine& cl);

}  // namespace vtm::app
