// SPDX-License-Identifier: AGPL-3.0-or-later
/// Polylines: the geometry of the B-rep's edges, a curve being the polygon OpenSCAD faceted it
/// into. The reasoners divide a curved edge at its corners (reasoners/recipe.h) and the mesher
/// puts its nodes there (hexmesh/cell_mesher.h), so that the mesh's boundary lies on the
/// model's facets exactly.
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/vec3.h"

namespace vtm::kernel {

/// Sum of the segment lengths. O(n).
double polyline_length(const std::vector<Vec3>& poly);

/// The point at fraction s (0..1) of the polyline's length from its first point.
/// Pre: poly not empty.
Vec3 polyline_point_at(const std::vector<Vec3>& poly, double s);

/// The interior points where a polyline turns by more than 1e-3 rad: the corners of the
/// polygon OpenSCAD faceted a curve into. Points the booleans left on a straight run (off it
/// by rounding only) are not corners; segments shorter than 1e-9 of the length are skipped.
/// O(n) (a run of points within that length of one another is walked past).
std::vector<std::size_t> polyline_corners(const std::vector<Vec3>& poly);

/// The points where a closed polygon (its first point not repeated at the end) turns by more
/// than 1e-3 rad, by the test of polyline_corners, each point with the nearest points around
/// it (cyclically) that are not within 1e-9 of the perimeter of it; ascending. The same set
/// for the polygon walked backwards. O(n) but for runs of coincident points.
std::vector<std::size_t> polygon_corners(const std::vector<Vec3>& closed);

/// Distance from p to the polyline: to its nearest segment, to its point if it has one, 1e300
/// if it has none. O(n).
double dist_to_polyline(Vec3 p, const std::vector<Vec3>& poly);

/// Whether a and b are the same polyline point for point: as many points, each within tol
/// of its twin (the same direction).
bool same_polyline(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double tol);

/// Arc length along the polyline to its point closest to p (the first such, walking from its
/// start). O(n).
double arc_length_at(const std::vector<Vec3>& poly, Vec3 p);

}  // namespace vtm::kernel
