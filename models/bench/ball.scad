// SPDX-License-Identifier: AGPL-3.0-or-later
// Benchmark part for residual cells (scripts/bench): a ball no reasoner claims, so vtmesh
// fills it with tets (TetGen) on its facets; Gmsh meshes the same boundary triangles.
r = 10;    // [5:1:40] radius
fn = 48;   // [16:4:128] facets around
sphere(r = r, $fn = fn);
