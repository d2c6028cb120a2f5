// SPDX-License-Identifier: AGPL-3.0-or-later
/// The programs the tests check our files with: `vtmesh check` (the repository's own checker),
/// meshio 5 and Gmsh, run as programs. Paths come from tests/support/test_paths.h.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/test_paths.h"

namespace vtm::test {

/// A path quoted for the shell.
std::string shell_quoted(const std::filesystem::path& p);

/// `vtmesh check <args> --json <dir>/check.json`: its exit code, printed text and JSON report
/// (null if it wrote none), keys in the order written.
struct CheckReport {
  int exit_code = -1;
  std::string output;
  nlohmann::ordered_json json;
};
CheckReport vtmesh_check(const std::filesystem::path& dir, const std::string& args);

/// Runs `script` with Debian's python3 (written to a file in `dir` first).
CommandResult run_python(const std::filesystem::path& dir, const std::string& script);

/// Cell counts by meshio type name ("hexahedron", "wedge", ...) of the file as meshio reads
/// it, or a map with the single key "error" and the output.
std::map<std::string, long> meshio_cell_counts(const std::filesystem::path& dir,
                                               const std::filesystem::path& file);

/// True if /usr/bin/gmsh (or gmsh on PATH) runs.
bool has_gmsh();

/// What Gmsh reads of a deck: it converts it with `gmsh -0 deck -o out.msh` (MSH 4.1, tags
/// kept) and the counts come from the $Elements section, keyed by Gmsh element type (5 hex,
/// 6 prism, 7 pyramid, 4 tet, 3 quad, 2 triangle); also "nodes", "min_tag", "max_tag" and
/// "exit_code". Any Gmsh "Error" line is reported as "errors" (a count).
std::map<std::string, long> gmsh_counts(const std::filesystem::path& dir,
                                        const std::filesystem::path& deck);

}  // namespace vtm::test
