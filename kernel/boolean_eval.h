// SPDX-License-Identifier: AGPL-3.0-or-later
/// Exact evaluation of a SolidProgram with CGAL's corefinement, keeping for every output
/// triangle the primitive face it came from (its provenance, architecture "Names").
///
/// This is the project's CGAL wall (README "Toolchain notes": CGAL wall): CGAL is included only by
/// boolean_eval.cpp, and the result is plain arrays. The booleans run on CGAL's exact kernel
/// (Epeck): OpenSCAD's concentric cylinders with equal $fn leave zero-area triangles on the
/// inexact kernel (README "Toolchain notes": CGAL booleans). The exact result is then rounded to doubles, which can
/// make distinct points coincide; build_brep() welds and cleans that (see brep_builder.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/solid_program.h"
#include "kernel/vec3.h"

namespace vtm::kernel {

struct FaceSource {
  std::uint32_t leaf = 0;  // index into SolidProgram::leaves
  std::uint32_t face = 0;  // index into that leaf's mesh.faces
  friend bool operator==(const FaceSource&, const FaceSource&) = default;
};

struct TriangleSoup {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<FaceSource> source;                        // one per triangle
};

struct BooleanOptions {
  /// Gather operands whose boxes are apart into one corefinement (boolean_plan.h). false:
  /// the plain left fold, one corefinement per operand (kept for tests and comparisons).
  bool group_disjoint = true;
  /// Triangulate the leaves' polygons as CGAL does (the same operations in the same order) but
  /// with the decisions taken on the leaves' double coordinates by exact predicates, not on
  /// lazy exact numbers: the same mesh, far cheaper. false: CGAL's triangulate_faces on the
  /// exact kernel (kept for tests and comparisons).
  bool fast_leaves = true;
};

/// What the evaluation did, for tests and timings.
struct BooleanStats {
  std::size_t corefinements = 0;  // calls of CGAL's corefine_and_compute_*
  std::size_t added = 0;          // union operands concatenated without a corefinement
  std::size_t skipped = 0;        // difference tools apart from what they would cut
};

/// Pre: every leaf mesh is closed and outward oriented (as flatten_csg makes them).
/// Post: a closed, outward-oriented triangle soup in which every triangle has a source; the
/// same solid and the same provenance with or without grouping (the triangulation inside a
/// face may differ). Throws InputError naming the .csg line for an open polyhedron, a
/// non-manifold boolean result (solids that touch along an edge or at a point) and an empty
/// result.
TriangleSoup evaluate_booleans(const SolidProgram& program, const BooleanOptions& options = {},
                               BooleanStats* stats = nullptr);

}  // namespace vtm::kernel
