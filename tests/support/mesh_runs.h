// SPDX-License-Identifier: AGPL-3.0-or-later
/// `vtmesh mesh` and `vtmesh check` run as programs on one part, for the end-to-end tests: a
/// run's report, its check against the model's own surface, and the one notion of a valid mesh.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/external_tools.h"

namespace vtm::test {

/// A `vtmesh mesh` run: its exit code, printed text, RUN/report.json (null unless it exited 0)
/// and, once require_valid_mesh has checked it, `vtmesh check` of its deck.
struct MeshRun {
  int exit_code = -1;
  std::string output;
  nlohmann::json report;
  CheckReport check;
};

/// `vtmesh mesh <scad> -o <run> <args>`.
MeshRun vtmesh_mesh(const std::filesystem::path& scad, const std::filesystem::path& run, const std::string& args = "");

/// `vtmesh check RUN/mesh.bdf --ref RUN/model.stl`, its JSON written next to RUN.
CheckReport check_run(const std::filesystem::path& run);

/// From the check's JSON: whether every node of the deck is used by an element. A node no
/// element uses is a face mesh that the elements do not follow (the interface deck would then
/// disagree with the volume mesh).
bool every_grid_used(const nlohmann::ordered_json& check);

/// `vtmesh mesh` into `run` succeeds (REQUIRE) and vtmesh check passes against the model's
/// surface with every GRID used (CHECK). Returns the run, its check filled in.
MeshRun require_valid_mesh(const std::filesystem::path& scad, const std::filesystem::path& run,
                           const std::string& args = "");

}  // namespace vtm::test
