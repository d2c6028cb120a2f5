// SPDX-License-Identifier: AGPL-3.0-or-later
/// Analytic surfaces carried by B-rep faces where the primitive gives one (architecture:
/// "Geometry"). The exact geometry of a face is its triangulated patch; the surface is used to
/// describe the face and, later, to project mesh nodes.
#pragma once

#include <optional>
#include <string>
#include <variant>

#include "kernel/vec3.h"

namespace vtm::kernel {

struct Plane {     // {p : dot(normal, p - origin) = 0}, normal of unit length, pointing out of the solid
  Vec3 origin;
  Vec3 normal;
  friend bool operator==(const Plane&, const Plane&) = default;
};
struct Cylinder {  // points at distance radius from the line origin + t * axis (axis of unit length)
  Vec3 origin;
  Vec3 axis;
  double radius = 0;
  friend bool operator==(const Cylinder&, const Cylinder&) = default;
};
struct Cone {      // apex, unit axis pointing into the cone, half angle in radians
  Vec3 apex;
  Vec3 axis;
  double half_angle = 0;
  friend bool operator==(const Cone&, const Cone&) = default;
};
struct Sphere {
  Vec3 center;
  double radius = 0;
  friend bool operator==(const Sphere&, const Sphere&) = default;
};
struct Torus {     // circle of radius minor_radius swept around the axis at major_radius
  Vec3 center;
  Vec3 axis;
  double major_radius = 0;
  double minor_radius = 0;
  friend bool operator==(const Torus&, const Torus&) = default;
};
struct FreeForm {  // no analytic description: the triangulated patch is the geometry
  friend bool operator==(const FreeForm&, const FreeForm&) = default;
};

using Surface = std::variant<Plane, Cylinder, Cone, Sphere, Torus, FreeForm>;

/// "plane", "cylinder", "cone", "sphere", "torus" or "freeform".
std::string surface_kind(const Surface& s);

/// Whether the surface contains every line along d: a plane parallel to d, a cylinder whose
/// axis is d (the walls of a sweep by translation along d). Pre: d unit.
bool contains_direction(const Surface& s, Vec3 d);

}  // namespace vtm::kernel

namespace vtm::kernel {

/// Whether a and b describe the same surface: normals / axes parallel within angle_tol
/// (radians; planes and cylinders in either direction), positions and radii within dist_tol.
/// FreeForm is never the same as anything.
bool same_surface(const Surface& a, const Surface& b, double angle_tol, double dist_tol);

/// The surface's own unit normal at (or near) p: the plane normal; radially outwards for a
/// cylinder, cone, sphere and torus. For FreeForm, the zero vector.
Vec3 surface_normal(const Surface& s, Vec3 p);

/// The point of s nearest p: on a plane, a cylinder (radially from its axis) and a sphere;
/// nullopt for the other surfaces.
std::optional<Vec3> nearest_on_surface(const Surface& s, Vec3 p);

}  // namespace vtm::kernel
