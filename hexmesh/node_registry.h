// SPDX-License-Identifier: AGPL-3.0-or-later
/// The node registry of mesh_cells: every mesh node once, found again by position within a
/// tolerance, so that faces and sweeps that reach the same point share its node.
///
/// Points are binned in cubic cells of side 4 * tol (cell (i, j, k) holds the points with
/// floor(x / side) = i, ...). A lookup visits, in ascending (i, j, k) order, only the cells
/// that meet the box p +- tol (widened by a few ulps), usually 1 to 8 of the 27 around p, and
/// returns the first point within tol in that order, a cell's points in registration order.
/// Cells live in an open-addressing table of node ids (linear probing from the slot the upper
/// half of the cell's 64-bit hash picks, at most half full), each slot tagged with that upper
/// half, so that a probe passes other cells' slots, and growing the table moves the slots,
/// without computing their cells. A bitmap of 8 bits per slot, set at the bit that the upper
/// half of the hash picks, tells most empty cells (the most of a lookup's 1 to 8) without a
/// probe of the table. A cell's points are chained through a next-id array, so the registry
/// costs about 50 bytes per node (24 for the point).
///
/// Source: none (a uniform hash grid). Deviations: none.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/vec3.h"

namespace vtm::hexmesh {

class NodeRegistry {
 public:
  /// Pre: tol > 0 and finite.
  explicit NodeRegistry(double tol);

  /// The id (1-based, in registration order) of the first registered point within `tol` of p
  /// (kernel::distance), or, if there is none, p registered under the next id.
  /// Complexity: O(1) expected.
  std::uint32_t at(kernel::Vec3 p);

  /// The registered points; id i is points()[i - 1].
  const std::vector<kernel::Vec3>& points() const { return points_; }

 private:
  struct Cell {
    std::int64_t i, j, k;
    friend bool operator==(const Cell&, const Cell&) = default;
  };
  std::int64_t index(double v) const;
  Cell cell_of(kernel::Vec3 p) const;
  static std::uint64_t hash(const Cell& c);
  static std::uint64_t tag_of(std::uint64_t h) { return h & kTagMask; }
  std::uint32_t head(std::size_t slot) const { return static_cast<std::uint32_t>(slots_[slot]); }
  /// The slot that holds `c`'s first id, or the empty slot where it belongs (h = hash(c)).
  std::size_t slot_of(const Cell& c, std::uint64_t h) const;
  /// False only if no registered cell has hash h's bit in occupied_ (then c is empty).
  bool may_hold(std::uint64_t h) const;
  void mark(std::uint64_t h);
  std::uint32_t find_in(const Cell& c, kernel::Vec3 p) const;
  void grow();

  double tol_, side_;
  std::vector<kernel::Vec3> points_;
  std::vector<std::uint32_t> next_;   // next id in the same cell, 0 at the end
  static constexpr std::uint64_t kTagMask = 0xFFFFFFFF00000000ULL;
  std::vector<std::uint64_t> slots_;  // tag | first id of a cell, 0 if empty; size a power of 2
  std::vector<std::uint64_t> occupied_;  // 8 * slots_.size() bits
  std::size_t cells_ = 0;
};

}  // namespace vtm::hexmesh
