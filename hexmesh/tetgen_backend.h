// SPDX-License-Identifier: AGPL-3.0-or-later
/// The TetGen wall (README.md, "Toolchain notes": TetGen): the one translation unit that
/// includes tetgen.h (tests/app/layering_test.cpp). It tetrahedralizes a closed triangulated
/// surface (a PLC) keeping every boundary triangle and point as it is, for the tet part of a
/// residual cell (hexmesh/residual_fill.h, paper §3.5).
///
/// Switches: p (PLC), Y (no Steiner point on the boundary: the input triangles are tet faces
/// as given), J (no input point dropped, so output point i is input point i for every i <
/// points.size(); new interior points follow), q (radius-edge bound), a (volume bound), Q
/// (quiet), z (zero-based). TetGen carves the region around each hole point (bounded by the
/// surface) before refining; every other closed region the surface bounds is meshed.
///
/// Isolation: TetGen runs in a forked child process. Debian's libtet 1.5 (built with
/// TETLIBRARY) throws an int on failure, but its terminatetetgen() frees the mesh's memory
/// before throwing and the mesh's destructor frees it again while the exception unwinds (the
/// SIGSEGV seen on a self-intersecting surface is in ~memorypool under freememory under
/// tetrahedralize): a failure may kill the process that called TetGen. In the child
/// a failure only kills the child; fd 1 and 2 point at an anonymous temporary file (so TetGen
/// never prints to the terminal, and what it says goes into the Diagnostic), the parent's
/// crash handlers are reset to the default, and the result comes back through a second
/// temporary file. The child ends with _exit (no atexit handler, no stdio flush of the
/// parent's buffers: stdout and stderr are flushed before the fork). Other threads of the
/// caller (the CLI writes files on std::async threads) do not run in the child; TetGen there
/// uses only malloc and stdio, whose locks glibc resets in a forked child (POSIX alone
/// promises only async-signal-safe calls after fork in a threaded process). Cost: one fork
/// and a copy of the result, small next to the tetrahedralization.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/expected.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh {

struct TetgenInput {
  std::vector<kernel::Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into points
  double radius_edge = 1.5;                              // TetGen's q; 0: no quality refinement
  double max_volume = 0;                                 // TetGen's a; 0: no volume bound
  std::vector<kernel::Vec3> holes;                       // a point inside each region to leave empty
};

struct TetgenOutput {
  std::vector<kernel::Vec3> points;                  // the input points first, then TetGen's new points
  std::vector<std::array<std::uint32_t, 4>> tets;    // indices into points, TetGen's orientation
};

/// Pre (ContractError): every triangle index < points.size(); radius_edge and max_volume >= 0
///      and finite; holes finite.
/// Post: output.points[i] == input.points[i] for i < input.points.size() (checked: else the
///      error "tetgen_moved").
/// Errors: "tetgen": TetGen failed; the message says how (the code it threw and what it means,
///      1 out of memory, 2 internal error, 3 self-intersecting surface, 4 a very small input
///      feature, 5 two very close facets, 10 input error; or, as libtet 1.5 does on every
///      failure, the signal its clean-up died of) and ends with what TetGen printed;
///      entities[0] is the code or "signal <n>".
///      IoError (thrown): no temporary file, no fork, or a truncated result.
Expected<TetgenOutput> tetgen_tetrahedralize(const TetgenInput& input);

}  // namespace vtm::hexmesh
