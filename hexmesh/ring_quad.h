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
/// all four corners convex (planar sine > 1e-6 about the normal).
/// Post: points[0, n_boundary) are the loops' nodes bit for bit, outer then hole; interior
/// rows follow; deterministic. Complexity: O(n^2) for the alignment of the rings, O(n m) else.
std::optional<QuadMesh> ring_quad(const std::vector<std::vector<kernel::Vec3>>& loops, kernel::Vec3 normal,
                                  double target_size);

}  // namespace vtm::hexmesh
