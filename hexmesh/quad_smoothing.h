// SPDX-License-Identifier: AGPL-3.0-or-later
/// Smoothing and untangling of a planar quad mesh with fixed boundary nodes, in the plane's 2D
/// coordinates (used by unstructured_quad). Quality is the signed quad scaled Jacobian q and the
/// edge ratio r (shortest / longest edge of a quad). The scaled Jacobian alone does not see a
/// collapsing edge (a thin rectangle has four right angles), and maximising it alone drives
/// nodes onto each other, hence r.
///
/// Each pass visits free nodes in index order (Gauss-Seidel) and
///   1. tries the Laplacian position (mean of the edge neighbours); the move is kept if the
///      worst r of the node's quads does not fall below min(r_before, edge_ratio_floor) and the
///      worst q rises where it was <= 0 (untangling), or else stays > 0 and does not fall below
///      min(q_before, quality_floor) ("smart" Laplacian);
///   2. for a node whose score min(q, r * quality_floor / edge_ratio_floor) (q alone while
///      <= 0) is still below quality_floor, maximises that score by a compass (pattern)
///      search over moves kept by the rule of 1: 8 directions, the step halves when none
///      improves, down to search_resolution times the node's mean edge length.
/// A pass visits only nodes next to a node that moved by more than 1e-3 of its mean edge length
/// in the previous pass (all nodes in the first); a node is searched again only after its star
/// moved by more than the search resolution. Passes stop after `iterations`, or when no
/// node moved by more than 1e-3.
///
/// Source: Canann, Tristano & Staten 1998 "An approach to combined Laplacian and
///         optimization-based smoothing for triangular, quadrilateral and quad-dominant meshes"
///         (7th IMR); Freitag & Plassmann 2000 (max-min local optimisation). Deviations: a
///         derivative-free compass search instead of their gradient-based max-min step.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/planar_geometry.h"

namespace vtm::hexmesh {

struct QuadSmoothingOptions {
  int iterations = 30;
  double quality_floor = 0.6;
  double edge_ratio_floor = 0.1;  // > 0
  // The compass search stops at this step, relative to the node's mean edge length (> 0);
  // finer for slivers whose width is a small fraction of their edges.
  double search_resolution = 1e-2;
};

/// Pre: every quad index < points.size(); n_fixed <= points.size(); edge_ratio_floor > 0;
///      search_resolution > 0.
/// Post: points[0, n_fixed) unchanged; the mesh's worst scaled Jacobian ends >= min(its start
///       value, quality_floor) and its worst edge ratio >= min(its start value,
///       edge_ratio_floor) (every accepted move keeps these bounds on the node's quads);
///       deterministic. Complexity: O(iterations * quads).
std::vector<kernel::Point2> smooth_planar_quads(std::vector<kernel::Point2> points,
                                                const std::vector<std::array<std::uint32_t, 4>>& quads,
                                                std::size_t n_fixed, const QuadSmoothingOptions& options = {});

/// Signed scaled Jacobian of a planar quad (counter-clockwise positive): quality.h's value with
/// the normal +z.
double planar_quad_quality(const std::array<kernel::Point2, 4>& q);

/// Shortest over longest edge of a quad, in [0, 1]; 0 if all four nodes coincide.
double planar_quad_edge_ratio(const std::array<kernel::Point2, 4>& q);

}  // namespace vtm::hexmesh
