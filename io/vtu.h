// SPDX-License-Identifier: AGPL-3.0-or-later
/// VTK XML UnstructuredGrid (.vtu) for ParaView, written without VTK (README "Toolchain notes": VTK).
///
/// Every DataArray is format="binary": inline base64 of one block, the byte count (UInt32
/// or UInt64, the header_type) followed by the little-endian values, encoded together
/// (meshio 5 reads this in linear time; raw appended data would be quadratic for it).
/// Layout: PointData (node_id), CellData (element_id, pid, then the caller's int arrays as
/// Int64 and double arrays as Float64, in the given order), Points (Float64 x 3, the mesh's
/// nodes in order), Cells (connectivity and offsets Int64, types UInt8).
///
/// Cell types and node order from hexmesh/mesh.h (Nastran / Gmsh order):
///   Hex8 -> VTK_HEXAHEDRON 12, same order     Pyramid5 -> VTK_PYRAMID 14, same order
///   Tet4 -> VTK_TETRA 10, same order          Quad4 -> VTK_QUAD 9, Tri3 -> VTK_TRIANGLE 5
///   Wedge6 -> VTK_WEDGE 13 as (0 2 1 3 5 4): VTK wants the normal of (0,1,2) to point away
///             from (3,4,5), the opposite of the Nastran order (vtkWedge documentation;
///             meshio's vtk_to_meshio_order applies the same permutation).
/// Source: "VTK File Formats" (XML formats), vtkCellType.h; README "Toolchain notes": VTK.
/// Deviations: none.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "hexmesh/mesh.h"

namespace vtm::io {

using VtuDoubleArrays = std::vector<std::pair<std::string, std::vector<double>>>;
using VtuIntArrays = std::vector<std::pair<std::string, std::vector<std::int64_t>>>;

enum class VtuHeaderType { UInt32, UInt64 };

struct VtuOptions {
  VtuHeaderType header_type = VtuHeaderType::UInt64;
  bool ids = true;  // write node_id, element_id and pid
};

/// Writes `mesh` with per-element arrays to `file`, atomically (temporary file in the same
/// folder, then rename). Same input -> byte-identical file.
/// Pre (ContractError): every element node is a node of the mesh (node ids unique and
/// ascending); each array has one value per element; array names unique, not empty and,
/// with ids, not node_id/element_id/pid; with UInt32 headers every array < 4 GiB.
/// Throws IoError naming the file if it cannot be written; `file` is then untouched.
void write_vtu(const std::filesystem::path& file, const hexmesh::Mesh& mesh,
               const VtuDoubleArrays& double_arrays = {}, const VtuIntArrays& int_arrays = {},
               const VtuOptions& options = {});

}  // namespace vtm::io
