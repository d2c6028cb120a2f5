// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/cell_labels.h"

#include <fmt/format.h>

#include <algorithm>
#include <variant>
#include <vector>

namespace vtm::app {

std::string face_label(const kernel::Model& m, const vt::AnalysisTopology& t, vt::AFaceId f) {
  const vt::Host h = t.design_host(2, f.value());
  const std::string base = h.design && h.dim == 2 ? m.face(kernel::FaceId(h.id)).name : "parasite face";
  return fmt::format("{} [{}]", base, f.value());
}

CellExtent cell_extent(const vt::AnalysisTopology& t, vt::ABodyId b) {
  std::vector<kernel::Vec3> points;
  for (const vt::AOrientedFace& of : t.body(b).faces)
    for (const vt::ALoop& l : t.face(of.face).loops)
      for (const vt::AOrientedEdge& oe : l.edges)
        points.insert(points.end(), t.edge(oe.edge).polyline.begin(), t.edge(oe.edge).polyline.end());
  const auto [lo, hi] = kernel::bounding_box(points);
  return {t.body(b).faces.size(), lo, hi};
}

std::string cell_region(const kernel::Model& m, const vt::AnalysisTopology& t, vt::ABodyId b) {
  CellExtent e = cell_extent(t, b);
  std::string faces;
  for (const vt::AOrientedFace& of : t.body(b).faces) {
    faces += (faces.empty() ? "" : ", ") + face_label(m, t, of.face);
    // A curved face bulges beyond its edges (a dome's only edge is its rim): its design
    // face's triangles widen the box (all of them, also for a piece of a split face).
    const vt::Host h = t.design_host(2, of.face.value());
    if (!h.design || h.dim != 2) continue;
    const kernel::Face& df = m.face(kernel::FaceId(h.id));
    if (std::holds_alternative<kernel::Plane>(df.surface)) continue;
    for (std::uint32_t tri : df.triangles)
      for (std::uint32_t v : m.triangles()[tri].v) {
        const kernel::Vec3 p = m.points()[v];
        e.lo = {std::min(e.lo.x, p.x), std::min(e.lo.y, p.y), std::min(e.lo.z, p.z)};
        e.hi = {std::max(e.hi.x, p.x), std::max(e.hi.y, p.y), std::max(e.hi.z, p.z)};
      }
  }
  // + 0.0 turns a -0 into 0: the same text on every platform.
  return fmt::format("cell {} (box ({:.4g}, {:.4g}, {:.4g}) .. ({:.4g}, {:.4g}, {:.4g}); {} faces: {})", b.value(),
                     e.lo.x + 0.0, e.lo.y + 0.0, e.lo.z + 0.0, e.hi.x + 0.0, e.hi.y + 0.0, e.hi.z + 0.0, e.faces, faces);
}

}  // namespace vtm::app
