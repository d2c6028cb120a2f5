// SPDX-License-Identifier: AGPL-3.0-or-later
// Residual cells filled hex-dominant (hexmesh/residual_fill.h, paper §3.5): pyramids on the
// quads shared with hexes, tets for the rest.
//
//   unit cube, bottom = 4 x 4 hex quads      wedge (30 degrees at x = 0): the apexes of the
//   +-------+                                first column would cross the slope and are
//   |  tets |                                lowered
//   |^^^^^^^|  <- 16 pyramids                          ____----+
//   +=======+  <- hexes below                   ___----  tets  |
//                                              +==============+  hex quads
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <iostream>
#include <map>
#include <set>

#include "hexmesh/quality.h"
#include "hexmesh/residual_fill.h"
#include "hexmesh/tetgen_backend.h"
#include "kernel/error.h"

using namespace vtm::hexmesh;
using vtm::kernel::Vec3;

namespace {

using Quad = std::array<std::uint32_t, 4>;
using Triangle = std::array<std::uint32_t, 3>;

/// The point of node id in b (boundary nodes, then the new nodes of m).
struct Points {
  std::map<std::uint32_t, Vec3> at;
  Points(const ResidualBoundary& b, const ResidualMesh& m) {
    for (const Node& n : b.nodes) at[n.id] = n.point;
    for (const Node& n : m.new_nodes) at[n.id] = n.point;
  }
  template <std::size_t N>
  std::array<Vec3, N> of(const Element& e) const {
    std::array<Vec3, N> p;
    for (std::size_t k = 0; k < N; ++k) p[k] = at.at(e.nodes[k]);
    return p;
  }
};

/// Reverses f (keeping node 0) unless its right-hand normal points along `inward`.
template <std::size_t N>
std::array<std::uint32_t, N> oriented(std::array<std::uint32_t, N> f, const std::map<std::uint32_t, Vec3>& pt, Vec3 inward) {
  Vec3 n{};
  for (std::size_t k = 1; k + 1 < N; ++k) n = n + cross(pt.at(f[k]) - pt.at(f[0]), pt.at(f[k + 1]) - pt.at(f[0]));
  if (dot(n, inward) < 0) std::reverse(f.begin() + 1, f.end());
  return f;
}

/// The surface grid of the box [lo, hi] with n[a] divisions along axis a; node ids
/// id_base + 3 * (linear index) (not contiguous). Faces 2a (low side of axis a) and 2a + 1
/// (high side) listed in hex_faces become hex quads, the others own quads; normals towards
/// the box's centre, or away from it for a void.
void add_box(ResidualBoundary& b, Vec3 lo, Vec3 hi, std::array<int, 3> n, const std::set<int>& hex_faces, bool is_void,
             std::uint32_t id_base) {
  std::map<std::array<int, 3>, std::uint32_t> id;
  std::map<std::uint32_t, Vec3> pt;
  for (const Node& nd : b.nodes) pt[nd.id] = nd.point;
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k) {
        if (i != 0 && i != n[0] && j != 0 && j != n[1] && k != 0 && k != n[2]) continue;
        const std::uint32_t v = id_base + 3 * static_cast<std::uint32_t>((i * (n[1] + 1) + j) * (n[2] + 1) + k);
        const Vec3 p{lo.x + (hi.x - lo.x) * i / n[0], lo.y + (hi.y - lo.y) * j / n[1], lo.z + (hi.z - lo.z) * k / n[2]};
        id[{i, j, k}] = v;
        pt[v] = p;
        b.nodes.push_back({v, p});
      }
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const int u = (a + 1) % 3, w = (a + 2) % 3;
      Vec3 inward{};
      inward = a == 0 ? Vec3{1, 0, 0} : (a == 1 ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
      if (side == 1) inward = -inward;
      if (is_void) inward = -inward;
      for (int s = 0; s < n[u]; ++s)
        for (int t = 0; t < n[w]; ++t) {
          auto node = [&](int du, int dw) {
            std::array<int, 3> c{};
            c[a] = side * n[a];
            c[u] = s + du;
            c[w] = t + dw;
            return id.at(c);
          };
          const Quad q = oriented(Quad{node(0, 0), node(1, 0), node(1, 1), node(0, 1)}, pt, inward);
          (hex_faces.count(2 * a + side) ? b.hex_quads : b.own_quads).push_back(q);
        }
    }
}

double total_volume(const ResidualBoundary& b, const ResidualMesh& m, double* min_pyramid_sj = nullptr,
                    double* min_tet_volume = nullptr) {
  const Points p(b, m);
  double v = 0, sj = 1, tv = 1e300;
  for (const Element& e : m.pyramids) {
    const auto q = p.of<5>(e);
    v += signed_volume(ElementType::Pyramid5, q);
    sj = std::min(sj, scaled_jacobian(ElementType::Pyramid5, q));
  }
  for (const Element& e : m.tets) {
    const double t = signed_volume(ElementType::Tet4, p.of<4>(e));
    v += t;
    tv = std::min(tv, t);
  }
  if (min_pyramid_sj) *min_pyramid_sj = sj;
  if (min_tet_volume) *min_tet_volume = tv;
  return v;
}

/// Conformity: interior faces in two elements with opposite orientations; the faces used once
/// are exactly the hex quads (pyramid bases) and triangles covering the own faces.
std::vector<std::string> conformity(const ResidualBoundary& b, const ResidualMesh& m) {
  std::map<std::vector<std::uint32_t>, std::vector<std::vector<std::uint32_t>>> faces;
  auto add = [&](const Element& e) {
    for (const auto& f : outward_faces(e.type)) {
      std::vector<std::uint32_t> face;
      for (int k : f)
        if (k >= 0) face.push_back(e.nodes[k]);
      auto key = face;
      std::sort(key.begin(), key.end());
      std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
      faces[key].push_back(face);
    }
  };
  for (const Element& e : m.pyramids) add(e);
  for (const Element& e : m.tets) add(e);
  std::set<std::vector<std::uint32_t>> hex_keys, own_sets;
  for (const auto& q : b.hex_quads) {
    std::vector<std::uint32_t> k(q.begin(), q.end());
    std::sort(k.begin(), k.end());
    hex_keys.insert(k);
  }
  for (const auto& q : b.own_quads) {
    std::vector<std::uint32_t> k(q.begin(), q.end());
    std::sort(k.begin(), k.end());
    own_sets.insert(k);
  }
  std::set<std::vector<std::uint32_t>> own_tris;
  for (const auto& t : b.own_triangles) {
    std::vector<std::uint32_t> k(t.begin(), t.end());
    std::sort(k.begin(), k.end());
    own_tris.insert(k);
  }
  std::vector<std::string> bad;
  std::size_t boundary_quads = 0, boundary_tris = 0, own_tris_seen = 0;
  for (const auto& [key, uses] : faces) {
    const std::string name = "face at node " + std::to_string(key[0]) + " (" + std::to_string(key.size()) + " nodes)";
    if (uses.size() == 1) {
      if (key.size() == 4) {
        ++boundary_quads;
        if (!hex_keys.count(key)) bad.push_back(name + " used once and no hex quad");
        continue;
      }
      ++boundary_tris;
      if (own_tris.count(key)) {
        ++own_tris_seen;
        continue;
      }
      bool in_quad = false;
      for (const auto& q : own_sets) in_quad = in_quad || std::includes(q.begin(), q.end(), key.begin(), key.end());
      if (!in_quad) bad.push_back(name + " used once and on no own face");
      continue;
    }
    const auto& a = uses[0];
    std::vector<std::uint32_t> rev{a[0]};
    for (std::size_t k = a.size() - 1; k >= 1; --k) rev.push_back(a[k]);
    if (uses.size() != 2 || uses[1] != rev) bad.push_back(name + " used " + std::to_string(uses.size()) + " times or twice one way");
  }
  if (boundary_quads != b.hex_quads.size()) bad.push_back("boundary quads " + std::to_string(boundary_quads));
  if (boundary_tris != 2 * b.own_quads.size() + b.own_triangles.size())
    bad.push_back("boundary triangles " + std::to_string(boundary_tris));
  if (own_tris_seen != b.own_triangles.size()) bad.push_back("own triangles seen " + std::to_string(own_tris_seen));
  return bad;
}

/// The fill's volume is `volume`, its pyramids and tets positive, and it is conformal.
void require_filled(const ResidualBoundary& b, const ResidualMesh& m, double volume) {
  double sj = 0, tv = 0;
  CHECK(total_volume(b, m, &sj, &tv) == Approx(volume).margin(1e-9));
  CHECK(sj > 0);
  CHECK(tv > 0);
  const auto bad = conformity(b, m);
  for (const auto& s : bad) INFO(s);
  CHECK(bad.empty());
}

/// Ids: boundary nodes keep theirs; new ones from `first` up, contiguous; elements from first_element.
void check_ids(const ResidualBoundary& b, const ResidualMesh& m, const ResidualNumbering& num) {
  std::set<std::uint32_t> boundary_ids;
  for (const Node& n : b.nodes) boundary_ids.insert(n.id);
  for (std::size_t k = 0; k < m.new_nodes.size(); ++k) CHECK(m.new_nodes[k].id == num.first_node + k);
  std::set<std::uint32_t> used;
  for (const auto* list : {&m.pyramids, &m.tets})
    for (const Element& e : *list)
      for (int k = 0; k < node_count(e.type); ++k) used.insert(e.nodes[k]);
  for (std::uint32_t v : used)
    CHECK((boundary_ids.count(v) == 1 || (v >= num.first_node && v < num.first_node + m.new_nodes.size())));
  for (std::uint32_t v : boundary_ids) CHECK(used.count(v) == 1);  // every boundary node is still there
  std::uint32_t e = num.first_element;
  for (const auto* list : {&m.pyramids, &m.tets})
    for (const Element& el : *list) CHECK(el.id == e++);
}

/// The boundary of a union of grid voxels (voxel (i, j, k) spans xs[i..i+1] x ys[j..j+1] x
/// zs[k..k+1]; `inside` says which are in): every voxel face not shared with another voxel, its
/// normal into its voxel; a face becomes a hex quad where is_hex(its centre, its normal) says
/// so. Node ids 1 + 2 * (linear grid index).
template <class Inside, class IsHex>
ResidualBoundary voxel_boundary(const std::vector<double>& xs, const std::vector<double>& ys,
                                const std::vector<double>& zs, Inside inside, IsHex is_hex) {
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1, nz = static_cast<int>(zs.size()) - 1;
  auto in = [&](int i, int j, int k) { return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && inside(i, j, k); };
  auto id = [&](int i, int j, int k) { return static_cast<std::uint32_t>(1 + 2 * ((i * (ny + 1) + j) * (nz + 1) + k)); };
  auto point = [&](int i, int j, int k) { return Vec3{xs[i], ys[j], zs[k]}; };
  ResidualBoundary b;
  std::map<std::uint32_t, Vec3> pt;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        if (!in(i, j, k)) continue;
        for (int a = 0; a < 3; ++a)
          for (int side = 0; side < 2; ++side) {
            std::array<int, 3> c{i, j, k}, nb{i, j, k};
            nb[a] += side ? 1 : -1;
            if (in(nb[0], nb[1], nb[2])) continue;
            const int u = (a + 1) % 3, w = (a + 2) % 3;
            std::array<std::array<int, 3>, 4> corner;
            for (int m = 0; m < 4; ++m) {
              corner[m] = c;
              corner[m][a] += side;
              corner[m][u] += (m == 1 || m == 2);
              corner[m][w] += (m >= 2);
            }
            Quad q;
            for (int m = 0; m < 4; ++m) {
              q[m] = id(corner[m][0], corner[m][1], corner[m][2]);
              pt[q[m]] = point(corner[m][0], corner[m][1], corner[m][2]);
            }
            Vec3 inward{};
            inward = a == 0 ? Vec3{1, 0, 0} : (a == 1 ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
            if (side) inward = -inward;
            q = oriented(q, pt, inward);
            const Vec3 centre = 0.25 * (pt[q[0]] + pt[q[1]] + pt[q[2]] + pt[q[3]]);
            (is_hex(centre, inward) ? b.hex_quads : b.own_quads).push_back(q);
          }
      }
  for (const auto& [v, p] : pt) b.nodes.push_back({v, p});
  return b;
}

ResidualBoundary unit_cube(int n = 4) {
  ResidualBoundary b;
  add_box(b, {0, 0, 0}, {1, 1, 1}, {n, n, n}, {4}, false, 7);
  return b;
}

}  // namespace

TEST_CASE("hexmesh/residual_fill: unit cube on a 4 x 4 grid of hex quads", "[hexmesh][residual_fill]") {
  const ResidualBoundary b = unit_cube();
  REQUIRE(b.hex_quads.size() == 16);
  REQUIRE(b.own_quads.size() == 80);
  const ResidualNumbering num{5000, 900};
  ResidualOptions opt;
  opt.size = 0.25;
  opt.property = 3;
  const auto r = fill_residual(b, opt, num);
  REQUIRE(r.has_value());
  const ResidualMesh& m = r.value();
  CHECK(m.pyramids.size() == 16);
  CHECK(m.tets.size() > 16);
  for (int l : m.lowerings) CHECK(l == 0);  // nothing in the way of the first apexes
  // The apexes are on the quads' normals at half the edge (0.125 above the bottom).
  for (std::size_t i = 0; i < 16; ++i) CHECK(m.new_nodes[i].point.z == Approx(0.125));
  check_ids(b, m, num);
  require_filled(b, m, 1);
  for (const Element& e : m.tets) CHECK(e.property == 3);
  Points p(b, m);
  double worst_ratio = 1;
  for (const Element& e : m.tets) worst_ratio = std::min(worst_ratio, tet_radius_ratio(p.of<4>(e)));
  CHECK(worst_ratio > 0.05);
}

TEST_CASE("hexmesh/residual_fill: the cube turned 45 degrees, grid lines running diagonally", "[hexmesh][residual_fill]") {
  // Edges on one grid line a quad apart are collinear and their boxes overlap: they do not
  // meet (an O-grid's core side, dome_plate's cap, was refused as self-intersecting).
  ResidualBoundary b = unit_cube();
  const double c = std::sqrt(0.5);
  for (Node& n : b.nodes) n.point = {c * (n.point.x - n.point.y), c * (n.point.x + n.point.y), n.point.z};
  ResidualOptions opt;
  opt.size = 0.25;
  const auto r = fill_residual(b, opt, ResidualNumbering{5000, 900});
  INFO((r.has_value() ? std::string() : r.error().message));
  REQUIRE(r.has_value());
  CHECK(r.value().pyramids.size() == 16);
  require_filled(b, r.value(), 1);
}

TEST_CASE("hexmesh/residual_fill: a 30-degree wedge lowers the apexes that would cross its slope",
          "[hexmesh][residual_fill]") {
  // Bottom z = 0 (hex quads, 4 x 4 over [0,1]^2), slope z = x tan 30 (own quads), sides y = 0
  // and y = 1 (quads, a triangle at x = 0), end x = 1 (quads). Apex of the first column at
  // h = 0.125 over x = 0.125 would sit above the slope (0.072 there).
  const double t = std::tan(30.0 * 3.14159265358979323846 / 180);
  ResidualBoundary b;
  std::map<std::uint32_t, Vec3> pt;
  auto bottom = [](int i, int j) { return static_cast<std::uint32_t>(1 + i * 5 + j); };
  auto top = [&](int i, int j) { return i == 0 ? bottom(0, j) : static_cast<std::uint32_t>(100 + i * 5 + j); };
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) {
      b.nodes.push_back({bottom(i, j), {i / 4.0, j / 4.0, 0}});
      if (i > 0) b.nodes.push_back({top(i, j), {i / 4.0, j / 4.0, t * i / 4.0}});
    }
  for (const Node& n : b.nodes) pt[n.id] = n.point;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      b.hex_quads.push_back(oriented(Quad{bottom(i, j), bottom(i + 1, j), bottom(i + 1, j + 1), bottom(i, j + 1)}, pt, {0, 0, 1}));
      b.own_quads.push_back(oriented(Quad{top(i, j), top(i + 1, j), top(i + 1, j + 1), top(i, j + 1)}, pt, {t, 0, -1}));
    }
  for (int side = 0; side < 2; ++side) {
    const int j = side * 4;
    const Vec3 in{0, side ? -1.0 : 1.0, 0};
    b.own_triangles.push_back(oriented(Triangle{bottom(0, j), bottom(1, j), top(1, j)}, pt, in));
    for (int i = 1; i < 4; ++i)
      b.own_quads.push_back(oriented(Quad{bottom(i, j), bottom(i + 1, j), top(i + 1, j), top(i, j)}, pt, in));
  }
  for (int j = 0; j < 4; ++j)
    b.own_quads.push_back(oriented(Quad{bottom(4, j), bottom(4, j + 1), top(4, j + 1), top(4, j)}, pt, {-1, 0, 0}));

  ResidualOptions opt;
  opt.size = 0.15;
  const ResidualNumbering num{1000, 1};
  const auto r = fill_residual(b, opt, num);
  INFO(r.error().message);
  REQUIRE(r.has_value());
  const ResidualMesh& m = r.value();
  REQUIRE(m.lowerings.size() == 16);
  for (std::size_t i = 0; i < 16; ++i) {
    const bool first_column = m.new_nodes[i].point.x < 0.25;
    INFO("quad " << i);
    CHECK((m.lowerings[i] > 0) == first_column);
    // Every apex under the slope.
    CHECK(m.new_nodes[i].point.z < t * m.new_nodes[i].point.x);
  }
  check_ids(b, m, num);
  require_filled(b, m, t / 2);
}

TEST_CASE("hexmesh/residual_fill: an L-shaped residual lowers the apexes under its re-entrant ceiling",
          "[hexmesh][residual_fill]") {
  //   z = 1  +------+               The residual: a slab 0.1 thick over [0,1]^2 and a column
  //          |      |               over x < 0.5; the block above the slab at x > 0.5 is not in
  //          |      |               it. The bottom's quads (0.25 wide) get apexes at 0.125:
  //  z = 0.1 |      +-------+       above the ceiling under the notch (lowered once, to 0.0625),
  //   z = 0  +==============+       free under the column.
  const std::vector<double> xs{0, 0.25, 0.5, 0.75, 1}, ys{0, 0.25, 0.5, 0.75, 1}, zs{0, 0.1, 0.4, 0.7, 1};
  const ResidualBoundary b = voxel_boundary(
      xs, ys, zs, [](int i, int, int k) { return k == 0 || i < 2; },
      [](Vec3 c, Vec3 n) { return c.z == 0 && n.z > 0; });
  REQUIRE(b.hex_quads.size() == 16);
  ResidualOptions opt;
  opt.size = 0.1;
  const ResidualNumbering num{1000, 1};
  const auto r = fill_residual(b, opt, num);
  INFO(r.error().message);
  REQUIRE(r.has_value());
  const ResidualMesh& m = r.value();
  for (std::size_t i = 0; i < 16; ++i) {
    const Vec3 apex = m.new_nodes[i].point;
    INFO("quad " << i << " apex " << apex.x << " " << apex.y << " " << apex.z);
    CHECK(m.lowerings[i] == (apex.x > 0.5 ? 1 : 0));
    CHECK(apex.z == Approx(apex.x > 0.5 ? 0.0625 : 0.125));
  }
  check_ids(b, m, num);
  require_filled(b, m, 0.1 + 0.5 * 0.9);
}

TEST_CASE("hexmesh/residual_fill: hex quads on two faces meeting at a convex edge of the residual",
          "[hexmesh][residual_fill]") {
  // Bottom (-z) and left (-x) faces are hex quads: the apexes of the quads along their shared
  // edge meet in the plane x = z at h = 0.125 (the pyramids touch) and are lowered.
  ResidualBoundary b;
  add_box(b, {0, 0, 0}, {1, 1, 1}, {4, 4, 4}, {0, 4}, false, 1);
  REQUIRE(b.hex_quads.size() == 32);
  ResidualOptions opt;
  opt.size = 0.25;
  const auto r = fill_residual(b, opt, {2000, 1});
  INFO(r.error().message);
  REQUIRE(r.has_value());
  const ResidualMesh& m = r.value();
  int lowered = 0;
  for (std::size_t i = 0; i < m.lowerings.size(); ++i) {
    const Vec3 c = m.new_nodes[i].point;
    const bool at_edge = std::min(c.x, c.z) < 0.2 && std::max(c.x, c.z) < 0.25;
    INFO("quad " << i << " apex " << c.x << " " << c.y << " " << c.z);
    CHECK((m.lowerings[i] > 0) == at_edge);
    lowered += m.lowerings[i] > 0;
  }
  CHECK(lowered == 8);
  require_filled(b, m, 1);
}

TEST_CASE("hexmesh/residual_fill: a residual enclosed by hexes on all six sides", "[hexmesh][residual_fill]") {
  // 96 pyramids; along every edge of the cube two rows of them lean towards each other.
  ResidualBoundary b;
  add_box(b, {0, 0, 0}, {1, 1, 1}, {4, 4, 4}, {0, 1, 2, 3, 4, 5}, false, 1);
  REQUIRE(b.own_quads.empty());
  ResidualOptions opt;
  opt.size = 0.2;
  const auto r = fill_residual(b, opt, {500, 1});
  INFO(r.error().message);
  REQUIRE(r.has_value());
  const ResidualMesh& m = r.value();
  CHECK(m.pyramids.size() == 96);
  int lowered = 0;
  for (int l : m.lowerings) lowered += l > 0;
  CHECK(lowered == 96 - 6 * 4);  // all but the 2 x 2 in the middle of each face
  require_filled(b, m, 1);
}

TEST_CASE("hexmesh/residual_fill: a box with an internal void (two shells)", "[hexmesh][residual_fill]") {
  ResidualBoundary b;
  add_box(b, {0, 0, 0}, {2, 2, 2}, {4, 4, 4}, {4}, false, 1);
  add_box(b, {0.75, 0.75, 0.75}, {1.25, 1.25, 1.25}, {2, 2, 2}, {}, true, 10001);
  ResidualOptions opt;
  opt.size = 0.3;
  const ResidualNumbering num{50000, 1};
  const auto r = fill_residual(b, opt, num);
  INFO(r.error().message);
  REQUIRE(r.has_value());
  const ResidualMesh& m = r.value();
  double sj = 0, tv = 0;
  CHECK(total_volume(b, m, &sj, &tv) == Approx(8 - 0.125).margin(1e-9));
  CHECK(sj > 0);
  CHECK(tv > 0);
  const Points p(b, m);
  for (const Element& e : m.tets) {
    const auto q = p.of<4>(e);
    const Vec3 c = 0.25 * (q[0] + q[1] + q[2] + q[3]);
    const bool in_void = c.x > 0.75 && c.x < 1.25 && c.y > 0.75 && c.y < 1.25 && c.z > 0.75 && c.z < 1.25;
    CHECK_FALSE(in_void);
  }
  check_ids(b, m, num);
  const auto bad = conformity(b, m);
  for (const auto& s : bad) INFO(s);
  CHECK(bad.empty());
}

TEST_CASE("hexmesh/residual_fill: errors name the open edge, the quad, the orientation", "[hexmesh][residual_fill]") {
  ResidualOptions opt;
  opt.size = 0.25;
  SECTION("an own quad missing: not closed, the edge named") {
    ResidualBoundary b = unit_cube();
    const Quad gone = b.own_quads.back();
    b.own_quads.pop_back();
    const auto r = fill_residual(b, opt, {5000, 1});
    REQUIRE_FALSE(r.has_value());
    CHECK(r.error().code == "not_closed");
    REQUIRE(r.error().entities.size() == 1);
    bool on_gone = false;
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t a = std::min(gone[k], gone[(k + 1) % 4]), c = std::max(gone[k], gone[(k + 1) % 4]);
      on_gone = on_gone || r.error().entities[0] == std::to_string(a) + "-" + std::to_string(c);
    }
    CHECK(on_gone);
    CHECK(r.error().message.find(r.error().entities[0]) != std::string::npos);
  }
  SECTION("one quad flipped: not closed (an edge twice one way)") {
    ResidualBoundary b = unit_cube();
    std::reverse(b.own_quads[5].begin() + 1, b.own_quads[5].end());
    const auto r = fill_residual(b, opt, {5000, 1});
    REQUIRE_FALSE(r.has_value());
    CHECK(r.error().code == "not_closed");
    CHECK(r.error().message.find("same way") != std::string::npos);
  }
  SECTION("every face outward: orientation") {
    ResidualBoundary b = unit_cube();
    for (auto& q : b.hex_quads) std::reverse(q.begin() + 1, q.end());
    for (auto& q : b.own_quads) std::reverse(q.begin() + 1, q.end());
    const auto r = fill_residual(b, opt, {5000, 1});
    REQUIRE_FALSE(r.has_value());
    CHECK(r.error().code == "orientation");
  }
  SECTION("a slab 0.002 thick under quads 0.25 wide: no pyramid fits, the quad named") {
    ResidualBoundary b;
    add_box(b, {0, 0, 0}, {1, 1, 0.002}, {4, 4, 1}, {4}, false, 1);
    const auto r = fill_residual(b, opt, {5000, 1});
    REQUIRE_FALSE(r.has_value());
    CHECK(r.error().code == "pyramid");
    REQUIRE(r.error().entities.size() == 5);
    CHECK(r.error().entities[0] == "quad 0");
    CHECK(r.error().entities[1] == std::to_string(b.hex_quads[0][0]));
    CHECK(r.error().message.find("hex quad 0") != std::string::npos);
  }
  SECTION("two cubes crossing each other: the crossing triangles named") {
    ResidualBoundary b;
    add_box(b, {0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {}, false, 1);
    add_box(b, {0.5, 0.3, 0.4}, {1.5, 1.3, 1.4}, {2, 2, 2}, {}, false, 1001);
    const auto r = fill_residual(b, opt, {5000, 1});
    REQUIRE_FALSE(r.has_value());
    CHECK(r.error().code == "self_intersection");
    REQUIRE(r.error().entities.size() == 2);
    // One triangle of each cube (ids below 1000 and above).
    CHECK(std::stoul(r.error().entities[0]) < 1000);
    CHECK(std::stoul(r.error().entities[1]) > 1000);
  }
}

TEST_CASE("hexmesh/residual_fill: TetGen's failure is a Diagnostic, and TetGen prints nothing", "[hexmesh][residual_fill]") {
  // Two crossing triangles' worth of surface: two tetrahedra's surfaces interpenetrating.
  TetgenInput in;
  in.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 0.2}, {1.2, 0.2, 0.2}, {0.2, 1.2, 0.2}, {0.2, 0.2, 1.2}};
  in.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}, {4, 6, 5}, {4, 5, 7}, {5, 6, 7}, {4, 7, 6}};
  // Whatever TetGen prints would land in `seen` (fd 1 pointed there for the call).
  std::fflush(stdout);
  std::FILE* seen = std::tmpfile();
  REQUIRE(seen);
  const int saved = dup(1);
  dup2(fileno(seen), 1);
  const auto r = tetgen_tetrahedralize(in);
  std::fflush(stdout);
  dup2(saved, 1);
  close(saved);
  CHECK(std::ftell(seen) == 0);
  CHECK(lseek(fileno(seen), 0, SEEK_END) == 0);
  std::fclose(seen);
  REQUIRE_FALSE(r.has_value());

  CHECK(r.error().code == "tetgen");
  CHECK(r.error().message.find("TetGen failed on 8 points and 8 triangles") != std::string::npos);
  // One tet alone is fine: 4 points kept, 1 tet.
  in.points.resize(4);
  in.triangles.resize(4);
  in.max_volume = 0;
  const auto one = tetgen_tetrahedralize(in);
  REQUIRE(one.has_value());
  CHECK(one.value().points.size() == 4);
  CHECK(one.value().tets.size() == 1);
}

TEST_CASE("hexmesh/residual_fill: TetGen carves the region around a hole point", "[hexmesh][residual_fill]") {
  // Two cube surfaces, [0,2]^3 and [0.5,1.5]^3, as 12 triangles each.
  TetgenInput in;
  for (double s : {0.0, 0.5})
    for (int c = 0; c < 8; ++c)
      in.points.push_back({(c & 1 ? 2 - s : s), (c & 2 ? 2 - s : s), (c & 4 ? 2 - s : s)});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (std::uint32_t base : {0u, 8u})
    for (const auto& q : quads) {
      in.triangles.push_back({base + q[0], base + q[1], base + q[2]});
      in.triangles.push_back({base + q[0], base + q[2], base + q[3]});
    }
  auto volume = [](const TetgenOutput& out) {
    double v = 0;
    for (const auto& t : out.tets)
      v += std::abs(signed_volume(ElementType::Tet4, std::array<Vec3, 4>{out.points[t[0]], out.points[t[1]],
                                                                         out.points[t[2]], out.points[t[3]]}));
    return v;
  };
  const auto full = tetgen_tetrahedralize(in);
  REQUIRE(full.has_value());
  CHECK(volume(full.value()) == Approx(8).margin(1e-12));
  in.holes = {{1, 1, 1}};
  const auto carved = tetgen_tetrahedralize(in);
  REQUIRE(carved.has_value());
  CHECK(volume(carved.value()) == Approx(7).margin(1e-12));
  CHECK(carved.value().points.size() >= 16);
}

TEST_CASE("hexmesh/residual_fill: contract violations", "[hexmesh][residual_fill]") {
  ResidualBoundary b = unit_cube();
  ResidualOptions opt;
  opt.size = 0.25;
  CHECK_THROWS_AS(fill_residual(b, opt, {100, 1}), vtm::ContractError);  // first_node under a boundary id
  opt.size = 0;
  CHECK_THROWS_AS(fill_residual(b, opt, {5000, 1}), vtm::ContractError);
  opt.size = 0.25;
  b.own_quads[0][1] = 4;  // no such node
  CHECK_THROWS_AS(fill_residual(b, opt, {5000, 1}), vtm::ContractError);
}

TEST_CASE("hexmesh/residual_fill: two runs give the same mesh", "[hexmesh][residual_fill]") {
  ResidualBoundary b;
  add_box(b, {0, 0, 0}, {2, 2, 2}, {4, 4, 4}, {4, 0}, false, 1);
  add_box(b, {0.75, 0.75, 0.75}, {1.25, 1.25, 1.25}, {2, 2, 2}, {}, true, 10001);
  ResidualOptions opt;
  opt.size = 0.2;
  const auto a = fill_residual(b, opt, {50000, 1});
  const auto c = fill_residual(b, opt, {50000, 1});
  REQUIRE(a.has_value());
  REQUIRE(c.has_value());
  CHECK(a.value().tets.size() > 100);
  CHECK(a.value() == c.value());
}

TEST_CASE("hexmesh/residual_fill: throughput on the cube", "[.][residual_fill_bench]") {
  for (int n : {8, 16, 32}) {
    const ResidualBoundary b = unit_cube(n);
    ResidualOptions opt;
    opt.size = 1.0 / n;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = fill_residual(b, opt, {1000000, 1});
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    REQUIRE(r.has_value());
    const auto& m = r.value();
    Points p(b, m);
    std::vector<double> ratio;
    for (const Element& e : m.tets) ratio.push_back(tet_radius_ratio(p.of<4>(e)));
    std::cout << "cube n=" << n << " size=" << opt.size << ": " << m.pyramids.size() << " pyramids, " << m.tets.size()
              << " tets, " << m.new_nodes.size() << " new nodes in " << s << " s (" << m.tets.size() / s
              << " tets/s); radius ratio " << describe(summarize(ratio, 10, 0, 1)) << "\n";
  }
  // A thin-walled box: the void is 73 % of the outer volume.
  ResidualBoundary b;
  add_box(b, {0, 0, 0}, {2, 2, 2}, {16, 16, 16}, {4}, false, 1);
  add_box(b, {0.1, 0.1, 0.1}, {1.9, 1.9, 1.9}, {16, 16, 16}, {}, true, 100001);
  ResidualOptions opt;
  opt.size = 0.1;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = fill_residual(b, opt, {1000000, 1});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(r.has_value());
  std::cout << "hollow box 2^3, walls 0.1, size 0.1: " << r.value().tets.size() << " tets in " << s << " s\n";
  CHECK(total_volume(b, r.value()) == Approx(8 - 1.8 * 1.8 * 1.8).margin(1e-9));
}
