// SPDX-License-Identifier: AGPL-3.0-or-later
/// The design topology of a CDS indexed for the design classification (paper §4.1): per entity
/// type, the entities of origin Design in ascending id order, each at its "slot" (0, 1, ...), with
/// its bounding and bounded entities by slot.
///
/// A DesignView is an overlay: it holds a const reference to the CDS and must not outlive it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vt/cds.h"

namespace vtm::vt {

/// A bounding or bounded entity of a design entity, by slot in its type, with the orientation
/// of the design_topology row that joins them.
struct DesignLink {
  std::uint32_t slot = 0;
  int orientation = +1;
};

class DesignView {
 public:
  /// Pre: the design part of `cds` is consistent: every design_topology row joins Design
  /// entities of the right types (check_valid), else ContractError naming the row.
  /// Complexity: O(n log n) in the entities and rows.
  explicit DesignView(const Cds& cds);

  std::size_t count(EntityType t) const { return slots_[index(t)].size(); }
  const Entity& at(EntityType t, std::uint32_t slot) const;
  /// The slot of the Design entity `id` of type t; nullopt if there is none.
  std::optional<std::uint32_t> slot_of(EntityType t, EntityId id) const;
  /// Bounding entities (type dimension below: vertex <- edge, edge <- loop, ...) in position order.
  const std::vector<DesignLink>& below(EntityType t, std::uint32_t slot) const;
  /// Bounded entities (the type above), ascending slot.
  const std::vector<DesignLink>& above(EntityType t, std::uint32_t slot) const;

  /// Derived adjacency, ascending slot without repeats unless said otherwise.
  /// Faces that use edge e, each with the orientation e has in that face's loop (a face that
  /// uses e twice is listed twice).
  std::vector<DesignLink> faces_of_edge(std::uint32_t e) const;
  std::vector<std::uint32_t> edges_of_face(std::uint32_t f) const;
  std::vector<std::uint32_t> vertices_of_face(std::uint32_t f) const;
  std::vector<std::uint32_t> faces_of_shell(std::uint32_t s) const;
  /// The vertex slots of edge e: {start, end} (equal for a closed edge).
  std::array<std::uint32_t, 2> ends(std::uint32_t e) const;
  kernel::Vec3 point(std::uint32_t vertex) const { return at(EntityType::Vertex, vertex).vertex().point; }
  /// The primitive faces of face f (FaceGeometry::provenance, or its name if that is empty),
  /// sorted.
  std::vector<std::string> provenance(std::uint32_t f) const;
  /// Axis-aligned box of every vertex point and edge polyline point: {min, max}; both zero
  /// for an empty design.
  std::array<kernel::Vec3, 2> bounding_box() const;

  static std::size_t index(EntityType t) { return static_cast<std::size_t>(t); }

 private:
  const Cds& cds_;
  std::array<std::vector<std::uint32_t>, 6> slots_;  // slot -> position in cds_.entities
  std::array<std::vector<std::vector<DesignLink>>, 6> below_, above_;
};

}  // namespace vtm::vt
