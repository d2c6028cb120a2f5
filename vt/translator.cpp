// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vt/translator.h"

#include "kernel/planar_geometry.h"
#include "kernel/polyline.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace vtm::vt {
namespace {

using kernel::Vec3;

Vec3 newell(const std::vector<Vec3>& ring) {
  Vec3 n;
  for (std::size_t i = 0; i < ring.size(); ++i) n = n + kernel::cross(ring[i], ring[(i + 1) % ring.size()]);
  return 0.5 * n;
}


}  // namespace

bool Translator::is_design_face(AFaceId f) const {
  const AFace& fc = t_.face(f);
  return fc.kind == Kind::Original && fc.host.design;
}

double Translator::edge_length(AEdgeId e) const { return kernel::polyline_length(t_.edge(e).polyline); }

Vec3 Translator::edge_point(AEdgeId e, double s) const { return kernel::polyline_point_at(t_.edge(e).polyline, s); }

Vec3 Translator::edge_midpoint(AEdgeId e) const { return edge_point(e, 0.5); }

std::vector<std::vector<Vec3>> Translator::face_rings(AFaceId f) const {
  std::vector<std::vector<Vec3>> rings;
  for (const ALoop& l : t_.face(f).loops) {
    std::vector<Vec3> ring;
    for (const AOrientedEdge& oe : l.edges) {
      auto poly = t_.edge(oe.edge).polyline;
      if (oe.sense == kernel::Sense::Reversed) std::reverse(poly.begin(), poly.end());
      ring.insert(ring.end(), poly.begin(), poly.end() - 1);
    }
    rings.push_back(std::move(ring));
  }
  return rings;
}

Vec3 Translator::face_normal(AFaceId f, Vec3 near) const {
  const AFace& fc = t_.face(f);
  const Vec3 n = kernel::surface_normal(fc.surface, near);
  if (kernel::norm(n) > 0) return fc.sense == kernel::Sense::Forward ? n : -n;
  const auto rings = face_rings(f);
  return rings.empty() ? Vec3{} : kernel::normalized(newell(rings[0]));
}

double Translator::face_area(AFaceId f) const {
  if (is_design_face(f)) return design_.face(kernel::FaceId(t_.face(f).host.id)).area;
  double a = 0;
  for (const auto& ring : face_rings(f)) a += kernel::dot(newell(ring), face_normal(f, ring[0]));
  return std::abs(a);
}

Vec3 Translator::face_centroid(AFaceId f) const {
  if (is_design_face(f)) return design_.face(kernel::FaceId(t_.face(f).host.id)).centroid;
  // Area-weighted centroid of the rings' fan triangles (holes subtract: their area is negative).
  const auto rings = face_rings(f);
  if (rings.empty() || rings[0].empty()) return {};
  const Vec3 n = face_normal(f, rings[0][0]);
  Vec3 sum;
  double area = 0;
  for (const auto& ring : rings)
    for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
      const double a = 0.5 * kernel::dot(kernel::cross(ring[i] - ring[0], ring[i + 1] - ring[0]), n);
      sum = sum + a * ((ring[0] + ring[i] + ring[i + 1]) / 3.0);
      area += a;
    }
  return std::abs(area) > 0 ? sum / area : rings[0][0];
}

bool Translator::face_contains(AFaceId f, Vec3 p) const {
  const auto* plane = std::get_if<kernel::Plane>(&t_.face(f).surface);
  if (!plane) return false;
  const auto [u, v] = kernel::plane_axes(plane->normal);
  kernel::Polygon2 poly;
  const auto rings = face_rings(f);
  for (std::size_t i = 0; i < rings.size(); ++i) {
    kernel::Loop2 loop;
    for (const Vec3& q : rings[i]) loop.push_back({kernel::dot(q, u), kernel::dot(q, v)});
    (i == 0 ? poly.outer : poly.holes.emplace_back()) = std::move(loop);
  }
  return !rings.empty() && kernel::contains(poly, {kernel::dot(p, u), kernel::dot(p, v)});
}

bool Translator::closed_same_sense(AEdgeId a, AEdgeId b, kernel::Vec3 shift) const {
  const Vec3 q = edge_point(a, 0.25) + shift;
  return kernel::distance(q, edge_point(b, 0.25)) <= kernel::distance(q, edge_point(b, 0.75));
}

std::vector<Translator::EdgeTwin> Translator::translated_edges(AFaceId from, AFaceId to, kernel::Vec3 shift,
                                                               double tol) const {
  std::vector<EdgeTwin> out;
  for (const ALoop& lf : t_.face(from).loops)
    for (const AOrientedEdge& of : lf.edges) {
      const AEdge& a = t_.edge(of.edge);
      const kernel::Vec3 mid = edge_midpoint(of.edge) + shift;
      // The midpoints of two polylines of one curve (the sides of a hole cut at two levels,
      // whose facets were split at different points) can differ by more than tol, and so can
      // ends that a split put on the other polyline (split_edge takes its closest point).
      const double slack = std::max(tol, kMidpointSlack * edge_length(of.edge));
      double best = slack;
      std::optional<EdgeTwin> twin;
      for (const ALoop& lt : t_.face(to).loops)
        for (const AOrientedEdge& ot : lt.edges) {
          const AEdge& b = t_.edge(ot.edge);
          const double d = kernel::distance(mid, edge_midpoint(ot.edge));
          if (ot.edge == of.edge || d > best) continue;
          const bool same = kernel::distance(point(a.start) + shift, point(b.start)) <= slack &&
                            kernel::distance(point(a.end) + shift, point(b.end)) <= slack;
          const bool opposite = kernel::distance(point(a.start) + shift, point(b.end)) <= slack &&
                                kernel::distance(point(a.end) + shift, point(b.start)) <= slack;
          if (!same && !opposite) continue;
          best = d;
          twin = EdgeTwin{of.edge, ot.edge, same && (!opposite || closed_same_sense(of.edge, ot.edge, shift))};
        }
      if (twin) out.push_back(*twin);
    }
  return out;
}

}  // namespace vtm::vt
