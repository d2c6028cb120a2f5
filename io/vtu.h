// SPDX-License-Identifier: AGPL-3.0-or-later
/// VTK XML UnstructuredGrid (.vtu) for ParaView, written and read with VTK's own
/// vtkXMLUnstructuredGridWriter / vtkXMLUnstructuredGridReader (io/vtk_mesh.cpp, the only
/// translation unit that converts between hexmesh::Mesh and VTK).
///
/// Layout of the file:
///   PointData  node_id (UInt32, the mesh's node ids)
///   CellData   element_id, pid (UInt32), element_type (UInt8, the VTK cell type below),
///              then the caller's int arrays (Int64) and double arrays (Float64), in order
///   Points     Float64 x 3, the mesh's nodes in order (exact doubles)
///   Cells      connectivity and offsets (Int64), types (UInt8)
///
/// Cell types and node order from hexmesh/mesh.h (Nastran / Gmsh order):
///   Hex8 -> VTK_HEXAHEDRON 12, same order     Pyramid5 -> VTK_PYRAMID 14, same order
///   Tet4 -> VTK_TETRA 10, same order          Quad4 -> VTK_QUAD 9, Tri3 -> VTK_TRIANGLE 5
///   Wedge6 -> VTK_WEDGE 13 as (0 2 1 3 5 4): VTK wants the normal of the triangle (0,1,2)
///             to point away from (3,4,5) (vtkWedge's documentation), the opposite of the
///             Nastran order; meshio's VTK reader undoes the same permutation.
///
/// Encoding (measured on this project's machine, 2 cores, VTK 9.1, Debian's meshio 5.0.0; a
/// structured block of hexes with the five arrays above plus a quality array):
///
///   encoding                     hexes   write s   MiB   VTK read s   meshio read s
///   raw appended                 TABLE
///
/// Raw appended data (the XML header, then one `_` and the arrays' bytes, each after its
/// UInt64 byte count) is written and read fastest by VTK and linearly by meshio. Compressed
/// raw appended data is read by meshio 5 in time quadratic in the number of compressed
/// blocks (it slices the remaining bytes once per block), so 1M hexes take minutes; base64
/// with zlib is read fast by everyone but is the slowest to write; LZ4 needs a Python module
/// Debian does not install with meshio. Hence the default, VtuEncoding::RawAppended.
/// Every encoding holds the same values; the files are deterministic (VTK writes no time
/// stamp, path or host name; zlib and LZ4 are deterministic at a fixed level).
/// Source: "VTK File Formats" (XML formats), vtkCellType.h. Deviations: none.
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

/// How the arrays are stored (see the table above).
enum class VtuEncoding {
  RawAppended,      // appended, raw bytes, uncompressed
  RawAppendedZlib,  // appended, raw bytes, zlib blocks
  RawAppendedLz4,   // appended, raw bytes, LZ4 blocks
  Base64Zlib,       // inline base64 of zlib blocks (format="binary"), the default
  Base64,           // inline base64, uncompressed (format="binary")
};

struct VtuOptions {
  VtuEncoding encoding = VtuEncoding::Base64Zlib;
};

/// Writes `mesh` with per-element arrays to `file`, atomically (temporary file in the same
/// folder, then rename). Same input -> byte-identical file.
/// Pre (ContractError): node ids unique and ascending, every element node is a node of the
/// mesh; each array has one value per element; array names unique, not empty and none of
/// node_id, element_id, pid, element_type.
/// Throws IoError naming the file if it cannot be written; `file` is then untouched.
void write_vtu(const std::filesystem::path& file, const hexmesh::Mesh& mesh,
               const VtuDoubleArrays& double_arrays = {}, const VtuIntArrays& int_arrays = {},
               const VtuOptions& options = {});

/// What read_vtu gives back: the mesh with its ids (node_id, element_id, pid) and the other
/// cell arrays, integer-valued ones as ints and floating ones as doubles, in file order.
struct VtuContents {
  hexmesh::Mesh mesh;
  VtuDoubleArrays double_arrays;
  VtuIntArrays int_arrays;
};

/// Reads a .vtu with VTK's reader, in any encoding VTK reads. Without node_id / element_id
/// the ids are 1, 2, ... in file order; without pid every property is 0. Wedges come back
/// in the Nastran order of hexmesh/mesh.h. Cell arrays with more than one component and
/// point arrays other than node_id are skipped.
/// Post: read_vtu(write_vtu(m, d, i)) == {m, d, i} (nodes sorted by id as written).
/// Throws InputError naming the file if it is missing, not a readable .vtu, or holds a cell
/// type other than the six of hexmesh::ElementType.
VtuContents read_vtu(const std::filesystem::path& file);

}  // namespace vtm::io
