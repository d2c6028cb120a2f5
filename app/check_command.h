// SPDX-License-Identifier: AGPL-3.0-or-later
/// vtmesh check DECK.bdf [--ref SURFACE.stl] [--tol T] [--ref-tol T] [--vol-tol R]
///                       [--area-tol R] [--json FILE]
/// Verifies a hex-dominant Nastran deck written by anyone (vtmesh, Gmsh, meshio): the hard
/// checks of hexmesh/mesh_check.h, element quality per type (io/vtk_quality.h) and the soft
/// figures. Prints one line per check, the counts, the quality distributions and a verdict.
/// Exit codes (its own): 0 valid, 1 invalid, 2 unusable input (the deck cannot be read or has
/// no usable solid element, the reference STL cannot be read), 3 if the JSON cannot be written.
///
/// --json FILE (written atomically), keys in this order:
///   deck, valid, checks {NAME: {ok, failures, summary, examples}} (in check order),
///   tol, nodes, used_nodes, elements {CHEXA, CPENTA, CPYRAM, CTETRA, CQUAD4, CTRIA3},
///   volume, boundary_area, boundary {quads, triangles}, bounding_box {min, max, diagonal},
///   hex_share {count, volume}, properties {PID: {elements, volume}},
///   quality {CARD: {MEASURE: {source, count, min, p05, mean, max, histogram, bins}}},
///   reference {file, triangles, area, volume, closed, max_distance, volume_relative_error,
///   area_relative_error} (with --ref), notes [..], timings_s {stage: s}.
/// Everything but timings_s is the same for the same input.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace vtm::app {

struct CheckArgs {
  std::string deck;
  std::string ref;   // reference STL, "" for none
  std::string json;  // --json FILE, "" for none
  double tol = 0;    // 0: 1e-6 x bounding-box diagonal of the used GRIDs
  double ref_tol = 0;
  double vol_tol = 1e-3;
  double area_tol = 1e-3;
};

/// Registers the subcommand; its callback sets `command` to "check".
void add_check_command(CLI::App& app, CheckArgs& args, std::string& command);

/// Runs it; returns the exit code above. Internal errors propagate (vtmesh exits 4).
int run_check(const CheckArgs& args);

}  // namespace vtm::app
