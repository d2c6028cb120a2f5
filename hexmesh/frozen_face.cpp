// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/frozen_face.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "kernel/error.h"
#include "kernel/polyline.h"

namespace vtm::hexmesh {

namespace {

/// The ends of the quad edges used by one quad only, ascending.
std::vector<std::uint32_t> boundary_nodes(const std::vector<std::array<std::uint32_t, 4>>& quads) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& q : quads)
    for (int c = 0; c < 4; ++c) ++uses[std::minmax(q[c], q[(c + 1) % 4])];
  std::set<std::uint32_t> out;
  for (const auto& [e, n] : uses)
    if (n == 1) out.insert(e.first), out.insert(e.second);
  return {out.begin(), out.end()};
}

}  // namespace

std::vector<FrozenEdge> frozen_edges(const vt::AnalysisTopology& t, vt::AFaceId f,
                                     const std::vector<std::array<std::uint32_t, 4>>& quads,
                                     const std::vector<kernel::Vec3>& points, const std::vector<int>& divisions,
                                     double on_edge) {
  VTM_REQUIRE(on_edge > 0, "frozen_edges: the tolerance must be > 0");
  for (const auto& q : quads)
    for (std::uint32_t id : q)
      VTM_REQUIRE(id >= 1 && id <= points.size(), "frozen_edges: face " + std::to_string(f.value()) +
                                                      ": node " + std::to_string(id) + " is not a frozen node");
  const auto boundary = boundary_nodes(quads);
  std::vector<FrozenEdge> out;
  std::set<vt::AEdgeId> seen;
  for (const vt::ALoop& l : t.face(f).loops)
    for (const auto& oe : l.edges) {
      if (!seen.insert(oe.edge).second) continue;
      const vt::AEdge& e = t.edge(oe.edge);
      std::vector<std::pair<double, std::uint32_t>> on;
      for (std::uint32_t id : boundary)
        if (kernel::dist_to_polyline(points[id - 1], e.polyline) <= on_edge)
          on.push_back({kernel::arc_length_at(e.polyline, points[id - 1]), id});
      std::sort(on.begin(), on.end());
      // A closed edge (a circle with one vertex) ends where it starts: its vertex's node twice.
      if (e.start == e.end && !on.empty()) on.push_back({1e300, on.front().second});
      const std::string where = "mesh_cells: frozen face " + std::to_string(f.value()) + ", edge " +
                                std::to_string(oe.edge.value()) + ": ";
      const int n = divisions.at(oe.edge.value());
      VTM_REQUIRE(on.size() == static_cast<std::size_t>(n) + 1,
                  where + std::to_string(on.size()) + " frozen nodes lie on the edge, its " + std::to_string(n) +
                      " divisions need " + std::to_string(n + 1) + " (the recipe must keep a frozen edge's divisions)");
      VTM_REQUIRE(kernel::distance(points[on.front().second - 1], t.vertex(e.start).point) <= on_edge &&
                      kernel::distance(points[on.back().second - 1], t.vertex(e.end).point) <= on_edge,
                  where + "the frozen nodes on it do not reach its ends");
      FrozenEdge fe{oe.edge, {}};
      for (const auto& [s, id] : on) fe.nodes.push_back(id);
      out.push_back(std::move(fe));
    }
  return out;
}

}  // namespace vtm::hexmesh
