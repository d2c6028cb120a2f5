// SPDX-License-Identifier: AGPL-3.0-or-later
/// The vtmesh commands:
///   vtmesh params  MODEL [--json]                          the model's parameters
///   vtmesh inspect MODEL [-D NAME=VALUE]... [--json] [--cds FILE]
///                                                         the design topology (and its CDS)
///   vtmesh decompose MODEL [-D NAME=VALUE]... [--reasoners LIST] [--size H] [--json] [--cds FILE]
///                                                         cells, strategies, meshing recipe
///   vtmesh check DECK [--ref STL] [--tol T] [--json FILE]   verify a deck (app/check_command.h)
///   vtmesh update RUN MODEL [-D NAME=VALUE]... [--full] [--json]
///                                                         re-mesh what a design change touched
///   vtmesh render RUN [-o PICTURE.png] [--color cell|quality] [--view iso|x|y|z] [--size WxH]
///                                                         a picture of RUN/mesh.vtu
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/check_command.h"

namespace vtm::app {

struct CommandLine {
  std::string command;              // "params", "inspect"
  std::string model;
  std::vector<std::string> defines;  // -D NAME=VALUE, in the order given
  bool json = false;
  bool timings = false;             // stage times on stderr (for scripts/bench)
  bool faces = false;               // decompose: every face of every cell (role, place, neighbour)
  std::string cds;                  // inspect/decompose --cds FILE: also write the CDS there
  std::string reasoners;            // decompose --reasoners thin-sheet,sweepable,prism
  double size = 0;                  // decompose/mesh --size H (0: diagonal / 40)
  std::string run;                  // mesh -o RUN
  std::string keep_invalid;         // mesh --keep-invalid DIR: where an invalid mesh goes
  CheckArgs check;                  // check DECK [--ref STL] ... (app/check_command.h)
  struct Diff {                     // diff OLD NEW [--tol T] [--json FILE] (app/diff_command.h)
    std::string old_deck, new_deck;
    std::optional<double> tol;
    std::string json_file;
  } diff;
  struct Fuzz {                     // fuzz MODEL ... -o DIR (app/fuzz_command.h); also uses
    int samples = 10, jobs = 1;     // model, defines, size and run above
    std::uint64_t seed = 1;
    double timeout_s = 600;
    std::string check_command;      // hidden: the program run as `vtmesh check` (tests)
    bool update = false;            // --update: each sample an update of the defaults' run
    std::string diff_command;       // hidden: the program run as `vtmesh diff` (tests)
  } fuzz;
  struct Update {                   // update RUN MODEL ... (app/update_command.h; RUN in run)
    bool full = false;              // --full: mesh the variant afresh
  } update;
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
