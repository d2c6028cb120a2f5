// SPDX-License-Identifier: AGPL-3.0-or-later
/// vtmesh mesh MODEL [-D NAME=VALUE]... -o RUN [--size H] [--reasoners LIST]
/// Decomposes, solves the meshing recipe and meshes the model all-hex (paper §3.2–§3.5), then
/// writes RUN/: mesh.bdf (one PSOLID per analysis cell), interfaces.bdf (CQUAD4 per face, one
/// PID per face, only the GRIDs they use), mesh.vtu, model.stl, cds.sqlite, report.json (all
/// byte-identical on a rerun) and timings.json (the stage times). RUN is written whole into a
/// temporary folder beside it and renamed at the end (io/run_folder.h): on any error it is
/// left as it was, and a folder that is not a vtmesh run is refused (UsageError) before any
/// work. A size too fine (app/mesh_size.h: > 1e8 hexes) or too coarse for a face is an
/// InputError naming the size that works; any other meshing failure is internal.
#pragma once

#include "app/commands.h"

namespace vtm::app {

int run_mesh(const CommandLine& cl);

}  // namespace vtm::app
