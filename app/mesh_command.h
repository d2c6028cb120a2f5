// SPDX-License-Identifier: AGPL-3.0-or-later
/// vtmesh mesh MODEL [-D NAME=VALUE]... -o RUN [--size H] [--reasoners LIST] [--keep-invalid DIR]
/// Decomposes, solves the meshing recipe and meshes the model all-hex (paper §3.2–§3.5), then
/// writes RUN/: mesh.bdf (one PSOLID per analysis cell), interfaces.bdf (CQUAD4 per face, one
/// PID per face, only the GRIDs they use), mesh.vtu, model.stl, cds.sqlite, report.json (all
/// byte-identical on a rerun) and timings.json (the stage times). RUN is written whole into a
/// temporary folder beside it and renamed at the end (io/run_folder.h): on any error it is
/// left as it was, and a folder that is not a vtmesh run is refused (UsageError) before any
/// work. A size too fine (app/mesh_size.h: > 1e8 hexes) or a --size too coarse for a face is
/// an InputError naming the size that works; the DEFAULT size too coarse for a face is no
/// error: the model is meshed at the largest size that works (app/mesh_size.h), stderr says
/// "the default size X is too coarse for face F; meshed with Y", and report.json records it
/// under "size" ({"used", "from": "--size" | "default" | "finer than the default", and then
/// "default" and "too_coarse_for"}). Any other meshing failure is internal. Residual cells
/// are filled with pyramids and tets (hexmesh/cell_mesher.h); one that cannot be is an
/// InputError naming it, what failed, and every residual cell's box and design faces
/// (app/cell_labels.h).
/// Self-check: before RUN is started, the mesh is verified as `vtmesh check --ref` would
/// (app/mesh_verification.h, the model's surface as the reference); a failure throws
/// ContractError (exit 4) with the failed checks in terms of cells, and RUN is left as it was.
/// --keep-invalid DIR (a run folder of its own, refused like RUN if it is a user's folder,
/// before any work) then receives the invalid mesh, its report.json holding the verdict
/// under "check". timings.json has check_s (inside total_s).
#pragma once

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "app/commands.h"
#include "app/pipeline.h"
#include "app/mesh_verification.h"
#include "app/progress.h"
#include "hexmesh/cell_mesher.h"
#include "hexmesh/quality.h"
#include "io/run_folder.h"
#include "vt/cds.h"
#include "vt/mesh_attributes.h"

namespace vtm::app {

int run_mesh(const CommandLine& cl);

/// The files a mesh run folder may hold (io/run_folder.h).
const std::set<std::string>& mesh_run_files();

/// What `vtmesh update` adds to a run it writes whole (app/update_command.h): the files of the
/// run it started from, copied into RUN/previous/, and its fields of report.json.
struct UpdateRecord {
  std::filesystem::path previous;   // the run folder being updated
  nlohmann::ordered_json report;    // added to report.json, after the fields of a mesh run
  vt::Cds base;                     // the CDS the run's is recorded over (record_pipeline)
};

/// report.json; with `check` (an invalid mesh kept by --keep-invalid) also "check": the verdict.
/// "size": the element size used, and where it came from ("--size", "default", or "finer
/// than the default" with the default and the face it was too coarse for). "reasoners": the
/// sequence that made the decomposition (the default, its fallback, or --reasoners).
/// Pre: cm's properties are 1..cm.cells.size(), cm.cells[i] the cell of attrs.sweeps[i], then
/// the residual cells in the order of attrs.residual.
nlohmann::ordered_json mesh_report(const CommandLine& cl, const Pipeline& p, const hexmesh::CellMeshes& cm,
                                   const vt::MeshAttributes& attrs, const hexmesh::QualitySummary& q,
                                   const MeshVerdict* check);
/// The scaled Jacobians of the hexes alone (report.json's "quality"; the pyramids and tets of
/// residual cells have their own figures, per cell).
hexmesh::QualitySummary hex_quality(const hexmesh::CellMeshes& cm);

/// Writes `j` (indented by 2, a final newline) atomically.
void write_json(const std::filesystem::path& file, const nlohmann::ordered_json& j);

/// Copies the run files of `from` (not its previous/) into run's RUN.tmp/previous/.
void copy_previous(io::RunFolder& run, const std::filesystem::path& from);

/// A meshed pipeline, as run_mesh has it before the self-check.
struct MeshedRun {
  const Pipeline& pipeline;
  const vt::MeshAttributes& attributes;
  const hexmesh::CellMeshes& meshes;
  double mesh_s = 0;
  std::chrono::steady_clock::time_point started;  // for total_s
  const UpdateRecord* update = nullptr;           // an update meshed afresh (its fallback)
};

/// The second half of run_mesh: the self-check, and RUN.tmp written meanwhile on a second
/// thread, then RUN.tmp committed as RUN (returns 0), or, when the check fails, RUN.tmp
/// removed (RUN left as it was), `keep` (if any) written with the invalid mesh and
/// ContractError thrown. Tests hand it a mesh with a known defect.
/// Pre: `run` (and `keep`) opened on cl.run (cl.keep_invalid) with mesh_run_files().
int write_verified_run(const CommandLine& cl, io::RunFolder& run, std::optional<io::RunFolder>& keep, const MeshedRun& m,
                       Progress& progress);

}  // namespace vtm::app
