// SPDX-License-Identifier: AGPL-3.0-or-later
/// The mesh checker behind `vtmesh check`: hard checks of a volume mesh (hexes, wedges,
/// pyramids, tets; Quad4/Tri3 shells are only counted and their GRIDs marked used), each
/// with a failure count and up to kMaxExamples examples naming the element (card, EID, PID)
/// or the GRIDs (id and coordinates), and soft figures that never fail.
///
/// The checks, in this order (the names are those of the JSON report):
///   parse                     unreadable cards, as the reader found them (given by the caller)
///   duplicate_grid_ids        a GRID id defined twice (the first definition is used)
///   duplicate_element_ids     an element id on two element cards (all of them are checked)
///   node_references           an element using a GRID that is missing (left out of the rest)
///   repeated_nodes            an element listing the same GRID twice (collapsed)
///   element_validity          a corner determinant <= 0 (hexmesh/quality.h corner tables)
///   face_multiplicity         a face (same node set) in more than two solids
///   face_orientation          a face shared by two solids with the same winding twice
///   boundary_manifold         the faces used once do not form a closed, consistently oriented
///                             2-manifold: an edge in one boundary face (hole, hanging nodes,
///                             non-conformal interface), in more than two (regions touching
///                             along an edge), or traversed the same way by both its faces
///   quad_tri_conformity       a boundary quad whose corner triangles are boundary triangles of
///                             other solids: a hex/tet interface without a pyramid
///   coincident_nodes          two distinct used GRIDs within tol (a crack)
///   coincident_boundary_faces a boundary face whose centroid lies within tol on another
///                             boundary face, i.e. inside the domain (crack, hanging nodes,
///                             quad/tri interface); quads are split along 0-2 (exact if planar)
///   ref_distance, ref_volume, ref_area (with a reference surface): a boundary-face centroid
///                             farther than ref_tol from it; volume / boundary area off by more
///                             than vol_tol / area_tol relative
/// tol defaults to 1e-6 x the bounding-box diagonal of the used GRIDs.
/// Orientation: the right-hand normal of a solid's first face points inside (hexmesh/mesh.h).
///
/// Limitations: corner nodes only (the reader drops midside nodes); coincident_nodes
/// enumerates at most 64 points per grid cell (a denser cluster is a lower bound, noted).
/// Source: the conformity and validity invariants of house style §7; Knupp 2000 (corner
/// Jacobians, see hexmesh/quality.h). Deviations: none.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hexmesh/mesh.h"
#include "hexmesh/quality.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh {

inline constexpr std::size_t kMaxExamples = 5;

/// Where an example of a failure lies, for a caller that names it in its own terms (vtmesh
/// mesh names the analysis cells and faces): the elements involved (EIDs, in the example's
/// order), GRID id lists (one per face, in the elements' order, for the face checks; else one:
/// the edge, the node pair, the element's nodes), and a point (the first face's centroid, the
/// edge's midpoint, the first node, the element's centroid).
struct CheckSite {
  std::vector<std::uint32_t> elements;
  std::vector<std::vector<std::uint32_t>> grids;
  kernel::Vec3 point;
  friend bool operator==(const CheckSite&, const CheckSite&) = default;
};

struct CheckResult {
  std::string name;
  std::size_t failures = 0;
  std::string summary;                // one line: what failed, with the counts
  std::vector<std::string> examples;  // at most kMaxExamples
  /// sites[i] locates examples[i], for the checks that locate their failures
  /// (element_validity, face_multiplicity, face_orientation, boundary_manifold,
  /// coincident_nodes, coincident_boundary_faces, ref_distance); empty for the others.
  std::vector<CheckSite> sites = {};
  bool ok() const { return failures == 0; }
  friend bool operator==(const CheckResult&, const CheckResult&) = default;
};

/// A reference surface: triangles over points (e.g. a welded STL).
struct ReferenceSurface {
  std::vector<kernel::Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct MeshCheckOptions {
  double tol = 0;       // <= 0: 1e-6 x the bounding-box diagonal of the used GRIDs
  double ref_tol = 0;   // <= 0: tol
  double vol_tol = 1e-3;
  double area_tol = 1e-3;
};

struct PropertyFigures {
  std::uint32_t pid = 0;
  std::size_t elements = 0;  // solids and shells
  double volume = 0;         // of its solids
  friend bool operator==(const PropertyFigures&, const PropertyFigures&) = default;
};

struct ReferenceFigures {
  std::size_t triangles = 0;
  double area = 0, volume = 0;  // |enclosed volume|
  bool closed = false;          // every edge in exactly two triangles
  double max_distance = 0;      // of the boundary-face centroids
  double volume_error = 0, area_error = 0;  // relative
  friend bool operator==(const ReferenceFigures&, const ReferenceFigures&) = default;
};

struct MeshCheck {
  std::vector<CheckResult> checks;  // in the order above; ref_* only with a reference
  double tol = 0;
  std::size_t nodes = 0;       // GRID definitions (duplicates included)
  std::size_t used_nodes = 0;  // distinct GRIDs used by any element (shells included)
  std::array<std::size_t, 6> elements{};  // by ElementType
  double volume = 0, hex_volume = 0, boundary_area = 0;
  std::size_t boundary_quads = 0, boundary_triangles = 0;
  std::array<kernel::Vec3, 2> bounding_box{};  // of the used GRIDs
  std::vector<PropertyFigures> properties;     // ascending PID
  QualitySummary hex_scaled_jacobian;          // corner-based (hexmesh/quality.h)
  std::optional<ReferenceFigures> reference;
  std::vector<std::pair<std::string, double>> timings_s;  // stage -> seconds (not deterministic)

  bool valid() const;
  const CheckResult& check(const std::string& name) const;  // Pre: a listed check
  std::size_t solids() const;
};

/// Checks `mesh`. `parse_errors` are the reader's messages of cards it could not read (the
/// parse check fails with their count). Pre (ContractError): nodes and elements sorted by id
/// (non-decreasing: duplicate ids are allowed and reported), element types and node counts
/// consistent. Post: same input -> same result (timings_s apart).
/// Complexity: O(n log n); about 2 s per million hexes on a 2-core machine.
MeshCheck check_mesh(const Mesh& mesh, const std::vector<std::string>& parse_errors,
                     const MeshCheckOptions& options = {});
/// The same, with the ref_* checks against `reference`.
MeshCheck check_mesh(const Mesh& mesh, const std::vector<std::string>& parse_errors,
                     const MeshCheckOptions& options, const ReferenceSurface& reference);
/// The same for a mesh given as its two lists (no parse errors): lets a caller check other
/// coordinates for the same elements without copying them (e.g. the nodes as a deck holds them).
MeshCheck check_mesh(const std::vector<Node>& nodes, const std::vector<Element>& elements,
                     const MeshCheckOptions& options, const ReferenceSurface& reference);


}  // namespace vtm::hexmesh
