// SPDX-License-Identifier: AGPL-3.0-or-later
/// Mesh containers shared by the meshers and the writers: nodes and elements with explicit
/// ids (paper §5.3: ids of untouched cells never change across updates, new ids start above
/// the current maximum), each element in a mesh collector (its property id, paper §5).
///
/// Local node numbering follows Nastran / Gmsh (the right-hand normal of the first face
/// points into the element):
///
///   Hex8: 0-1-2-3 bottom, 4-5-6-7 top (4 above 0)     7-------6
///                                                   /|      /|
///                                                  4-------5 |
///                                                  | 3-----|-2
///                                                  |/      |/
///                                                  0-------1
///   Wedge6: triangle 0-1-2 bottom, 3-4-5 top (3 above 0).
///   Pyramid5: quad 0-1-2-3 base, apex 4.     Tet4: triangle 0-1-2, apex 3.
///   bottom 0-1-2-3 seen from inside (its right-hand normal points up, into the hex).
///   Quad4 0-1-2-3 and Tri3 0-1-2 (interface and boundary faces, for interfaces.bdf).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/vec3.h"

namespace vtm::hexmesh {

enum class ElementType : std::uint8_t { Hex8, Wedge6, Pyramid5, Tet4, Quad4, Tri3 };

/// Number of nodes of an element type.
constexpr int node_count(ElementType t) {
  switch (t) {
    case ElementType::Hex8: return 8;
    case ElementType::Wedge6: return 6;
    case ElementType::Pyramid5: return 5;
    case ElementType::Tet4: return 4;
    case ElementType::Quad4: return 4;
    case ElementType::Tri3: return 3;
  }
  return 0;
}

/// The Nastran bulk-data card of an element type (CPYRAM is MSC Nastran's pyramid card).
constexpr const char* card_name(ElementType t) {
  switch (t) {
    case ElementType::Hex8: return "CHEXA";
    case ElementType::Wedge6: return "CPENTA";
    case ElementType::Pyramid5: return "CPYRAM";
    case ElementType::Tet4: return "CTETRA";
    case ElementType::Quad4: return "CQUAD4";
    case ElementType::Tri3: return "CTRIA3";
  }
  return "?";
}

struct Node {
  std::uint32_t id = 0;  // >= 1
  kernel::Vec3 point;
  friend bool operator==(const Node&, const Node&) = default;
};

struct Element {
  std::uint32_t id = 0;        // >= 1, unique over all element types of a mesh
  ElementType type = ElementType::Hex8;
  std::uint32_t property = 0;  // the mesh collector: one per analysis cell (or interface)
  std::array<std::uint32_t, 8> nodes{};  // node ids; the first node_count(type) are used
  friend bool operator==(const Element&, const Element&) = default;
};

/// A mesh: nodes and elements, each sorted by id.
struct Mesh {
  std::vector<Node> nodes;
  std::vector<Element> elements;
  friend bool operator==(const Mesh&, const Mesh&) = default;
};

}  // namespace vtm::hexmesh
