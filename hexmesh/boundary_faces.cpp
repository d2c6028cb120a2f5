// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/boundary_faces.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <memory>

#include "hexmesh/quality.h"

namespace vtm::hexmesh::detail {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr std::size_t kSlots = 6;  // faces per solid, at most (hex)

using Key = std::array<std::uint32_t, 4>;  // sorted rows; kNone pads a triangle

// The face `local` of solid s in outward order.
BoundaryFace face_of(const Solids& solids, std::size_t s, std::size_t local) {
  const auto& f = outward_faces(solids.type[s])[local];
  const std::uint32_t* n = solids.nodes(s);
  BoundaryFace out{static_cast<std::uint32_t>(s), f[3] < 0 ? 3u : 4u, {}};
  for (std::uint32_t i = 0; i < out.size; ++i) out.rows[i] = n[f[i]];
  if (out.size == 3) out.rows[3] = kNone;
  return out;
}

bool winding(const BoundaryFace& f) {
  const std::uint32_t m = f.size;
  std::uint32_t k = 0;
  for (std::uint32_t i = 1; i < m; ++i)
    if (f.rows[i] < f.rows[k]) k = i;
  return f.rows[(k + 1) % m] < f.rows[(k + m - 1) % m];
}

// The key of a face slot: its rows sorted (kNone, for a triangle, sorts last).
Key sorted_rows(const BoundaryFace& f) {
  Key k = f.rows;
  std::sort(k.begin(), k.end());
  return k;
}

// A face slot in its group: the key but its smallest row (the group's bucket), and the slot.
struct Record {
  std::array<std::uint32_t, 3> rest;
  std::uint32_t slot;
};

// Every face slot, grouped by key: a counting sort on the smallest row writes the records
// bucket by bucket, in slot order; an insertion sort inside a bucket (a row is the smallest of
// a handful of faces) keeps ties in slot order. `start` gets the buckets' bounds. The array is
// left uninitialised (the sort writes every record): 45 MB at 475k hexes not cleared first.
std::unique_ptr<Record[]> grouped_records(const Solids& solids, std::size_t n_nodes, std::vector<std::uint32_t>& start) {
  start.assign(n_nodes + 2, 0);
  for (std::size_t s = 0; s < solids.size(); ++s)
    for (std::size_t l = 0; l < outward_faces(solids.type[s]).size(); ++l) {
      const BoundaryFace f = face_of(solids, s, l);
      ++start[*std::min_element(f.rows.begin(), f.rows.begin() + f.size) + 1];
    }
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::unique_ptr<Record[]> records(new Record[start.back()]);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t s = 0; s < solids.size(); ++s)
    for (std::size_t l = 0; l < outward_faces(solids.type[s]).size(); ++l) {
      const Key k = sorted_rows(face_of(solids, s, l));
      records[fill[k[0]]++] = {{k[1], k[2], k[3]}, static_cast<std::uint32_t>(s * kSlots + l)};
    }
  for (std::size_t b = 0; b + 1 < start.size(); ++b)
    for (std::uint32_t i = start[b] + 1; i < start[b + 1]; ++i) {
      const Record r = records[i];
      std::uint32_t j = i;
      for (; j > start[b] && r.rest < records[j - 1].rest; --j) records[j] = records[j - 1];
      records[j] = r;
    }
  return records;
}

}  // namespace

FaceMatch match_faces(const Solids& solids, const NodeTable& nodes) {
  std::vector<std::uint32_t> start;
  const std::unique_ptr<Record[]> records = grouped_records(solids, nodes.id.size(), start);
  const std::size_t n_records = start.back();
  FaceMatch m;
  std::size_t bucket = 0;
  for (std::size_t i = 0; i < n_records;) {
    while (start[bucket + 1] <= i) ++bucket;  // groups never straddle buckets
    std::size_t j = i + 1;
    while (j < start[bucket + 1] && records[j].rest == records[i].rest) ++j;
    const std::uint32_t f = records[i].slot;
    const BoundaryFace first = face_of(solids, f / kSlots, f % kSlots);
    if (j - i == 1) {
      m.boundary.push_back(first);
    } else if (j - i == 2) {
      const std::uint32_t g = records[i + 1].slot;
      const BoundaryFace second = face_of(solids, g / kSlots, g % kSlots);
      if (winding(first) == winding(second))
        fail(
            m.orientation,
            [&] {
              return fmt::format("{} / {} face {}", solids.label(f / kSlots), solids.label(g / kSlots),
                                 face_grids(first, nodes));
            },
            [&] { return face_site(first, solids, nodes, &second); });
    } else {
      fail(
          m.multiplicity,
          [&] {
            return fmt::format("{} face {} in {} elements", solids.label(f / kSlots), face_grids(first, nodes), j - i);
          },
          [&] {
            CheckSite site = face_site(first, solids, nodes);
            for (std::size_t k = i + 1; k < j; ++k) site.elements.push_back(solids.eid[records[k].slot / kSlots]);
            return site;
          });
    }
    i = j;
  }
  m.multiplicity.summary = fmt::format("{} face(s) shared by more than two elements (duplicate or overlapping elements)",
                                       m.multiplicity.failures);
  m.orientation.summary = fmt::format(
      "{} shared face(s) with the same winding on both sides (overlapping, folded or inverted elements)",
      m.orientation.failures);
  return m;
}

CheckResult boundary_manifold(const std::vector<BoundaryFace>& boundary, const Solids& solids, const NodeTable& nodes) {
  struct Edge {
    std::uint64_t key;
    std::uint32_t face;
    bool forward;
  };
  std::vector<Edge> edges;
  edges.reserve(boundary.size() * 4);
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const BoundaryFace& f = boundary[i];
    for (std::uint32_t k = 0; k < f.size; ++k) {
      const std::uint32_t a = f.rows[k], b = f.rows[(k + 1) % f.size];
      const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
      edges.push_back({key, static_cast<std::uint32_t>(i), a < b});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
  CheckResult r{"boundary_manifold", 0, "", {}};
  std::size_t open = 0, touching = 0, same_way = 0;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const std::size_t n = j - i;
    const bool flipped = n == 2 && edges[i].forward == edges[i + 1].forward;
    if (n != 2 || flipped) {
      open += n == 1;
      touching += n > 2;
      same_way += flipped;
      const auto a = static_cast<std::uint32_t>(edges[i].key >> 32), b = static_cast<std::uint32_t>(edges[i].key);
      fail(
          r,
          [&] {
            return fmt::format("edge {} - {} {}", nodes.label(a), nodes.label(b),
                               flipped ? "traversed the same way by its two boundary faces"
                                       : fmt::format("in {} boundary face(s)", n));
          },
          [&] {
            CheckSite site{{}, {{nodes.id[a], nodes.id[b]}}, 0.5 * (nodes.xyz[a] + nodes.xyz[b])};
            for (std::size_t k = i; k < j; ++k) site.elements.push_back(solids.eid[boundary[edges[k].face].solid]);
            return site;
          });
    }
    i = j;
  }
  r.summary = fmt::format(
      "boundary surface is not a closed oriented 2-manifold: {} edge(s) in one boundary face (holes, hanging "
      "nodes, non-conformal interfaces), {} in more than two (regions touching along an edge), {} traversed the "
      "same way by both faces",
      open, touching, same_way);
  return r;
}

CheckResult quad_tri_conformity(const std::vector<BoundaryFace>& boundary, const Solids& solids,
                                const NodeTable& nodes) {
  using Tri = std::array<std::uint32_t, 3>;
  std::vector<Tri> tris;
  for (const BoundaryFace& f : boundary)
    if (f.size == 3) {
      Tri t{f.rows[0], f.rows[1], f.rows[2]};
      std::sort(t.begin(), t.end());
      tris.push_back(t);
    }
  std::sort(tris.begin(), tris.end());
  CheckResult r{"quad_tri_conformity", 0, "", {}};
  constexpr int kCorners[4][3] = {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}, {0, 1, 3}};
  for (const BoundaryFace& f : boundary) {
    if (f.size != 4 || tris.empty()) continue;
    bool hit = false;
    for (const auto& c : kCorners) {
      Tri t{f.rows[c[0]], f.rows[c[1]], f.rows[c[2]]};
      std::sort(t.begin(), t.end());
      hit = hit || std::binary_search(tris.begin(), tris.end(), t);
    }
    if (hit) fail(r, [&] { return fmt::format("{} face {}", solids.label(f.solid), face_grids(f, nodes)); });
  }
  r.summary = fmt::format(
      "{} boundary quad face(s) meet boundary triangle(s) on the same nodes: hex/tet interface without a pyramid",
      r.failures);
  return r;
}

}  // namespace vtm::hexmesh::detail
