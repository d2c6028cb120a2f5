// SPDX-License-Identifier: AGPL-3.0-or-later
// Bosses and cuts of a random part (tests/support/shape_generator.h), and where they go:
// apart from everything, touching a feature, straddling a feature's side, or anywhere.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "tests/support/shape_layout.h"

namespace vtm::test::shapes {
namespace {

struct Placed {
  Region region;
  std::string relation;  // "apart", "touching", "overlapping" or ""
};

bool inside(const Layout& lay, const Region& r, double margin) {
  return r.u0 >= margin - 1e-9 && r.v0 >= margin - 1e-9 && r.u1 <= lay.L - margin + 1e-9 &&
         r.v1 <= lay.W - margin + 1e-9;
}

Region make(bool disk, double u0, double v0, double du, double dv) {
  return disk ? Region::circle(u0 + 0.5 * du, v0 + 0.5 * dv, 0.5 * du) : Region::rect(u0, v0, u0 + du, v0 + dv);
}

Region anywhere(const Layout& lay, Draw& d, bool disk, double du, double dv, double margin) {
  return make(disk, d.real(margin, lay.L - margin - du), d.real(margin, lay.W - margin - dv), du, dv);
}

// A footprint of size du x dv beside side k (0: u1, 1: u0, 2: v1, 3: v0) of f: against it
// (touching) or centred on it (overlapping). Against a disk it meets the disk's extreme point.
Region beside(Draw& d, const Region& f, int k, bool touching, bool disk, double du, double dv) {
  const bool along_u = k < 2;  // the side is a line u = const
  const double size_n = along_u ? du : dv, size_t = along_u ? dv : du;
  const double line = k == 0 ? f.u1 : k == 1 ? f.u0 : k == 2 ? f.v1 : f.v0;
  const double outward = (k == 0 || k == 2) ? 1.0 : -1.0;
  const double n0 = touching ? (outward > 0 ? line : line - size_n) : line - 0.5 * size_n;
  const double lo = along_u ? f.v0 : f.u0, hi = along_u ? f.v1 : f.u1;
  double t0 = 0;
  if (f.disk || disk) t0 = 0.5 * (lo + hi) - 0.5 * size_t;  // centred: tangent at the extreme point
  else t0 = d.real(lo - size_t + 1, hi - 1);                  // sharing at least 1 mm of the side
  return along_u ? make(disk, n0, t0, du, dv) : make(disk, t0, n0, du, dv);
}

Placed place(const Layout& lay, Draw& d, bool disk, double du, double dv, double margin) {
  const std::size_t mode = d.weighted({35, 20, 20, 25});
  if (mode == 0) {
    for (int k = 0; k < 40; ++k) {
      const Region r = anywhere(lay, d, disk, du, dv, std::max(margin, 3.0));
      if (std::all_of(lay.footprints.begin(), lay.footprints.end(), [&](const Region& f) { return gap(r, f) >= 3; }))
        return {r, "apart"};
    }
  } else if (mode < 3 && !lay.footprints.empty()) {
    for (int k = 0; k < 10; ++k) {
      const Region& f = lay.footprints[d.index(lay.footprints.size())];
      // A disc touching something meets it along a line: non-manifold. Discs straddle instead.
      const bool touching = mode == 1 && !disk && !f.disk;
      const Region r = beside(d, f, static_cast<int>(d.index(4)), touching, disk, du, dv);
      if (inside(lay, r, margin)) return {r, touching ? "touching" : "overlapping"};
    }
  }
  return {anywhere(lay, d, disk, du, dv, margin), ""};
}

// Whether the part stays one solid with `cut` added: the plate one piece, every added feature
// still standing on some of it, and the cut removing something.
bool keeps_part(const Layout& lay, const PlateMask& mask, const Region& cut, std::uint8_t reach, PlateMask& after) {
  if (mask.free_cells(cut, reach | kThrough) < 4) return false;
  after = mask;
  after.add(cut, reach);
  if (!after.plate_connected()) return false;
  return std::all_of(lay.contacts.begin(), lay.contacts.end(),
                     [&](const Contact& c) { return after.free_cells(c.contact, c.mask) >= 4; });
}

int facets(Draw& d) { return 16 + static_cast<int>(d.index(17)); }

struct CutDraw {
  Region region;           // on the plate
  std::string scad;
  std::uint8_t reach = kThrough;
  std::string relation;
  double w0 = 0, w1 = 0;   // the cutting tool's height span
};

CutDraw draw_notch(const Layout& lay, Draw& d) {
  const int edge = static_cast<int>(d.index(4));  // 0: v = 0, 1: v = W, 2: u = 0, 3: u = L
  const double E = edge < 2 ? lay.L : lay.W, other = edge < 2 ? lay.W : lay.L;
  const double wn = d.real(4, E / 4), dn = d.real(3, other / 4), a = d.real(0, E - wn);
  const double T = lay.T;
  switch (edge) {
    case 0: return {Region::rect(a, 0, a + wn, dn), cube_at(a, -1, -1, a + wn, dn, T + 1), kThrough, ""};
    case 1: return {Region::rect(a, lay.W - dn, a + wn, lay.W), cube_at(a, lay.W - dn, -1, a + wn, lay.W + 1, T + 1), kThrough, ""};
    case 2: return {Region::rect(0, a, dn, a + wn), cube_at(-1, a, -1, dn, a + wn, T + 1), kThrough, ""};
    default: return {Region::rect(lay.L - dn, a, lay.L, a + wn), cube_at(lay.L - dn, a, -1, lay.L + 1, a + wn, T + 1), kThrough, ""};
  }
}

CutDraw draw_cut(const Layout& lay, Draw& d, const std::string& kind) {
  const double T = lay.T;
  if (kind == "notch") {
    CutDraw c = draw_notch(lay, d);
    c.w0 = -1, c.w1 = T + 1;
    return c;
  }
  if (kind == "round_hole") {
    const double r = d.real(1.5, std::min(12.0, std::min(lay.L, lay.W) / 6));
    const int fn = facets(d);
    const Placed p = place(lay, d, true, 2 * r, 2 * r, 1);
    return {p.region, cylinder_at(p.region.cu(), p.region.cv(), -1, r, T + 2, fn), kThrough, p.relation, -1, T + 1};
  }
  double du = 0, dv = 0, margin = 1.5;
  if (kind == "rect_hole") du = d.real(4, std::min(30.0, lay.L / 4)), dv = d.real(4, std::min(30.0, lay.W / 4)), margin = 1;
  else if (kind == "through_pocket") du = d.real(10, lay.L / 3), dv = d.real(10, lay.W / 3);
  else du = d.real(6, lay.L / 3), dv = d.real(6, lay.W / 3);
  const double depth = d.real(0.3 * T, 0.45 * T);
  const Placed p = place(lay, d, false, du, dv, margin);
  const Region& r = p.region;
  if (kind == "top_pocket")
    return {r, cube_at(r.u0, r.v0, T - depth, r.u1, r.v1, T + 1), kTop, p.relation, T - depth, T + 1};
  if (kind == "bottom_pocket") return {r, cube_at(r.u0, r.v0, -1, r.u1, r.v1, depth), kBottom, p.relation, -1, depth};
  return {r, cube_at(r.u0, r.v0, -1, r.u1, r.v1, T + 1), kThrough, p.relation, -1, T + 1};
}

}  // namespace

void add_cut(Layout& lay, Draw& d, PlateMask& mask, const std::string& kind) {
  for (int attempt = 0; attempt < 5; ++attempt) {
    const CutDraw c = draw_cut(lay, d, kind);
    const bool plate_only = d.chance(30);
    const Region& r = c.region;
    const Solid tool{true, r.disk, r.u0, r.v0, c.w0, r.u1, r.v1, c.w1};
    PlateMask after = mask;
    if (!lay.fits(tool) || !keeps_part(lay, mask, c.region, c.reach, after)) continue;
    mask = after;
    lay.solids.push_back(tool);
    (plate_only ? lay.part.plate_cuts : lay.part.cuts).push_back({kind, c.scad});
    lay.part.tags.insert(kind);
    if (!c.relation.empty()) lay.part.tags.insert(c.relation);
    lay.footprints.push_back(c.region);
    return;
  }
}

void add_boss(Layout& lay, Draw& d, PlateMask& mask) {
  const double T = lay.T;
  const double r = d.real(3, std::min(12.0, std::min(lay.L, lay.W) / 5)), h = d.real(3, 20);
  const int fn = facets(d);
  const bool top = d.chance(75), bored = r >= 3.5 && d.chance(45);
  const Placed p = place(lay, d, true, 2 * r, 2 * r, 1);
  const double cu = p.region.cu(), cv = p.region.cv();
  const auto contact = static_cast<std::uint8_t>(kThrough | (top ? kTop : kBottom));
  const Region& c = p.region;
  const Solid boss{false, true, c.u0, c.v0, top ? T : -h, c.u1, c.v1, top ? T + h : 0};
  if (mask.free_cells(p.region, contact) < 4 || !lay.fits(boss)) return;
  std::optional<PartFeature> hole;
  PlateMask after = mask;
  if (bored) {
    const double rh = d.real(1, r - 1.5);
    const int fnh = d.chance(50) ? fn : facets(d);
    const Region hr = Region::circle(cu, cv, rh);
    const bool clear = std::all_of(lay.contacts.begin(), lay.contacts.end(),
                                   [&](const Contact& c) { return gap(hr, c.contact) > 0.5; });
    const Solid tool{true, true, hr.u0, hr.v0, top ? -1 : -h - 1, hr.u1, hr.v1, top ? T + h + 1 : T + 1};
    if (clear && lay.fits(tool) && keeps_part(lay, mask, hr, kThrough, after)) {
      hole = PartFeature{"boss_hole", cylinder_at(cu, cv, top ? -1 : -h - 1, rh, T + h + 2, fnh)};
      lay.solids.push_back(tool);
    }
  }
  lay.part.added.push_back({"boss", cylinder_at(cu, cv, top ? T : -h, r, h, fn)});
  lay.solids.push_back(boss);
  lay.part.tags.insert(hole ? "bored_boss" : "boss");
  if (!p.relation.empty()) lay.part.tags.insert(p.relation);
  if (hole) lay.part.cuts.push_back(*hole), mask = after;
  lay.footprints.push_back(p.region);
  lay.contacts.push_back({p.region, contact});
}

}  // namespace vtm::test::shapes
