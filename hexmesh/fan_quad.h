// SPDX-License-Identifier: AGPL-3.0-or-later
/// All-quad mesh of a small planar loop around one interior node: the last resort of a paved
/// source face (hexmesh/cell_mesher.h) when the paver (unstructured_quad.h) fails at every
/// size on a sliver a few nodes round (seed 21000672: a five-edged scrap 1.5 wide between a
/// boss, a rib and a pocket, with 6 nodes).
///
///   p3 ---- p2          n boundary nodes (n even), one centre c, n / 2 quads
///   |  \     |            (c, p_o, p_o+1, p_o+2), (c, p_o+2, p_o+3, p_o+4), ...
///   p4   c   p1         each spanning two boundary edges, the offset o in {0, 1}.
///   |     \  |
///   p5 ---- p0
///
/// The centre is tried at the area centroid, the nodes' mean, and a quarter and half of the
/// way from the centroid to each node (in that order, both offsets each); the first layout
/// with the largest smallest quad scaled Jacobian (about `normal`) is kept.
///
/// Limitations: one loop only; a loop the centre cannot see whole (not star-shaped about any
/// candidate) has no layout.
#pragma once

#include <optional>
#include <vector>

#include "hexmesh/quad_mesh.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh {

/// Pre: normal != 0. loop: closed, without its first node repeated.
/// Returns nullopt unless loop.size() is even and in [4, 16] and some layout has every quad's
/// scaled Jacobian (about `normal`) above 1e-6.
/// Post: points[0, n) are the loop's nodes bit for bit, points[n] the centre; n / 2 quads,
/// counter-clockwise about `normal`; deterministic. Complexity: O(n^2).
std::optional<QuadMesh> fan_quad(const std::vector<kernel::Vec3>& loop, kernel::Vec3 normal);

}  // namespace vtm::hexmesh
