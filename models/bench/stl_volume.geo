// SPDX-License-Identifier: AGPL-3.0-or-later
// scripts/bench: Gmsh's tet mesher (its default 3D algorithm) on a closed triangulated surface,
// the boundary of a vtmesh residual cell written as surface.stl: the same volume and the same
// boundary triangles, refined inside to about h.
Merge "surface.stl";
Surface Loop(1) = {1};
Volume(1) = {1};
Mesh.MeshSizeMax = h;
