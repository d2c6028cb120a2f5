// SPDX-License-Identifier: AGPL-3.0-or-later
// The thin-sheet and prism reasoners on gussets: a triangular prism standing in the corner
// between a plate and a wall, which the pair of its two caps must cut out of what the sheets
// leave (random parts of issue 8, tests/support/shape_generator.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "kernel/build_model.h"
#include "reasoners/decompose.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/sweepable.h"
#include "tests/support/vt_fixtures.h"
#include "vt/translator.h"

using namespace vtm;
using namespace vtm::reasoners;

namespace {

/// The default sequence alone (no fallback), the topology checked after every operator.
Decomposition default_sequence(const kernel::Model& m, vt::AnalysisTopology& t) {
  t.set_checking(true);
  DecomposeOptions alone;
  alone.fallbacks.clear();
  const Decomposition d = decompose(m, t, alone);
  for (const auto& n : d.notes) UNSCOPED_INFO(n);
  test::require_valid(t);
  return d;
}

/// The design name of an analysis face ("" for a parasite face).
std::string design_name(const kernel::Model& m, const vt::AnalysisTopology& t, vt::AFaceId f) {
  const vt::Host h = t.design_host(2, f.value());
  return h.design && h.dim == 2 ? m.face(kernel::FaceId(h.id)).name : "";
}

/// Whether a one-to-one sweep runs from one of the gusset's caps to the other.
bool gusset_swept_between_caps(const kernel::Model& m, const vt::AnalysisTopology& t, const Decomposition& d) {
  for (const SweepPlan& s : d.sweeps) {
    const std::string a = design_name(m, t, s.source), b = design_name(m, t, s.target);
    if (a.find("linear_extrude") != std::string::npos && b.find("linear_extrude") != std::string::npos &&
        walls_contain(t, s))
      return true;
  }
  return false;
}

}  // namespace

TEST_CASE("reasoners/thin_sheet: a gusset left with the piece of wall behind it is cut from its caps' pair",
          "[reasoners][unit]") {
  // Random part 101000436 reduced to plate, wall and gusset. The wall's sheet is cut round the
  // gusset's foot, so the wall behind the foot stays with the gusset: a prism across the
  // gusset's thickness whose sides are a cap and a wall piece each. The caps' pair cuts along
  // the wall's inner face; every edge of that cut is already there, three of them on the
  // claimed wall sheet's face and one an orphan edge of an earlier cut that faces now bound.
  // The claimed sheet was taken for the cell holding the cut, which it does not separate:
  // the cell stayed residual ("the cutting sheets do not separate the overlap from its cell").
  const kernel::Model m = kernel::build_model(
      "multmatrix([[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]) { union() {"
      " cube(size = [41.12, 64.8, 6.81], center = false);"
      " multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 6.81], [0, 0, 0, 1]]) { cube(size = [4.39, 38.56, 18.65], center = false); }"
      " multmatrix([[1, 0, 0, 4.39], [0, 1, 0, 35.77], [0, 0, 1, 6.81], [0, 0, 0, 1]]) {"
      " multmatrix([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]]) {"
      " linear_extrude(height = 4.36, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {"
      " polygon(points = [[0, 0], [22.51, 0], [0, 11.81]], paths = undef, convexity = 1); } } } } }",
      "gusset.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = default_sequence(m, t);
  CHECK(d.residual.empty());
  CHECK(gusset_swept_between_caps(m, t, d));
}

TEST_CASE("reasoners/thin_sheet: a plate's corners far from a gusset do not hold up its caps' pair",
          "[reasoners][unit]") {
  // Random part 101001295 without its second pocket: the gusset stands on the plate's top
  // face, which has a corner of the first pocket at a depth between the gusset's caps, 40 mm
  // away. That corner was taken for a side face reaching into the slab, and the gusset (with
  // the plate under it) stayed residual. The boss's cell beside the rib stays residual for
  // reasons of its own; the gusset must not.
  const kernel::Model m = kernel::build_model(
      "multmatrix([[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]) { difference() { union() {"
      " difference() { cube(size = [171.45, 73.18, 6.49], center = false);"
      " multmatrix([[1, 0, 0, 83.56], [0, 1, 0, 4.02], [0, 0, 1, 4.39], [0, 0, 0, 1]]) { cube(size = [45.49, 17.01, 3.1], center = false); } }"
      " multmatrix([[1, 0, 0, 44.09], [0, 1, 0, 65.63], [0, 0, 1, 6.49], [0, 0, 0, 1]]) { cube(size = [108.92, 7.55, 16.51], center = false); }"
      " multmatrix([[1, 0, 0, 27.99], [0, 1, 0, 0], [0, 0, 1, 6.49], [0, 0, 0, 1]]) { cube(size = [5.56, 73.18, 11.28], center = false); }"
      " multmatrix([[1, 0, 0, 128.86], [0, 1, 0, 65.63], [0, 0, 1, 6.49], [0, 0, 0, 1]]) {"
      " multmatrix([[0, 0, 1, 0], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1]]) {"
      " linear_extrude(height = 7.46, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {"
      " polygon(points = [[3.25, 7.17], [0, 7.17], [-19.9, 0], [-19.9, -3.25], [3.25, -3.25]], paths = undef, convexity = 1); } } }"
      " multmatrix([[1, 0, 0, 27.99], [0, 1, 0, 36.59], [0, 0, 1, 6.49], [0, 0, 0, 1]]) {"
      " cylinder($fn = 31, $fa = 12, $fs = 2, h = 8.29, r1 = 11.15, r2 = 11.15, center = false); } } } }",
      "gusset_pocket.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = default_sequence(m, t);
  for (vt::ABodyId c : d.residual)
    for (const vt::AOrientedFace& of : t.body(c).faces) {
      INFO("residual cell " << c.value() << " face " << of.face.value());
      CHECK(design_name(m, t, of.face).find("linear_extrude") == std::string::npos);
    }
  CHECK(gusset_swept_between_caps(m, t, d));
}

TEST_CASE("reasoners/thin_sheet: no cut is laid over a face of its own cell beside a gusset", "[reasoners][unit]") {
  // Random part 101000578 without its boss and holes: a gusset against a wall's outer face,
  // with a stiffener on the same face further along. A prism pair across the wall (its top
  // and the plate's top) reached the gusset's cap, and its cut along the wall's outer plane
  // ran on over the wall's own outer face above the gusset: the cells left had no volume
  // between the face and the cut, and the gusset stayed residual with them. That face of the
  // cell, on the cut's surface and reaching into the slab over the cut segment, now holds
  // the pair up as a neighbour reaching into the slab does.
  const kernel::Model m = kernel::build_model(
      "multmatrix([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]]) { union() {"
      " cube(size = [134.14, 55.9, 7.97], center = false);"
      " multmatrix([[1, 0, 0, 0], [0, 1, 0, 40.82], [0, 0, 1, 7.97], [0, 0, 0, 1]]) { cube(size = [134.14, 5.76, 20.2], center = false); }"
      " multmatrix([[1, 0, 0, 95.79], [0, 1, 0, 46.58], [0, 0, 1, 7.97], [0, 0, 0, 1]]) { cube(size = [3.04, 6.42, 11.98], center = false); }"
      " multmatrix([[1, 0, 0, 37], [0, 1, 0, 46.58], [0, 0, 1, 7.97], [0, 0, 0, 1]]) {"
      " multmatrix([[0, 0, 1, 0], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, 1]]) {"
      " linear_extrude(height = 7.35, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {"
      " polygon(points = [[0, 0], [5.22, 0], [0, 14.64]], paths = undef, convexity = 1); } } } } }",
      "gusset_stiffener.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = default_sequence(m, t);
  CHECK(d.residual.empty());
  CHECK(gusset_swept_between_caps(m, t, d));
  for (vt::ABodyId c : t.bodies())  // the cell's extent along each axis: no cell is flat
    for (const kernel::Vec3 axis : {kernel::Vec3{1, 0, 0}, kernel::Vec3{0, 1, 0}, kernel::Vec3{0, 0, 1}}) {
      double lo = 1e300, hi = -1e300;
      for (const vt::AOrientedFace& of : t.body(c).faces) {
        const auto [a, b] = extent_along(t, of.face, axis);
        lo = std::min(lo, a), hi = std::max(hi, b);
      }
      INFO("cell " << c.value());
      CHECK(hi - lo > 1e-3);
    }
}
