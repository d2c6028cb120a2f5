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
/// Encoding. Measured on this project's 2-core machine (VTK 9.1, Debian's meshio 5.0.0), on a
/// structured block of hexes with the arrays above plus one Int64 and one Float64 array;
/// zlib at level 1. The machine was shared with other builds, so each figure is a range
/// over 2-3 runs (medians of 3 writes / reads each); read = read_vtu (VTK's reader, which
/// ParaView uses too, plus the conversion to hexmesh::Mesh).
///
///   encoding             hexes   write s    read s     MiB   meshio.read s
///   raw appended          512k   0.5-0.8    0.6-1.0     62   7.6-19.7
///                           1M   1.0-1.4    1.0-2.2    121   15-60 (superlinear)
///   raw appended + zlib   512k   1.1        0.8         15   163 (level 5); >200 (level 1)
///                           1M   1.3        1.5         28   not run: quadratic
///   raw appended + LZ4    512k   0.4-0.8    0.5-0.9     29   fails: needs Python's lz4
///                           1M   1.1-1.3    0.9-1.4     56   fails
///   base64 + zlib         512k   0.85       0.7         19   1.2-2.3
///                           1M   1.6-2.6    1.3-2.8     38   1.4
///   base64                512k   0.8-1.4    0.9         83   2.9-7.1
///                           1M   1.3-3.7    1.8-3.7    161   3.1
///
/// meshio 5 reads raw appended data slowly: uncompressed in superlinear time, compressed in
/// quadratic time (minutes from about 500k hexes on), and LZ4 not at all without a Python
/// module Debian does not install. Inline base64 is
/// read linearly by everyone, and with zlib at level 1 it is also smaller and about as fast
/// to write as plain base64 (less text to encode). Hence the default, VtuEncoding::Base64Zlib.
/// On the 475k-hex L-bracket deck (`--size 0.42`, no hole) write_vtu takes 0.9 s with it
/// (the former hand-written base64 writer: 0.4 s); vtmesh mesh hides that time by writing
/// mesh.vtu on a second thread beside mesh.bdf.
/// Every encoding holds the same values, and the files are deterministic: VTK writes no time
/// stamp, path or host name, and zlib and LZ4 are deterministic at a fixed level.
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
