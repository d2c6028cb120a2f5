// SPDX-License-Identifier: AGPL-3.0-or-later
/// vtmesh update RUN MODEL [-D NAME=VALUE]... [--full] [--json]
///
/// The design-change update (paper §4–§5): RUN holds the mesh of an earlier variant of MODEL
/// (written by `vtmesh mesh` or an earlier update); the variant given by the -D values (as
/// `vtmesh mesh` would read them) replaces it. The variant is decomposed with the reasoner
/// sequence and element size RUN recorded; every cell whose sweep and geometry are those of
/// the stored run keeps its mesh — nodes, elements and cards byte for byte — and only the
/// other cells are meshed again, against the frozen face meshes of their kept neighbours,
/// their new nodes and elements numbered above RUN's largest ids (app/update_plan.h,
/// app/update_local.h). mesh.bdf and interfaces.bdf are spliced (io/bdf.h splice_bdf).
///
/// When the update cannot be local — the variant's decomposition does not continue the stored
/// one, or --full — the variant is meshed afresh with the recorded sequence and size, and
/// report.json says why under "fallback".
///
/// RUN is rewritten as a whole or not at all (io/run_folder.h): the new files are written into
/// RUN.tmp, the files RUN held are copied into RUN.tmp/previous/, and RUN.tmp replaces RUN
/// only after the self-check passed. A deck edited since vtmesh wrote it (its hash differs from
/// the one cds.sqlite recorded) is not spliced: the command stops (exit 1) and suggests --full.
/// An update with no change (the same source, the same -D values, every cell kept) changes
/// nothing on disk.
///
/// report.json: the fields of a mesh run, then "update": {"from": the stored source hash,
/// "cells_meshed", "remeshed_cells" [cell ids], "elements_kept", "elements_removed",
/// "elements_added", "fallback": null or the reason}.
#pragma once

#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace vtm::app {

void add_update_command(CLI::App& app, CommandLine& cl);
int run_update(const CommandLine& cl);

}  // namespace vtm::app
