// SPDX-License-Identifier: AGPL-3.0-or-later
/// Broken meshes for the checker's tests (hexmesh/mesh_check.h, vtmesh check), built in code.
#pragma once

#include "hexmesh/mesh.h"

namespace vtm::test {

/// Sorts nodes and elements by id, stably (duplicates keep their order).
void sort_mesh(hexmesh::Mesh& m);

/// Two nx x 2 x 2 blocks side by side along x, the second with its own nodes (ids + 1000)
/// at x + nx: the 3 x 3 interface nodes at x = nx are duplicated, a crack.
hexmesh::Mesh cracked_blocks(int nx);

/// One unit hex on [0,1]^3 (PID 1) next to 2 x 2 x 2 half hexes on [1,2] x [0,1] x [0,1]
/// (PIDs 1, 2; ids from 101) that share only its 4 corners: a 1:4 hanging-node interface.
hexmesh::Mesh hanging_nodes();

/// A 1 x 1 x 2 block whose upper hex is split into 6 positive tets (PID 2, ids 10..15, Kuhn
/// split along its diagonal 0-6), with no pyramid between: the hex's top quad faces two tet
/// triangles.
hexmesh::Mesh hex_against_tets();

/// A 2 x 2 x 1 block without its two off-diagonal hexes: the remaining two touch along an edge.
hexmesh::Mesh edge_touching_pair();

}  // namespace vtm::test
