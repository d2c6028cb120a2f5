// SPDX-License-Identifier: AGPL-3.0-or-later
/// Mapped quad mesh of a ring face: a planar face between an outer loop and one hole with as
/// many nodes each (a boss's top around its hole, a washer), as rows of quads between the two
/// rings, node i of the outer ring joined to the node of the hole across from it. A narrow
/// annulus of facets gives the paver (unstructured_quad.h) triangles too thin to split into
/// positive quads; the rows have none.
///
///   hole ring   h0 --- h1 --- h2      row j's nodes: o_i + (j / m) (h_i - o_i), j = 0..m
///                |      |      |      quad (i, j): (j, i) (j, i+1) (j+1, i+1) (j+1, i)
///   outer ring  o0 --- o1 --- o2      (then all reversed if they face away from the normal)
///
/// Limitations: straight rows only (the rings must see each other across the face: each
/// quad must come out convex, else nullopt and the caller paves).
#pragma once

#include <optional>
#include <vector>

#include "hexmesh/quad_mesh.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh {

/// loops[0] the outer ring, loops[1] the hole, each closed without its first node repeated;
/// `normal` the face's normal (quads come out counter-clockwise about it); target_size the
/// wanted spacing across the ring (m = max(1, round(width / target_size)) rows).
/// Returns nullopt unless there are exactly two loops of equal size >= 3 and every quad has
/// all four corners convex: planar sine about the normal > min_corner_sine (1e-6 by default;
/// the mesher asks for sin 45 degrees where the rows compete with the paver).
/// Post: points[0, n_boundary) are the loops' nodes bit for bit, outer then hole; interior
/// rows follow; deterministic. Complexity: O(n^2) for the alignment of the rings, O(n m) else.
std::optional<QuadMesh> ring_quad(const std::vector<std::vector<kernel::Vec3>>& loops, kernel::Vec3 normal,
                                  double target_size, double min_corner_sine = 1e-6);

/// The O-grid of a disk-like face (a shaft's end, a boss's top): an inner quadrilateral
/// mapped by TFI and rows between it and the loop, the ring above with the quadrilateral as
/// its hole.
///
///        loop  o---o---o---o          the quadrilateral's corners q_k = c + 1/2 (o_(i_k) - c),
///             / \  |   |  / \         c the loop's centroid, i_k = s + k m1 + (k div 2) (m2-m1)
///            o   q0--+--q1   o        (sides of m1, m2, m1, m2 segments, m1 = n/4, m2 = n/2 - m1);
///            |   |   |   |   |        side nodes evenly spaced; of the rotations s < m1 the one
///            o   q3--+--q2   o        whose worst corner is best is kept.
///
/// loop closed without its first node repeated, n = |loop| even and >= 8; `normal` the face's
/// normal (quads counter-clockwise about it); target_size the spacing across the rows.
/// Returns nullopt unless n is even and >= 8 and every quad's corners have a planar sine about
/// the normal > min_corner_sine (a loop with a reflex corner or a long thin one fails and is
/// paved).
/// Post: points[0, n) are the loop's nodes bit for bit (n_boundary = n); deterministic.
/// Complexity: O(n^2 m) for m rows (n / 4 rotations tried).
/// Source: the O-grid ("butterfly") topology of structured grids round circular sections,
///         Thompson, Soni & Weatherill, Handbook of Grid Generation 1999, ch. 1 (block
///         structures); the rings here are straight rows, the core a Coons patch.
std::optional<QuadMesh> disk_quad(const std::vector<kernel::Vec3>& loop, kernel::Vec3 normal, double target_size,
                                  double min_corner_sine);

}  // namespace vtm::hexmesh
