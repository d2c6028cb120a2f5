// SPDX-License-Identifier: AGPL-3.0-or-later
/// The pieces random_part (tests/support/shape_generator.h) builds a part from: random draws,
/// footprints on the plate, the raster that proves a part connected, and the layout of the
/// features placed so far. All coordinates are in the plate's frame (u, v, w).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tests/support/shape_generator.h"

namespace vtm::test::shapes {

/// Random draws of multiples of 0.01 and of choices, from std::mt19937_64 by our own mapping.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  /// A multiple of 0.01 in [lo, hi], uniform; lo rounded up when hi < lo.
  double real(double lo, double hi);
  /// Uniform in [0, n). Pre: n >= 1.
  std::uint64_t index(std::uint64_t n);
  bool chance(int percent) { return index(100) < static_cast<std::uint64_t>(percent); }
  /// An index drawn with the given weights. Pre: some weight > 0.
  std::size_t weighted(const std::vector<int>& weights);

 private:
  std::mt19937_64 rng_;
};

/// A footprint on the plate: a rectangle [u0, u1] x [v0, v1] or a disk (its bounding box).
struct Region {
  bool disk = false;
  double u0 = 0, v0 = 0, u1 = 0, v1 = 0;

  static Region rect(double u0, double v0, double u1, double v1) { return {false, u0, v0, u1, v1}; }
  static Region circle(double cu, double cv, double r) { return {true, cu - r, cv - r, cu + r, cv + r}; }
  double cu() const { return 0.5 * (u0 + u1); }
  double cv() const { return 0.5 * (v0 + v1); }
  double r() const { return 0.5 * (u1 - u0); }
  bool contains(double u, double v) const;
};

/// A lower bound of the distance between two footprints (<= 0 when they overlap or touch).
double gap(const Region& a, const Region& b);

/// What a cut opens on the plate (bits of a PlateMask cell).
enum Reach : std::uint8_t { kThrough = 1, kTop = 2, kBottom = 4 };

/// The plate sampled at cell centres (cells of about 0.5 mm), each cell holding the Reach bits
/// of the cuts covering it.
class PlateMask {
 public:
  PlateMask(double length, double width);
  void add(const Region& r, std::uint8_t reach);
  /// Cells of r none of whose bits in `mask` are set.
  int free_cells(const Region& r, std::uint8_t mask) const;
  /// Whether the cells not cut through form one 4-connected piece (and there is one).
  bool plate_connected() const;

 private:
  template <class F> void for_cells(const Region& r, F&& f) const;
  double length_, width_, h_;
  int nu_, nv_;
  std::vector<std::uint8_t> cells_;
};

/// A wall or rib: a box, running along u (axis 0) or v (axis 1).
struct Member {
  int axis = 0;
  double u0 = 0, v0 = 0, w0 = 0, u1 = 0, v1 = 0, w1 = 0;
  bool wall = false;
  bool at_edge = false;   // flush with the plate's side face (or outside against it)
  bool outside = false;   // outside the plate, against its side face
  double along0() const { return axis == 0 ? u0 : v0; }
  double along1() const { return axis == 0 ? u1 : v1; }
  double across0() const { return axis == 0 ? v0 : u0; }
  double across1() const { return axis == 0 ? v1 : u1; }
};

/// An added feature's contact with the plate: it stays attached while some cells of
/// `contact` are not cut by any cut in `mask`.
struct Contact {
  Region contact;
  std::uint8_t mask = kThrough;
};

/// A solid of the part as a box (a cylinder or prism by its bounding box), to refuse contacts
/// along a line or at a point, which make the result non-manifold.
struct Solid {
  bool cut = false;
  bool disk = false;  // a cylinder along w: (u0, v0, u1, v1) is its bounding square
  double u0 = 0, v0 = 0, w0 = 0, u1 = 0, v1 = 0, w1 = 0;
};

/// Whether a and b (both added or both cut) touch only along a line or at a point (within
/// 0.005, half the grid of the numbers).
bool meet_badly(const Solid& a, const Solid& b);

/// The part being built.
struct Layout {
  double L = 0, W = 0, T = 0;
  std::vector<Solid> solids;        // the plate, every added feature and every cut
  /// Whether s can join the part without a line or point contact with a solid of its kind.
  bool fits(const Solid& s) const;
  std::vector<Member> members;
  std::vector<Region> footprints;   // of everything placed (for apart / touch / overlap)
  std::vector<Contact> contacts;    // of every added feature
  RandomPart part;
};

/// Four-digit-free OpenSCAD numbers: "{:.2f}", never "-0.00".
std::string num(double x);
/// "translate([u0, v0, w0]) cube([du, dv, dw]);"
std::string cube_at(double u0, double v0, double w0, double u1, double v1, double w1);
/// "translate([cu, cv, w0]) cylinder(r = r, h = h, $fn = fn);"
std::string cylinder_at(double cu, double cv, double w0, double r, double h, int fn);

/// Members: walls and ribs (shape_members.cpp).
void add_member(Layout& lay, Draw& d, bool wall);
void add_stiffener(Layout& lay, Draw& d);
void add_gusset(Layout& lay, Draw& d);
/// Junction and overlap tags of every pair of members.
void tag_junctions(Layout& lay);

/// Bosses and cuts (shape_cuts.cpp). A cut is kept only if the part stays connected.
void add_boss(Layout& lay, Draw& d, PlateMask& mask);
void add_cut(Layout& lay, Draw& d, PlateMask& mask, const std::string& kind);

}  // namespace vtm::test::shapes
