// SPDX-License-Identifier: AGPL-3.0-or-later
/// vtmesh update RUN MODEL [-D NAME=VALUE]... [--full] [--json]
///
/// The design-change update (paper §4–§5): RUN holds the mesh of an earlier variant of MODEL
/// (written by `vtmesh mesh` or an earlier update); the variant given by the -D values (as
/// `vtmesh mesh` would read them) replaces it. The stored decomposition is carried onto the
/// variant (app/update_plan.h carry_decomposition, vt/carry_forward.h); where it does not
/// hold, the variant is decomposed afresh with the reasoner sequence and element size RUN
/// recorded, the stored run's thin-sheet pairs taken first (app/update_plan.h stored_pairs),
/// so that a change of proportions keeps the cells. Every cell whose sweep and geometry are those of
/// the stored run keeps its mesh — nodes, elements and cards byte for byte — and only the
/// other cells are meshed again, against the frozen face meshes of their kept neighbours,
/// their new nodes and elements numbered above RUN's largest ids (app/update_plan.h,
/// app/update_local.h). mesh.bdf and interfaces.bdf are spliced (io/bdf.h splice_bdf).
///
/// When no local update is possible (a recipe the kept values make infeasible without naming a
/// kept cell, a region that cannot be meshed or checked even when grown by rings of cells) or
/// with --full, the variant is meshed afresh with the recorded sequence and size (its ids too
/// above RUN's), and report.json says why under "fallback".
///
/// RUN is rewritten as a whole or not at all (io/run_folder.h): the new files are written into
/// RUN.tmp, the files RUN held are copied into RUN.tmp/previous/, and RUN.tmp replaces RUN
/// only after the self-check passed. A deck edited since vtmesh wrote it (its hash differs from
/// the one cds.sqlite recorded) is not spliced: the command stops (exit 1) and suggests --full.
/// An update with no change (the same source, the same -D values, every cell kept) changes
/// nothing on disk.
///
/// report.json: the fields of a mesh run (cells with their property ids), then "update":
/// {"from": the stored source hash, "correspondence": "by index" | "by geometry" | null (meshed
/// afresh), "decomposition": "carried forward" (the stored VT history replayed on the variant,
/// vt/carry_forward.h) | "decomposed afresh: " and why | null (meshed afresh), "classification" (§4.1: vertices, edges, faces, bodies; cells), "cells_meshed",
/// "remeshed_cells" [cell ids], "elements_kept", "elements_removed", "elements_added",
/// "region_grown": null or why the re-meshed region grew, "fallback": null or the reason}.
/// --json prints that object on stdout instead of the summary line.
#pragma once

#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace vtm::app {

void add_update_command(CLI::App& app, CommandLine& cl);
int run_update(const CommandLine& cl);

}  // namespace vtm::app
