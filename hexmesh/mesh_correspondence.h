// SPDX-License-Identifier: AGPL-3.0-or-later
/// The node-for-node correspondence between two quad meshes of the same structure: the
/// source and the target of a sweep when both were meshed before the sweep (each a mapped
/// wall of a neighbouring cell, paper §3.5). The sweep then places its layers between the
/// two meshes instead of translating the source (hexmesh/sweep.h), so that the target's
/// nodes, laid out for its own cell's layers, are met exactly.
///
///   source   a---b---c        seeds: a->a', b->b' (boundary nodes matched through the
///            | 0 | 1 |        edge twins of the sweep). Quad 0 holds the seeded edge (a, b);
///            d---e---f        its image is the target quad holding (a', b'), which fixes
///                             d->d', e->e' by walking both quads the same way round; then
///   target   a'--b'--c'       quad 1 through its mapped edge (b, e), and so on, breadth
///            |   |   |        first in quad order. Windings may differ (the two faces are
///            d'--e'--f'       meshed from different cells).
///
/// Pre: node ids are arbitrary; a quad lists 4 distinct nodes.
/// Post: a bijection between the nodes of the two meshes, taking every source quad onto a
///      target quad; deterministic (source quads in order, edges in order).
/// Errors: "structure" when the meshes are not the same quad structure under the seeds (a
///      quad with no image, a node mapped twice, a quad count mismatch); the message names
///      the first source quad that failed.
/// Complexity: O(q log q) for q quads.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "kernel/expected.h"

namespace vtm::hexmesh {

using Quads = std::vector<std::array<std::uint32_t, 4>>;

Expected<std::map<std::uint32_t, std::uint32_t>> quad_correspondence(const Quads& source, const Quads& target,
                                                                    const std::map<std::uint32_t, std::uint32_t>& seeds);

}  // namespace vtm::hexmesh
