// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/coincidence.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "kernel/error.h"
#include "kernel/triangle_grid.h"

namespace vtm::hexmesh::detail {
namespace {

using kernel::Vec3;

constexpr std::size_t kMaxRun = 64;

std::uint64_t mix(std::uint64_t h, std::int64_t v) {
  // splitmix64 step: spreads neighbouring cells over the key space.
  std::uint64_t z = h + static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t cell_key(Vec3 p, Vec3 lo, double cell, Vec3 shift) {
  const auto c = [&](double x, double l, double s) { return static_cast<std::int64_t>(std::floor((x - l + s) / cell)); };
  return mix(mix(mix(0, c(p.x, lo.x, shift.x)), c(p.y, lo.y, shift.y)), c(p.z, lo.z, shift.z));
}

// Candidate pairs among points[subset] in one shifted grid, appended to `out`; true if a cell
// held more than kMaxRun of them.
bool grid_pairs(const std::vector<Vec3>& points, const std::vector<std::uint32_t>& subset, Vec3 lo, double cell,
                Vec3 shift, std::vector<std::pair<std::uint32_t, std::uint32_t>>& out) {
  std::vector<std::uint64_t> keys(subset.size());
  for (std::size_t i = 0; i < subset.size(); ++i) keys[i] = cell_key(points[subset[i]], lo, cell, shift);
  std::vector<std::uint64_t> sorted = keys;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) return false;
  std::vector<std::uint32_t> order(subset.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  bool truncated = false;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && keys[order[j]] == keys[order[i]]) ++j;
    truncated = truncated || j - i > kMaxRun;
    const std::size_t end = std::min(j, i + kMaxRun);
    for (std::size_t a = i; a < end; ++a)
      for (std::size_t b = a + 1; b < end; ++b) {
        const std::uint32_t u = subset[order[a]], v = subset[order[b]];
        out.emplace_back(std::min(u, v), std::max(u, v));
      }
    i = j;
  }
  return truncated;
}

// Whether p lies within tol of a face of its cell (unshifted grid).
bool near_border(Vec3 p, Vec3 lo, double cell, double tol) {
  for (int a = 0; a < 3; ++a) {
    const double x = p[a] - lo[a];
    const double f = x - std::floor(x / cell) * cell;
    if (f <= tol || cell - f <= tol) return true;
  }
  return false;
}

}  // namespace

ClosePairs close_pairs(const std::vector<Vec3>& points, double tol) {
  VTM_REQUIRE(tol >= 0, "close_pairs: negative tol");
  ClosePairs r;
  if (points.size() < 2) return r;
  const auto [box_lo, hi] = kernel::bounding_box(points);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> cand;
  std::vector<std::uint32_t> all(points.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  // Cells of about 1/32 of the mean spacing (at least 4 tol): a cell rarely holds two
  // points, and few points lie within tol of a cell face.
  const double spacing = kernel::distance(box_lo, hi) / std::cbrt(static_cast<double>(points.size()));
  const double cell = std::max(4 * tol, spacing / 32);
  // The grid's origin is moved off the bounding box by irrational fractions of a cell: a mesh
  // aligned with its box (nodes on the planes of its sides and on a regular spacing) would
  // otherwise put most of its nodes on cell faces and make almost every point a border point.
  const Vec3 lo = box_lo - cell * Vec3{0.3183098861837907, 0.2763932022500210, 0.4142135623730950};
  if (!(cell > 0) || !std::isfinite(1 / cell)) {  // all points equal: one cell
    r.truncated = grid_pairs(points, all, lo, 1.0, {}, cand);
  } else {
    r.truncated = grid_pairs(points, all, lo, cell, {}, cand);
    std::vector<std::uint32_t> border;
    for (std::uint32_t i = 0; i < points.size(); ++i)
      if (near_border(points[i], lo, cell, tol)) border.push_back(i);
    for (int s = 1; s < 8; ++s) {
      const double h = cell / 2;
      const Vec3 shift{(s & 1) ? h : 0, (s & 2) ? h : 0, (s & 4) ? h : 0};
      r.truncated = grid_pairs(points, border, lo, cell, shift, cand) || r.truncated;
    }
  }
  std::sort(cand.begin(), cand.end());
  cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
  for (const auto& [i, j] : cand)
    if (kernel::distance(points[i], points[j]) <= tol) r.pairs.emplace_back(i, j);
  return r;
}

CheckResult coincident_nodes(const NodeTable& nodes, const std::vector<char>& used, double tol) {
  // The used GRIDs' points; when every GRID is used (a mesher's mesh), the table itself.
  const bool all = std::all_of(used.begin(), used.end(), [](char u) { return u != 0; });
  std::vector<std::uint32_t> used_rows;
  std::vector<Vec3> used_pts;
  if (!all)
    for (std::uint32_t i = 0; i < nodes.id.size(); ++i)
      if (used[i]) {
        used_rows.push_back(i);
        used_pts.push_back(nodes.xyz[i]);
      }
  const std::vector<Vec3>& pts = all ? nodes.xyz : used_pts;
  const auto row = [&](std::uint32_t i) { return all ? i : used_rows[i]; };
  const ClosePairs cp = close_pairs(pts, tol);
  CheckResult r{"coincident_nodes", 0, "", {}};
  for (const auto& [i, j] : cp.pairs)
    fail(
        r,
        [&] {
          return fmt::format("{} & {} (d={:.3g})", nodes.label(row(i)), nodes.label(row(j)),
                             kernel::distance(pts[i], pts[j]));
        },
        [&] { return CheckSite{{}, {{nodes.id[row(i)], nodes.id[row(j)]}}, pts[i]}; });
  r.summary = fmt::format("{} pair(s) of distinct used GRIDs closer than tol={:.3g} (cracks between sub-regions){}",
                          r.failures, tol, cp.truncated ? " [lower bound: very dense cluster]" : "");
  return r;
}

CheckResult coincident_boundary_faces(const std::vector<BoundaryFace>& boundary, const Solids& solids,
                                      const NodeTable& nodes, double tol) {
  // Face i's triangles are tris[first[i], first[i + 1]): those the query of its own centroid skips.
  std::vector<std::array<std::uint32_t, 3>> tris;
  std::vector<std::uint32_t> tri_face, first;
  tris.reserve(2 * boundary.size());
  tri_face.reserve(2 * boundary.size());
  first.reserve(boundary.size() + 1);
  for (std::uint32_t i = 0; i < boundary.size(); ++i) {
    const auto& r = boundary[i].rows;
    first.push_back(static_cast<std::uint32_t>(tris.size()));
    tris.push_back({r[0], r[1], r[2]});
    tri_face.push_back(i);
    if (boundary[i].size == 4) {
      tris.push_back({r[0], r[2], r[3]});
      tri_face.push_back(i);
    }
  }
  first.push_back(static_cast<std::uint32_t>(tris.size()));
  const kernel::TriangleGrid grid(nodes.xyz, tris, tol);
  CheckResult r{"coincident_boundary_faces", 0, "", {}};
  for (std::uint32_t i = 0; i < boundary.size(); ++i) {
    const std::optional<std::uint32_t> other = grid.first_within(centroid(boundary[i], nodes), {first[i], first[i + 1]});
    if (!other) continue;
    const BoundaryFace& under = boundary[tri_face[*other]];
    fail(
        r,
        [&] {
          return fmt::format("{} face {} on {} face", solids.label(boundary[i].solid), face_grids(boundary[i], nodes),
                             solids.label(under.solid));
        },
        [&] { return face_site(boundary[i], solids, nodes, &under); });
  }
  r.summary = fmt::format(
      "{} boundary face(s) lie on another boundary face, i.e. inside the domain (crack, hanging nodes or quad/tri "
      "interface)",
      r.failures);
  return r;
}

}  // namespace vtm::hexmesh::detail
