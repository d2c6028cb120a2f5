// SPDX-License-Identifier: AGPL-3.0-or-later
// vtmesh: the command line. Parses arguments, runs one command, maps failures to exit codes:
//   0 success, 1 bad input (the message names the file, entity or parameter),
//   2 bad command line, 3 environment failure (a program or file could not be used),
//   4 internal error (a bug: please report it).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>

#include "app/commands.h"
#include "app/process_heap.h"
#include "io/usage_error.h"
#include "kernel/error.h"

int main(int argc, char** argv) {
  vtm::app::tune_process_heap();  // app/process_heap.h: fewer page faults; results unchanged
  CLI::App app{"vtmesh: hexahedral meshing that survives design changes"};
  app.require_subcommand(1);
  vtm::app::CommandLine cl;
  vtm::app::add_commands(app, cl);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return vtm::app::run(cl);
  } catch (const vtm::InputError& e) {
    std::cerr << "vtmesh: error: " << e.what() << "\n";
    return 1;
  } catch (const vtm::UsageError& e) {
    std::cerr << "vtmesh: error: " << e.what() << "\n";
    return 2;
  } catch (const vtm::IoError& e) {
    std::cerr << "vtmesh: error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "vtmesh: internal error: " << e.what() << "\n";
    return 4;
  }
}
