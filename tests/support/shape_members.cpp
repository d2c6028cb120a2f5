// SPDX-License-Identifier: AGPL-3.0-or-later
// Walls, ribs, stiffeners and gussets of a random part (tests/support/shape_generator.h).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "tests/support/shape_layout.h"

namespace vtm::test::shapes {
namespace {

constexpr double kEps = 1e-6;

double along_extent(const Layout& lay, int axis) { return axis == 0 ? lay.L : lay.W; }
double across_extent(const Layout& lay, int axis) { return axis == 0 ? lay.W : lay.L; }

// Sets the box of m from its frame: [s0, s1] along, [p0, p1] across, [w0, w1] up.
void set_box(Member& m, double s0, double s1, double p0, double p1, double w0, double w1) {
  if (m.axis == 0) m.u0 = s0, m.u1 = s1, m.v0 = p0, m.v1 = p1;
  else m.u0 = p0, m.u1 = p1, m.v0 = s0, m.v1 = s1;
  m.w0 = w0, m.w1 = w1;
}

Region footprint(const Member& m) { return Region::rect(m.u0, m.v0, m.u1, m.v1); }
Solid solid(const Member& m) { return {false, false, m.u0, m.v0, m.w0, m.u1, m.v1, m.w1}; }

// Whether two members share height outside the plate (above it or below it).
bool share_height(const Layout& lay, double a0, double a1, double b0, double b1) {
  const double lo = std::max(a0, b0), hi = std::min(a1, b1);
  return hi > lo + kEps && (hi > lay.T + kEps || lo < -kEps);
}

// One end of a member along its axis: at a perpendicular member (butting against its face,
// in its middle, or flush with its far face), at the plate's edge, or anywhere.
double draw_end(const Layout& lay, Draw& d, const Member& m, bool start) {
  std::vector<const Member*> across;
  for (const Member& q : lay.members)
    if (q.axis != m.axis && share_height(lay, m.w0, m.w1, q.w0, q.w1)) across.push_back(&q);
  const double La = along_extent(lay, m.axis);
  const std::size_t how = d.weighted({across.empty() ? 0 : 50, 25, 25});
  if (how == 0) {
    const Member& q = *across[d.index(across.size())];
    const double near = start ? q.across1() : q.across0(), far = start ? q.across0() : q.across1();
    const std::size_t where = d.index(3);
    return where == 0 ? near : where == 1 ? 0.5 * (near + far) : far;
  }
  if (how == 1) return start ? 0.0 : La;
  return start ? d.real(0, 0.6 * La) : d.real(0.4 * La, La);
}

// The across position, the height span and the edge flags of a new member.
void draw_station(const Layout& lay, Draw& d, Member& m, double t, double h, double& p, double& w0, double& w1) {
  const double Wa = across_extent(lay, m.axis);
  w0 = lay.T, w1 = lay.T + h;
  const std::size_t where = m.wall ? d.weighted({45, 10, 45}) : d.weighted({10, 0, 90});
  if (where == 0) {  // flush with a side face of the plate
    m.at_edge = true;
    p = d.chance(50) ? 0 : Wa - t;
    const std::size_t base = m.wall ? d.weighted({40, 40, 20}) : 0;
    if (base == 1) w0 = 0;
    if (base == 2) w0 = -d.real(3, 30);
  } else if (where == 1) {  // outside the plate, against a side face
    m.at_edge = m.outside = true;
    p = d.chance(50) ? -t : Wa;
    w0 = d.chance(60) ? 0 : -d.real(3, 30);
  } else {
    const bool apart = d.chance(30);
    p = d.real(0, Wa - t);
    for (int k = 0; apart && k < 20; ++k) {
      const bool clear = std::all_of(lay.members.begin(), lay.members.end(), [&](const Member& q) {
        return q.axis != m.axis || std::max(q.across0() - (p + t), p - q.across1()) >= 3;
      });
      if (clear) break;
      p = d.real(0, Wa - t);
    }
    if (d.chance(15)) w1 = 0, w0 = -h;  // hanging below the plate
    else if (d.chance(15)) w0 = lay.T - d.real(0.01, std::min(0.5, lay.T / 2));  // sunk into it
  }
}

Member draw_member(const Layout& lay, Draw& d, bool wall) {
  Member m;
  m.wall = wall;
  m.axis = static_cast<int>(d.index(2));
  if (!lay.members.empty() && d.chance(60)) m.axis = 1 - lay.members[d.index(lay.members.size())].axis;  // junctions
  const double La = along_extent(lay, m.axis), Wa = across_extent(lay, m.axis);
  const double t = d.real(2, std::min(8.0, Wa / 4));
  const double h = wall ? d.real(15, 80) : d.real(4, 25);
  double p = 0, w0 = 0, w1 = 0;
  draw_station(lay, d, m, t, h, p, w0, w1);
  m.w0 = w0, m.w1 = w1;
  double s0 = 0, s1 = La;
  if (d.chance(50)) {
    for (int k = 0; k < 5; ++k) {
      s0 = draw_end(lay, d, m, true), s1 = draw_end(lay, d, m, false);
      if (s1 - s0 >= 8) break;
      s0 = 0, s1 = La;
    }
  }
  // Outside the plate, an end at a corner goes on past it: two such walls at a corner then
  // overlap instead of meeting along a line.
  if (m.outside && s0 <= kEps) s0 = -t;
  if (m.outside && s1 >= La - kEps) s1 = La + t;
  set_box(m, s0, s1, p, p + t, w0, w1);
  return m;
}

bool contains(const Member& a, const Member& b) {
  return a.u0 <= b.u0 + kEps && a.v0 <= b.v0 + kEps && a.w0 <= b.w0 + kEps && a.u1 >= b.u1 - kEps &&
         a.v1 >= b.v1 - kEps && a.w1 >= b.w1 - kEps;
}

// The plate cells that hold a member: its footprint, or for one outside the plate the strip of
// the plate along the side face it stands against.
Contact contact_of(const Layout& lay, const Member& m) {
  Region r = footprint(m);
  if (m.outside) {
    const double Wa = across_extent(lay, m.axis);
    const double q0 = m.across1() <= kEps ? 0.0 : Wa - 1, q1 = q0 + 1;
    r = m.axis == 0 ? Region::rect(m.u0, q0, m.u1, q1) : Region::rect(q0, m.v0, q1, m.v1);
  }
  std::uint8_t mask = kThrough;
  if (!m.outside && m.w0 > kEps) mask |= kTop;
  if (!m.outside && m.w1 < lay.T - kEps) mask |= kBottom;
  return {r, mask};
}

// A face of a top wall with plate beside it: the wall, +1 or -1 (the side), the room there.
struct WallSide {
  const Member* wall = nullptr;
  int side = 0;
  double room = 0;
};

std::vector<WallSide> wall_sides(const Layout& lay, double min_height) {
  std::vector<WallSide> out;
  for (const Member& m : lay.members) {
    if (!m.wall || m.w1 < lay.T + min_height || m.w0 > lay.T + kEps) continue;
    const double Wa = across_extent(lay, m.axis);
    if (m.across1() < Wa - 6) out.push_back({&m, +1, Wa - std::max(0.0, m.across1())});
    if (m.across0() > 6) out.push_back({&m, -1, std::min(Wa, m.across0())});
  }
  return out;
}

// The along range of a wall that lies over the plate.
std::pair<double, double> on_plate(const Layout& lay, const Member& m) {
  return {std::max(0.0, m.along0()), std::min(along_extent(lay, m.axis), m.along1())};
}

std::string polygon_text(const std::vector<std::pair<double, double>>& pts) {
  std::string s;
  for (const auto& [x, y] : pts) s += fmt::format("{}[{}, {}]", s.empty() ? "" : ", ", num(x), num(y));
  return "polygon([" + s + "]);";
}

void add_feature(Layout& lay, const std::string& kind, const std::string& scad, const Region& fp, std::uint8_t mask) {
  lay.part.added.push_back({kind, scad});
  lay.part.tags.insert(kind);
  lay.footprints.push_back(fp);
  lay.contacts.push_back({fp, mask});
}

}  // namespace

void add_member(Layout& lay, Draw& d, bool wall) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    const Member m = draw_member(lay, d, wall);
    const bool redundant = std::any_of(lay.members.begin(), lay.members.end(),
                                       [&](const Member& q) { return contains(q, m) || contains(m, q); });
    if (redundant || !lay.fits(solid(m))) continue;
    lay.members.push_back(m);
    lay.solids.push_back(solid(m));
    lay.part.added.push_back({wall ? "wall" : "rib", cube_at(m.u0, m.v0, m.w0, m.u1, m.v1, m.w1)});
    lay.part.tags.insert(wall ? "wall" : "rib");
    lay.footprints.push_back(footprint(m));
    lay.contacts.push_back(contact_of(lay, m));
    return;
  }
}

void add_stiffener(Layout& lay, Draw& d) {
  const auto sides = wall_sides(lay, 10);
  if (sides.empty()) return;
  const WallSide& ws = sides[d.index(sides.size())];
  const Member& m = *ws.wall;
  const auto [a0, a1] = on_plate(lay, m);
  const double ts = d.real(2, std::min(6.0, a1 - a0));
  const double depth = d.real(3, std::min(20.0, ws.room - 1));
  const double hs = d.real(5, m.w1 - lay.T);
  const double s = d.real(a0, a1 - ts);
  const double p0 = ws.side > 0 ? m.across1() : m.across0() - depth;
  Member st;
  st.axis = m.axis;
  set_box(st, s, s + ts, p0, p0 + depth, lay.T, lay.T + hs);
  if (!lay.fits(solid(st))) return;
  lay.solids.push_back(solid(st));
  add_feature(lay, "stiffener", cube_at(st.u0, st.v0, st.w0, st.u1, st.v1, st.w1), footprint(st), kThrough | kTop);
}

void add_gusset(Layout& lay, Draw& d) {
  const auto sides = wall_sides(lay, 8);
  if (sides.empty()) return;
  const WallSide& ws = sides[d.index(sides.size())];
  const Member& m = *ws.wall;
  const auto [a0, a1] = on_plate(lay, m);
  const double a = d.real(5, std::min(40.0, ws.room - 1)), b = d.real(5, std::min(40.0, m.w1 - lay.T));
  const double tg = d.real(2, std::min(8.0, a1 - a0)), s = d.real(a0, a1 - tg);
  // The profile in (away from the wall, up from the plate), counter-clockwise; padded into the
  // wall and the plate (no coincident faces) or exact (the union merges coplanar faces).
  const double e = 0.5 * std::min(m.across1() - m.across0(), lay.T);
  std::vector<std::pair<double, double>> pts = {{0, 0}, {a, 0}, {0, b}};
  if (d.chance(50)) pts = {{-e, -e}, {a, -e}, {a, 0}, {0, b}, {-e, b}};
  if (ws.side < 0) {
    for (auto& pt : pts) pt.first = -pt.first;
    std::reverse(pts.begin(), pts.end());
  }
  const double face = ws.side > 0 ? m.across1() : m.across0();
  // rotate([90, 0, 90]) takes (x, y, z) to (z, x, y): extrusion along u, profile in (v, w);
  // rotate([90, 0, 0]) takes (x, y, z) to (x, -z, y): extrusion along -v, profile in (u, w).
  const std::string body = fmt::format("linear_extrude(height = {}) {}", num(tg), polygon_text(pts));
  const std::string scad =
      m.axis == 0 ? fmt::format("translate([{}, {}, {}]) rotate([90, 0, 90]) {}", num(s), num(face), num(lay.T), body)
                  : fmt::format("translate([{}, {}, {}]) rotate([90, 0, 0]) {}", num(face), num(s + tg), num(lay.T), body);
  const double p0 = ws.side > 0 ? face : face - a;
  const Region fp = m.axis == 0 ? Region::rect(s, p0, s + tg, p0 + a) : Region::rect(p0, s, p0 + a, s + tg);
  const Solid box{false, false, fp.u0, fp.v0, lay.T, fp.u1, fp.v1, lay.T + b};
  if (!lay.fits(box)) return;
  lay.solids.push_back(box);
  add_feature(lay, "gusset", scad, fp, kThrough | kTop);
}

void tag_junctions(Layout& lay) {
  auto& tags = lay.part.tags;
  for (std::size_t i = 0; i < lay.members.size(); ++i) {
    for (std::size_t j = i + 1; j < lay.members.size(); ++j) {
      const Member &a = lay.members[i], &b = lay.members[j];
      if (!share_height(lay, a.w0, a.w1, b.w0, b.w1) || gap(footprint(a), footprint(b)) > kEps) continue;
      if (a.axis == b.axis) {
        if (gap(footprint(a), footprint(b)) < -kEps) tags.insert("parallel_overlap");
        continue;
      }
      const auto crosses = [](const Member& x, const Member& y) {
        return x.along0() < y.across0() - kEps && x.along1() > y.across1() + kEps;
      };
      const bool ac = crosses(a, b), bc = crosses(b, a);
      if (ac && bc) tags.insert("x_junction");
      else if (!ac && !bc) tags.insert("l_junction");
      else {
        const Member& bar = ac ? a : b;
        const Member& stem = ac ? b : a;
        tags.insert(!stem.wall && bar.wall && bar.at_edge ? "rib_into_end_wall" : "t_junction");
      }
    }
  }
}

}  // namespace vtm::test::shapes
