// SPDX-License-Identifier: AGPL-3.0-or-later
/// One-to-one sweep by translation: the hexes of a cell whose target is its source moved by
/// `length * direction` (paper §3.5: "source faces of sweepable regions are meshed first, and
/// hex elements are created by sweeping"), through K layers at the heights h_0 = 0 < h_1 <
/// ... < h_K above the source (paper §3.4: the cell's bands, each divided evenly; walls are
/// mapped, so every wall has the same K). This is the sweep hexmesh::mesh_cells runs for
/// every cell.
///
///   layer K      o----o----o      node i of layer k is source.points[i] + h_k * direction,
///   layer k      o----o----o      computed exactly so (the wall meshes' nodes at the layer
///   layer 0      o----o----o      heights are found again bit for bit), index k * n + i
///   = source                      (n = source point count); layer 0 is the source itself.
///
///        7-------6     a source quad (a, b, c, d) between layers k and k+1 gives the hex
///       /|      /|       0..3 = a_k, b_k, c_k, d_k and 4..7 = a_k+1, b_k+1, c_k+1, d_k+1,
///      4-------5 |     or, when the source quads face away from the sweep ("flipped"),
///      | 3-----|-2       0..3 = a_k, d_k, c_k, b_k and 4..7 likewise: one choice for the whole
///      |/      |/      sweep, the one that makes every hex positive (hexmesh/mesh.h numbering).
///      0-------1
///
/// Hexes are listed column by column: the K hexes above source quad 0 (bottom to top), then
/// those above quad 1, and so on.
/// Limitations: the layers are translated copies of the source, or (second form) linear
/// blends of the source and a given target; a rotational sweep or a sweep along curved walls
/// needs layers projected from the walls (Roca & Sarrate 2010).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hexmesh/quad_mesh.h"
#include "kernel/expected.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh {

struct SweptMesh {
  std::vector<kernel::Vec3> points;                 // (K + 1) * n, layer by layer
  std::vector<std::array<std::uint32_t, 8>> hexes;  // column by column (above)
  std::vector<double> scaled_jacobian;              // of each hex, > 0
  std::size_t n_layer = 0;                          // n: points per layer
  std::size_t layers = 0;                           // K
  bool flipped = false;                             // true: the second node order above
  friend bool operator==(const SweptMesh&, const SweptMesh&) = default;
};

/// Sweeps `source` along `direction` through the layer heights `heights`.
/// Pre: heights.size() >= 2, heights[0] == 0, strictly increasing, all finite;
///      direction finite and not zero; every quad index < source.points.size().
/// Post: K * |quads| hexes, every one with a positive scaled Jacobian (hex_scaled_jacobian),
///      stored in scaled_jacobian; deterministic.
/// Errors: "not_positive" if neither node order makes every hex positive (source quads
///      oriented both ways, a folded source, a direction in the source's plane); the message
///      gives the number of bad hexes and the first one.
/// Source: one-to-one sweeping as in Blacker 1996, "The Cooper Tool" (5th International
///      Meshing Roundtable); paper §3.5. Deviation: translation sweeps only.
Expected<SweptMesh> sweep(const QuadMesh& source, kernel::Vec3 direction, const std::vector<double>& heights);

/// Sweeps `source` onto `target`, target[i] being the image of source.points[i] (a target
/// meshed before the sweep, as the mapped wall of a neighbour whose layers differ from this
/// cell's, hexmesh/mesh_correspondence.h): node i of layer k is source[i] + (h_k / h_K) *
/// (target[i] - source[i]), layer K is the target itself. The walls' mapped meshes (TFI
/// between the same rows) have their nodes there, so they are met again. With target[i] =
/// source[i] + h_K * direction this is the translation sweep above, up to rounding.
/// Pre: as above, and target.size() == source.points.size(), all finite.
/// Post, Errors: as above. Source: linear layer interpolation between source and target, the
///      simplest of the projections of Roca & Sarrate 2010.
Expected<SweptMesh> sweep(const QuadMesh& source, const std::vector<kernel::Vec3>& target,
                          const std::vector<double>& heights);

}  // namespace vtm::hexmesh
