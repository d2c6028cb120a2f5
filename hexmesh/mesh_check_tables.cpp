// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/mesh_check_tables.h"

#include <fmt/format.h>

#include <cmath>

namespace vtm::hexmesh::detail {

using kernel::Vec3;

std::string NodeTable::label(std::uint32_t row) const {
  const Vec3 p = xyz[row];
  return fmt::format("GRID {} ({:.6g}, {:.6g}, {:.6g})", id[row], p.x, p.y, p.z);
}

std::string Solids::label(std::size_t s) const {
  return fmt::format("{} {} (PID {})", card_name(type[s]), eid[s], pid[s]);
}

Vec3 centroid(const BoundaryFace& f, const NodeTable& nodes) {
  Vec3 c{};
  for (std::uint32_t i = 0; i < f.size; ++i) c = c + nodes.xyz[f.rows[i]];
  return c / static_cast<double>(f.size);
}

double area(const BoundaryFace& f, const NodeTable& nodes) {
  const auto p = [&](int i) { return nodes.xyz[f.rows[i]]; };
  if (f.size == 3) return 0.5 * norm(cross(p(1) - p(0), p(2) - p(0)));
  const double g = 0.5 / std::sqrt(3.0);
  double a = 0;
  for (double u : {0.5 - g, 0.5 + g})
    for (double v : {0.5 - g, 0.5 + g}) {
      const Vec3 xu = (1 - v) * (p(1) - p(0)) + v * (p(2) - p(3));
      const Vec3 xv = (1 - u) * (p(3) - p(0)) + u * (p(2) - p(1));
      a += 0.25 * norm(cross(xu, xv));
    }
  return a;
}

CheckSite face_site(const BoundaryFace& f, const Solids& solids, const NodeTable& nodes, const BoundaryFace* other) {
  CheckSite site{{}, {}, centroid(f, nodes)};
  for (const BoundaryFace* g : {&f, other}) {
    if (!g) continue;
    site.elements.push_back(solids.eid[g->solid]);
    site.grids.emplace_back();
    for (std::uint32_t i = 0; i < g->size; ++i) site.grids.back().push_back(nodes.id[g->rows[i]]);
  }
  return site;
}

std::string face_grids(const BoundaryFace& f, const NodeTable& nodes) {
  std::string out = "GRIDs [";
  for (std::uint32_t i = 0; i < f.size; ++i) out += fmt::format("{}{}", i ? ", " : "", nodes.id[f.rows[i]]);
  return out + "]";
}

}  // namespace vtm::hexmesh::detail
