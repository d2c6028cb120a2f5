// SPDX-License-Identifier: AGPL-3.0-or-later
/// Element quality: scaled Jacobians (validity: > 0), signed volumes and a distribution summary.
/// The corner tables are those of `vtmesh check` (hexmesh/mesh_check.h, element_validity) and
/// of the usual outside checkers (e.g. meshcheck.py). Node numbering as in hexmesh/mesh.h:
///
///   Hex8 corner c with its three edge neighbours (e1, e2, e3), det[e1 e2 e3] / (|e1||e2||e3|):
///     0:(1,3,4) 1:(2,0,5) 2:(3,1,6) 3:(0,2,7) 4:(7,5,0) 5:(4,6,1) 6:(5,7,2) 7:(6,4,3)
///   Wedge6  0:(1,2,3) 1:(2,0,4) 2:(0,1,5) 3:(5,4,0) 4:(3,5,1) 5:(4,3,2)
///   Pyramid5 base-corner tets (corner, next, previous, apex): 0:(1,3,4) 1:(2,0,4) 2:(3,1,4) 3:(0,2,4)
///   Tet4    0:(1,2,3) 1:(2,0,3) 2:(0,1,3) 3:(0,2,1)
///
///     7-------6      a unit cube with 0 at the origin, 1 on +x, 3 on +y and 4 on +z has
///    /|      /|      every corner value +1; a mirrored cube has every corner value -1.
///   4-------5 |
///   | 3-----|-2
///   |/      |/
///   0-------1
///
/// Source: Knupp 2000 "Achieving finite element mesh quality via optimization of the Jacobian
///         matrix norm and associated quantities, Part II" (corner Jacobians); Stimpson et al.
///         2007, The Verdict Geometric Quality Library, §"quad scaled jacobian", "hex scaled
///         jacobian". Deviations: the hex value is the minimum over the 8 corners only (Verdict
///         also takes the centre Jacobian), as `vtmesh check` does; the tet value is the plain
///         normalised corner determinant (Verdict scales it by sqrt(2) so that the regular tet
///         reaches 1).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "hexmesh/mesh.h"
#include "kernel/vec3.h"

namespace vtm::hexmesh {

/// Verdict quad scaled Jacobian: min over the 4 corners of (e_prev x e_next) . n / (|e_prev||e_next|)
/// with n the unit normal of the quad's principal axes. In [-1, 1]; 1 for a rectangle; <= 0 for
/// a non-convex or degenerate quad. Orientation-blind: a clockwise convex quad also gives > 0.
double quad_scaled_jacobian(const std::array<kernel::Vec3, 4>& q);

/// The same with a given reference normal (need not be unit; a planar face's normal): signed,
/// so a quad that is clockwise seen from `normal` gives < 0.
/// Pre: normal != 0.
double quad_scaled_jacobian(const std::array<kernel::Vec3, 4>& q, kernel::Vec3 normal);

/// Minimum normalised corner determinant over the corners listed above; in [-1, 1], > 0 iff every
/// corner is positive. Pre: points.size() == node_count(type), type a solid (Hex8 .. Tet4).
double scaled_jacobian(ElementType type, std::span<const kernel::Vec3> points);

inline double hex_scaled_jacobian(const std::array<kernel::Vec3, 8>& p) {
  return scaled_jacobian(ElementType::Hex8, p);
}

/// Sign counts of the corner determinants listed above (before normalisation).
struct CornerSigns {
  int corners = 0;      // how many corners the type has in the table
  int nonpositive = 0;  // det <= 0: the element is invalid if this is > 0
  int negative = 0;     // det < 0: == corners for a mirrored (fully inverted) element
};
/// Pre: as scaled_jacobian.
CornerSigns corner_signs(ElementType type, std::span<const kernel::Vec3> points);

/// The faces of a solid type with outward normals (right-hand rule) for a positive element,
/// as local node numbers; a triangle has -1 as its 4th entry. Hex8 (0,3,2,1) (4,5,6,7)
/// (0,1,5,4) (1,2,6,5) (2,3,7,6) (3,0,4,7); Wedge6 (0,2,1) (3,4,5) (0,1,4,3) (1,2,5,4)
/// (2,0,3,5); Pyramid5 (0,3,2,1) (0,1,4) (1,2,4) (2,3,4) (3,0,4); Tet4 (0,2,1) (0,1,3)
/// (1,2,3) (0,3,2). Pre (ContractError): type a solid.
std::span<const std::array<int, 4>> outward_faces(ElementType type);

/// Validity helpers for the transition elements: every corner determinant > 0.
inline bool is_valid_wedge(const std::array<kernel::Vec3, 6>& p) { return scaled_jacobian(ElementType::Wedge6, p) > 0; }
inline bool is_valid_pyramid(const std::array<kernel::Vec3, 5>& p) {
  return scaled_jacobian(ElementType::Pyramid5, p) > 0;
}
inline bool is_valid_tet(const std::array<kernel::Vec3, 4>& p) { return scaled_jacobian(ElementType::Tet4, p) > 0; }

/// Tet radius ratio 3 r_in / r_circ: 1 for the regular tet, -> 0 for a sliver or a needle,
/// 0 for a degenerate tet; orientation-blind (a mirrored tet gives the same value).
/// Source: Parthasarathy, Graichen & Hathaway 1994, "A comparison of tetrahedron quality
/// measures" (the ratio; Verdict's "tet radius ratio" is its inverse, r_circ / 3 r_in).
double tet_radius_ratio(const std::array<kernel::Vec3, 4>& p);

/// The smallest of the tet's six interior dihedral angles, in degrees (70.53 for the regular
/// tet, 0 for a degenerate one); orientation-blind.
double tet_min_dihedral(const std::array<kernel::Vec3, 4>& p);

/// A pyramid's validity measure is scaled_jacobian(Pyramid5, ...): its four corner tets are
/// the four tets of the base's two diagonal splits, (0,1,2,4) (0,2,3,4) (0,1,3,4) (1,2,3,4),
/// each normalised by its three edges at the corner; > 0 iff all four are positive.

/// Signed volume by the divergence theorem over the element faces (a warped quad face as the
/// mean of its two triangulations): exact for trilinear hexes, wedges and pyramids, positive
/// for a positively oriented element. Pre: as scaled_jacobian.
double signed_volume(ElementType type, std::span<const kernel::Vec3> points);

struct QualitySummary {
  std::size_t count = 0;
  double min = 0, max = 0, mean = 0;
  double p05 = 0;                     // 5th percentile, linear interpolation (numpy's default)
  std::vector<std::size_t> histogram;  // equal bins over [bin_lo, bin_hi]; values outside go to the end bins
  double bin_lo = -1, bin_hi = 1;
  friend bool operator==(const QualitySummary&, const QualitySummary&) = default;
};

/// Distribution of quality values (e.g. scaled Jacobians). Pre: n_bins >= 1. An empty input
/// gives count 0 and zero figures.
QualitySummary summarize(std::vector<double> values, int n_bins = 20);
/// The same with the histogram over [lo, hi] (e.g. [1, 3] for a radius ratio).
/// Pre: n_bins >= 1, lo < hi.
QualitySummary summarize(std::vector<double> values, int n_bins, double lo, double hi);

/// One line: "n=.. min=.. p5=.. mean=.. max=.." followed by the histogram, bin by bin.
std::string describe(const QualitySummary& s);

}  // namespace vtm::hexmesh
