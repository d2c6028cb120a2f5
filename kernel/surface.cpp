// SPDX-License-Identifier: AGPL-3.0-or-later
#include "kernel/surface.h"

#include <cmath>

namespace vtm::kernel {

std::string surface_kind(const Surface& s) {
  struct Visitor {
    std::string operator()(const Plane&) const { return "plane"; }
    std::string operator()(const Cylinder&) const { return "cylinder"; }
    std::string operator()(const Cone&) const { return "cone"; }
    std::string operator()(const Sphere&) const { return "sphere"; }
    std::string operator()(const Torus&) const { return "torus"; }
    std::string operator()(const FreeForm&) const { return "freeform"; }
  };
  return std::visit(Visitor{}, s);
}

}  // namespace vtm::kernel

namespace vtm::kernel {
namespace {

bool parallel(Vec3 a, Vec3 b, double tol) { return norm(cross(a, b)) <= tol; }
bool same_direction(Vec3 a, Vec3 b, double tol) { return parallel(a, b, tol) && dot(a, b) > 0; }
bool same_line(Vec3 o1, Vec3 d1, Vec3 o2, Vec3 d2, double ta, double td) {
  return parallel(d1, d2, ta) && norm(cross(o2 - o1, d1)) <= td;
}

}  // namespace

bool same_surface(const Surface& a, const Surface& b, double ta, double td) {
  if (a.index() != b.index()) return false;
  if (const auto* p = std::get_if<Plane>(&a)) {
    const auto& q = std::get<Plane>(b);
    return parallel(p->normal, q.normal, ta) && std::abs(dot(p->normal, q.origin - p->origin)) <= td;
  }
  if (const auto* c = std::get_if<Cylinder>(&a)) {
    const auto& d = std::get<Cylinder>(b);
    return same_line(c->origin, c->axis, d.origin, d.axis, ta, td) && std::abs(c->radius - d.radius) <= td;
  }
  if (const auto* c = std::get_if<Cone>(&a)) {
    const auto& d = std::get<Cone>(b);
    return distance(c->apex, d.apex) <= td && same_direction(c->axis, d.axis, ta) &&
           std::abs(c->half_angle - d.half_angle) <= ta;
  }
  if (const auto* s = std::get_if<Sphere>(&a)) {
    const auto& t = std::get<Sphere>(b);
    return distance(s->center, t.center) <= td && std::abs(s->radius - t.radius) <= td;
  }
  if (const auto* s = std::get_if<Torus>(&a)) {
    const auto& t = std::get<Torus>(b);
    return distance(s->center, t.center) <= td && parallel(s->axis, t.axis, ta) &&
           std::abs(s->major_radius - t.major_radius) <= td && std::abs(s->minor_radius - t.minor_radius) <= td;
  }
  return false;
}

std::optional<Vec3> nearest_on_surface(const Surface& s, Vec3 p) {
  if (const auto* pl = std::get_if<Plane>(&s)) return p - dot(p - pl->origin, pl->normal) * pl->normal;
  if (const auto* c = std::get_if<Cylinder>(&s)) {
    const Vec3 axis_point = c->origin + dot(p - c->origin, c->axis) * c->axis;
    return axis_point + c->radius * normalized(p - axis_point);
  }
  if (const auto* sp = std::get_if<Sphere>(&s)) return sp->center + sp->radius * normalized(p - sp->center);
  return std::nullopt;
}

Vec3 surface_normal(const Surface& s, Vec3 p) {
  if (const auto* q = std::get_if<Plane>(&s)) return q->normal;
  if (const auto* c = std::get_if<Cylinder>(&s)) {
    const Vec3 v = p - c->origin;
    return normalized(v - dot(v, c->axis) * c->axis);
  }
  if (const auto* c = std::get_if<Cone>(&s)) {
    const Vec3 v = p - c->apex;
    const Vec3 radial = normalized(v - dot(v, c->axis) * c->axis);
    return normalized(std::cos(c->half_angle) * radial - std::sin(c->half_angle) * c->axis);
  }
  if (const auto* c = std::get_if<Sphere>(&s)) return normalized(p - c->center);
  if (const auto* t = std::get_if<Torus>(&s)) {
    const Vec3 v = p - t->center;
    const Vec3 core = t->center + t->major_radius * normalized(v - dot(v, t->axis) * t->axis);
    return normalized(p - core);
  }
  return {};
}

bool contains_direction(const Surface& s, Vec3 d) {
  if (const auto* p = std::get_if<Plane>(&s)) return std::abs(dot(p->normal, d)) < 1e-7;
  if (const auto* c = std::get_if<Cylinder>(&s)) return norm(cross(c->axis, d)) < 1e-7;
  return false;
}

}  // namespace vtm::kernel
