// SPDX-License-Identifier: AGPL-3.0-or-later
// Curved faces of residual cells meshed on the model's facets (hexmesh/facet_triangles.h).
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <tuple>
#include <vector>

#include "hexmesh/facet_triangles.h"

using namespace vtm;
using kernel::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Half a cylinder (radius 5, height 10) as OpenSCAD facets it: 4 strips, each split in two.
/// Points 0..4 at z = 0, 5..9 at z = 10, counter-clockwise seen from outside.
hexmesh::FacetedFace half_cylinder() {
  hexmesh::FacetedFace f;
  for (double z : {0.0, 10.0})
    for (int k = 0; k <= 4; ++k) f.points.push_back({5 * std::cos(kPi * k / 4), 5 * std::sin(kPi * k / 4), z});
  for (std::uint32_t k = 0; k < 4; ++k) {
    f.facets.push_back({k, k + 1, k + 6});
    f.facets.push_back({k, k + 6, k + 5});
  }
  return f;
}

std::vector<Vec3> divided(Vec3 a, Vec3 b, int n) {
  std::vector<Vec3> out;
  for (int j = 0; j <= n; ++j) out.push_back(j == 0 ? a : j == n ? b : a + (static_cast<double>(j) / n) * (b - a));
  return out;
}

/// A polyline's nodes: every corner, m nodes a segment.
std::vector<Vec3> nodes_along(const std::vector<Vec3>& poly, int m) {
  std::vector<Vec3> out{poly.front()};
  for (std::size_t i = 0; i + 1 < poly.size(); ++i) {
    const auto d = divided(poly[i], poly[i + 1], m);
    out.insert(out.end(), d.begin() + 1, d.end());
  }
  return out;
}

/// The face's boundary: bottom arc, the side at 180 degrees, top arc back, the side at 0.
std::vector<hexmesh::BoundaryRun> half_cylinder_boundary(const hexmesh::FacetedFace& f) {
  std::vector<Vec3> bottom(f.points.begin(), f.points.begin() + 5), top;
  for (int k = 9; k >= 5; --k) top.push_back(f.points[k]);
  return {{bottom, nodes_along(bottom, 2)},
          {{f.points[4], f.points[9]}, divided(f.points[4], f.points[9], 5)},
          {top, nodes_along(top, 2)},
          {{f.points[5], f.points[0]}, divided(f.points[5], f.points[0], 5)}};
}

double facet_area(const hexmesh::FacetedFace& f) {
  double a = 0;
  for (const auto& t : f.facets) a += 0.5 * kernel::norm(kernel::cross(f.points[t[1]] - f.points[t[0]], f.points[t[2]] - f.points[t[0]]));
  return a;
}

/// Sum of the triangles' areas, each signed by its facet's normal (the facet it lies in).
double signed_area(const hexmesh::TriangleMesh& m, const hexmesh::FacetedFace& f) {
  double a = 0;
  for (const auto& t : m.triangles) {
    const Vec3 n = kernel::cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
    const Vec3 c = (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]) / 3.0;
    // The facet nearest the centroid (its plane through it).
    double best = 1e300;
    Vec3 normal;
    for (const auto& ft : f.facets) {
      const Vec3 fn = kernel::normalized(kernel::cross(f.points[ft[1]] - f.points[ft[0]], f.points[ft[2]] - f.points[ft[0]]));
      const Vec3 mid = (f.points[ft[0]] + f.points[ft[1]] + f.points[ft[2]]) / 3.0;
      const double d = std::abs(kernel::dot(c - f.points[ft[0]], fn)) + 1e-3 * kernel::norm(c - mid);
      if (d < best) best = d, normal = fn;
    }
    a += 0.5 * kernel::dot(n, normal);
  }
  return a;
}

}  // namespace

TEST_CASE("hexmesh/facet_triangles: half a cylinder is meshed on its facets, boundary nodes kept", "[hexmesh][unit]") {
  const hexmesh::FacetedFace f = half_cylinder();
  const auto boundary = half_cylinder_boundary(f);
  const auto m = hexmesh::facet_triangles(f, boundary, 1.0, 1e-9);
  REQUIRE(m.has_value());
  std::set<std::tuple<double, double, double>> points;
  for (const Vec3& p : m.value().points) points.insert({p.x, p.y, p.z});
  for (const auto& run : boundary)
    for (const Vec3& p : run.nodes) CHECK(points.count({p.x, p.y, p.z}));  // bit for bit
  // Every node on the facets: at radius 5 at most, on the chord polygon at least.
  for (const Vec3& p : m.value().points) {
    CHECK(std::hypot(p.x, p.y) <= 5 + 1e-12);
    CHECK(std::hypot(p.x, p.y) >= 5 * std::cos(kPi / 8) - 1e-12);
  }
  // The triangles tile the facets, each facing the way its facet does.
  CHECK(signed_area(m.value(), f) == Approx(facet_area(f)).epsilon(1e-12));
  CHECK(hexmesh::facet_triangles(f, boundary, 1.0, 1e-9).value() == m.value());  // deterministic
}

TEST_CASE("hexmesh/facet_triangles: a point the booleans left on a boundary side is dropped", "[hexmesh][unit]") {
  // The first strip's bottom side split at its middle (point 10), as a boolean cutting the
  // strip's diagonal would leave it: the facets fan from it, but it is no node of the edge.
  hexmesh::FacetedFace f = half_cylinder();
  const Vec3 m = 0.5 * (f.points[0] + f.points[1]);
  f.points.push_back(m);
  f.facets[0] = {0, 10, 5};
  f.facets[1] = {10, 1, 6};
  f.facets.push_back({10, 6, 5});
  auto boundary = half_cylinder_boundary(f);
  boundary[0].polyline.insert(boundary[0].polyline.begin() + 1, m);
  boundary[0].nodes = nodes_along(std::vector<Vec3>(f.points.begin(), f.points.begin() + 5), 3);  // thirds: not the middle
  const auto out = hexmesh::facet_triangles(f, boundary, 1.0, 1e-9);
  INFO((out.has_value() ? std::string() : out.error().message));
  REQUIRE(out.has_value());
  for (const Vec3& p : out.value().points) CHECK_FALSE(p == m);
  CHECK(signed_area(out.value(), f) == Approx(facet_area(f)).epsilon(1e-12));
}

TEST_CASE("hexmesh/facet_triangles: a closed face (an octahedron) has no boundary and is tiled", "[hexmesh][unit]") {
  hexmesh::FacetedFace f;
  f.points = {{5, 0, 0}, {0, 5, 0}, {-5, 0, 0}, {0, -5, 0}, {0, 0, 5}, {0, 0, -5}};
  for (std::uint32_t k = 0; k < 4; ++k) {
    f.facets.push_back({k, (k + 1) % 4, 4});
    f.facets.push_back({(k + 1) % 4, k, 5});
  }
  const auto m = hexmesh::facet_triangles(f, {}, 1.5, 1e-9);
  REQUIRE(m.has_value());
  CHECK(m.value().triangles.size() > 8 * 4);
  CHECK(signed_area(m.value(), f) == Approx(facet_area(f)).epsilon(1e-12));
}

TEST_CASE("hexmesh/facet_triangles: a boundary that is not on the facets is refused", "[hexmesh][unit]") {
  const hexmesh::FacetedFace f = half_cylinder();
  auto boundary = half_cylinder_boundary(f);
  boundary[1].polyline[1].z = 11;  // no facet corner
  const auto m = hexmesh::facet_triangles(f, boundary, 1.0, 1e-9);
  REQUIRE_FALSE(m.has_value());
  CHECK(m.error().code == "not_faceted");
  // A boundary side left out: the facets' side of one facet is on no boundary edge.
  const auto open = hexmesh::facet_triangles(f, {half_cylinder_boundary(f)[0]}, 1.0, 1e-9);
  REQUIRE_FALSE(open.has_value());
  CHECK(open.error().code == "not_faceted");
}

TEST_CASE("hexmesh/facet_triangles: a piece of the face keeps the facets its boundary encloses", "[hexmesh][unit]") {
  // The half cylinder split at its third ruling (points 2 and 7), as a cut along the facets
  // splits a design face: the piece of the first two strips.
  const hexmesh::FacetedFace f = half_cylinder();
  std::vector<Vec3> bottom = {f.points[0], f.points[1], f.points[2]}, top = {f.points[7], f.points[6], f.points[5]};
  const std::vector<hexmesh::BoundaryRun> boundary = {{bottom, nodes_along(bottom, 2)},
                                                      {{f.points[2], f.points[7]}, divided(f.points[2], f.points[7], 5)},
                                                      {top, nodes_along(top, 2)},
                                                      {{f.points[5], f.points[0]}, divided(f.points[5], f.points[0], 5)}};
  const auto m = hexmesh::facet_triangles(f, boundary, 1.0, 1e-9);
  INFO((m.has_value() ? std::string() : m.error().message));
  REQUIRE(m.has_value());
  hexmesh::FacetedFace piece = f;
  piece.facets.resize(4);  // the first two strips
  CHECK(signed_area(m.value(), f) == Approx(facet_area(piece)).epsilon(1e-12));
  for (const Vec3& p : m.value().points) CHECK(std::atan2(p.y, p.x) <= kPi / 2 + 1e-12);  // none beyond the cut
  // The other way round, the boundary encloses the other piece (the facets right of it):
  // the first two strips' complement.
  std::vector<hexmesh::BoundaryRun> reversed;
  for (auto it = boundary.rbegin(); it != boundary.rend(); ++it) {
    hexmesh::BoundaryRun r = *it;
    std::reverse(r.polyline.begin(), r.polyline.end());
    std::reverse(r.nodes.begin(), r.nodes.end());
    reversed.push_back(std::move(r));
  }
  const auto other = hexmesh::facet_triangles(f, reversed, 1.0, 1e-9);
  // Reversed, the runs leave the piece on their right: the facets on their left are the
  // other two strips, whose boundary (the rest of the face's rim) is not given.
  REQUIRE_FALSE(other.has_value());
  CHECK(other.error().code == "not_faceted");
}

TEST_CASE("hexmesh/facet_triangles: a piece cut across the facets at one height (a level cut) is meshed below the cut",
          "[hexmesh][unit]") {
  // The half cylinder cut at z = 4: the cut runs from ruling to ruling across each strip (and
  // its diagonal), through no facet corner; the piece is the part below it.
  const hexmesh::FacetedFace f = half_cylinder();
  std::vector<Vec3> bottom(f.points.begin(), f.points.begin() + 5), cut;
  for (int k = 4; k >= 0; --k) cut.push_back({f.points[k].x, f.points[k].y, 4});
  const std::vector<hexmesh::BoundaryRun> boundary = {{bottom, nodes_along(bottom, 2)},
                                                      {{f.points[4], cut.front()}, divided(f.points[4], cut.front(), 2)},
                                                      {cut, nodes_along(cut, 2)},
                                                      {{cut.back(), f.points[0]}, divided(cut.back(), f.points[0], 2)}};
  const auto m = hexmesh::facet_triangles(f, boundary, 1.0, 1e-9);
  INFO((m.has_value() ? std::string() : m.error().message));
  REQUIRE(m.has_value());
  CHECK(signed_area(m.value(), f) == Approx(0.4 * facet_area(f)).epsilon(1e-12));
  for (const Vec3& p : m.value().points) CHECK(p.z <= 4 + 1e-12);
  std::set<std::tuple<double, double, double>> points;
  for (const Vec3& p : m.value().points) points.insert({p.x, p.y, p.z});
  for (const auto& run : boundary)
    for (const Vec3& p : run.nodes) CHECK(points.count({p.x, p.y, p.z}));  // the boundary's nodes, bit for bit
  // The diagonals' crossings of the cut are no nodes of it: every point on the cut is a node.
  std::set<std::tuple<double, double, double>> cut_nodes;
  for (const Vec3& p : boundary[2].nodes) cut_nodes.insert({p.x, p.y, p.z});
  for (const Vec3& p : m.value().points)
    if (std::abs(p.z - 4) < 1e-12) CHECK(cut_nodes.count({p.x, p.y, p.z}));
}
