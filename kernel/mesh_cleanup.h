// SPDX-License-Identifier: AGPL-3.0-or-later
/// Clean-up of the boolean result after rounding to doubles, and the manifold checks the
/// B-rep builder relies on.
///
/// Tolerance (documented, README "Toolchain notes": CGAL booleans, OpenSCAD): points closer than
/// `weld_tolerance * diagonal` of the bounding box are one point. The exact booleans give
/// distinct points that round to the same double (zero-area "needle" triangles next to
/// concentric cylinders) and, with the 6-digit matrices of the .csg, slivers whose short
/// edges are far below any engineering length; both collapse here. Triangles that lose a
/// corner are dropped, and so are pairs of opposite copies of one triangle. Caps (three
/// distinct points on one line, where two solids' faces meet flush along an edge) are dropped
/// and the triangle across their long side split at their middle point.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/boolean_eval.h"

namespace vtm::kernel {

struct CleanupOptions {
  double weld_tolerance = 1e-9;  // relative to the bounding-box diagonal
};

/// The same soup in a canonical order that depends only on its geometry, not on the order in
/// which the booleans happened to produce it (CGAL's corefinement lists its output faces in
/// an order that varies between runs): points sorted by (x, y, z); each triangle rotated to
/// start at its smallest point index, orientation kept; triangles sorted by their point
/// indices, then by source. Two soups holding the same triangles come out identical.
TriangleSoup canonical_order(const TriangleSoup& soup);

/// Post: no triangle repeats a point; no triangle has three points on one line (within 1e-12
/// of its longest side squared); no point is unused; order of survivors is kept (the halves
/// of a split triangle: the first in its place, the second at the end).
TriangleSoup clean_soup(const TriangleSoup& soup, const CleanupOptions& options = {});

/// Directed-edge adjacency of a closed triangle mesh: the triangle on the other side of each
/// triangle side.
struct Adjacency {
  // neighbor[3 * t + k]: the triangle across side k of t (side k runs from corner k to k+1)
  std::vector<std::uint32_t> neighbor;
};

/// Throws InputError "non-manifold result ..." naming a point when an edge is not shared by
/// exactly two triangles with opposite directions, or when the triangles around a point do
/// not form one fan (two solids touching at a point).
Adjacency build_adjacency(const TriangleSoup& soup);

}  // namespace vtm::kernel
