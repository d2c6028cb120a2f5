// SPDX-License-Identifier: AGPL-3.0-or-later
/// STL surfaces (e.g. the reference surface of a run for `vtmesh check --ref`).
///
/// Binary: an 80-byte header "vtmesh" padded with zero bytes, the triangle count (uint32),
/// then per triangle the unit normal, the 3 corners (float32 each, little-endian) and a zero
/// uint16. float32 keeps 24 bits: coordinates are rounded to the nearest float.
/// ASCII: "solid vtmesh" ... "endsolid vtmesh", numbers in the shortest text that reads back
/// as the same double (std::to_chars), so no precision is lost.
/// The normal is (b - a) x (c - a) normalised, (0, 0, 0) for a degenerate triangle.
/// Source: the STL format as 3D Systems defines it; house style §10 (no timestamps).
/// Deviations: none.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "kernel/vec3.h"

namespace vtm::io {

enum class StlFormat { Binary, Ascii };

struct StlOptions {
  StlFormat format = StlFormat::Binary;
};

/// Writes the triangles (indices into `points`, counter-clockwise seen from outside for a
/// closed surface) to `file`, atomically (temporary file in the same folder, then rename).
/// Pre (ContractError): every index < points.size(); points finite; fewer than 2^32
/// triangles. Post: same input -> byte-identical file.
/// Throws IoError naming the file if it cannot be written; `file` is then untouched.
void write_stl(const std::filesystem::path& file, const std::vector<kernel::Vec3>& points,
               const std::vector<std::array<std::uint32_t, 3>>& triangles,
               const StlOptions& options = {});

/// A triangle soup read from STL, its corners welded where their coordinates are equal.
struct StlSurface {
  std::vector<kernel::Vec3> points;                       // in order of first appearance
  std::vector<std::array<std::uint32_t, 3>> triangles;    // in file order
};

/// Reads a binary or ASCII STL file. Binary is recognised by its exact size (84 + 50 n bytes
/// for the count n in bytes 80-83), as most readers do, since binary headers may start with
/// "solid"; anything else is read as ASCII ("vertex x y z" lines, three per facet).
/// Throws InputError "read_stl: '<file>': <cause>" for an ASCII file whose vertex count is
/// not a multiple of 3, an unreadable or non-finite number, or no triangle at all; IoError
/// if the file cannot be opened or read.
StlSurface read_stl(const std::filesystem::path& file);

}  // namespace vtm::io
