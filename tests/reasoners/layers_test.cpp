// SPDX-License-Identifier: AGPL-3.0-or-later
// The layers reasoner on parts the thin sheets leave residual: a blind pocket that a through
// hole crosses, cut at the pocket's floor and then into columns (reasoners/layers.h).
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "kernel/build_model.h"
#include "reasoners/decompose.h"
#include "reasoners/layers.h"
#include "reasoners/sweepable.h"
#include "tests/support/vt_fixtures.h"
#include "vt/translator.h"

using namespace vtm;
using namespace vtm::reasoners;

namespace {

// A plate with a pocket from below that a round hole cuts into (random part 12000277, turned
// to lie along z).
constexpr const char* kPocketHoleCsg =
    "difference() { cube(size = [97.15, 99.61, 5.26]);"
    " multmatrix([[1, 0, 0, 20.51], [0, 1, 0, 70.07], [0, 0, 1, -1], [0, 0, 0, 1]]) { cylinder($fn = 17, h = 7.26, r1 = 11.55, r2 = 11.55, center = false); }"
    " multmatrix([[1, 0, 0, 12.92], [0, 1, 0, 52.24], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [15.19, 12.56, 2.84]); } }";

/// A part (CSG text) through the layers reasoner alone, with the topology's checking on.
struct Layered {
  kernel::Model model;
  vt::AnalysisTopology t;
  Decomposition d;
};

Layered layered(const char* csg) {
  Layered r{kernel::build_model(csg, "p.csg").model, {}, {}};
  r.t = vt::AnalysisTopology::from_design(r.model);
  r.t.set_checking(true);
  run_layers(r.model, r.t, r.d);
  for (const auto& n : r.d.notes) UNSCOPED_INFO(n);
  test::require_valid(r.t);
  return r;
}

/// The volume of the cells' prisms (source area times length), each plan's walls checked.
double swept_volume(const Layered& r) {
  const vt::Translator tr(r.model, r.t);
  double volume = 0;
  for (const SweepPlan& s : r.d.sweeps) {
    CHECK(walls_contain(r.t, s));
    CHECK(tr.face_area(s.source) == Approx(tr.face_area(s.target)).epsilon(1e-9));
    volume += tr.face_area(s.source) * s.length;
  }
  return volume;
}

}  // namespace

TEST_CASE("reasoners/layers: a plate with a hole and a cone is layered along its normal only where every face allows", "[reasoners][unit]") {
  const kernel::Model plate = kernel::build_model(kPocketHoleCsg, "p.csg").model;
  const vt::AnalysisTopology t = vt::AnalysisTopology::from_design(plate);
  const auto d = layer_direction(t, vt::Translator(plate, t), t.bodies().front());
  REQUIRE(d);
  CHECK(d->z == Approx(1));
  // A countersink's cone contains no direction: not layered.
  const kernel::Model cone = kernel::build_model(
      "difference() { cube(size = [20, 20, 4]); multmatrix([[1, 0, 0, 10], [0, 1, 0, 10], [0, 0, 1, -1], [0, 0, 0, 1]]) "
      "{ cylinder($fn = 16, h = 6, r1 = 2, r2 = 5, center = false); } }",
      "c.csg").model;
  const vt::AnalysisTopology tc = vt::AnalysisTopology::from_design(cone);
  CHECK_FALSE(layer_direction(tc, vt::Translator(cone, tc), tc.bodies().front()));
}

TEST_CASE("reasoners/layers: a pocket crossed by a hole becomes columns between its levels", "[reasoners][property]") {
  const kernel::Model m = kernel::build_model(kPocketHoleCsg, "p.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  t.set_checking(true);
  Decomposition d;
  run_layers(m, t, d);
  for (const auto& n : d.notes) UNSCOPED_INFO(n);
  test::require_valid(t);
  REQUIRE(!d.sweeps.empty());
  CHECK(d.sweeps.size() == t.bodies().size());  // nothing residual
  const vt::Translator tr(m, t);
  double volume = 0;
  for (const SweepPlan& s : d.sweeps) {
    INFO("cell " << s.cell.value());
    CHECK(s.reasoner == "layers");
    CHECK(std::abs(s.direction.z) == Approx(1));  // every column along the plate's normal
    CHECK(walls_contain(t, s));
    CHECK(tr.face_area(s.source) == Approx(tr.face_area(s.target)).epsilon(1e-6));
    volume += tr.face_area(s.source) * s.length;
  }
  // The columns fill the part: the plate less the hole and the pocket (the facets' areas).
  const double hole = 17 * 0.5 * 11.55 * 11.55 * std::sin(2 * 3.141592653589793 / 17);
  CHECK(volume == Approx(97.15 * 99.61 * 5.26 - hole * 5.26 - 15.19 * 12.56 * 1.84).epsilon(0.005));
  // The default sequence leaves nothing residual on it either.
  vt::AnalysisTopology t2 = vt::AnalysisTopology::from_design(m);
  const Decomposition d2 = decompose(m, t2);
  CHECK(d2.residual.empty());
}

TEST_CASE("reasoners/layers: a bore notched below the level is cut only where it stands", "[reasoners][unit]") {
  // A bored boss on a plate; a rectangular hole through the plate notches the bore up to 1
  // above the plate's top. At the top's level the bore's wall is there only beside the notch:
  // its section is the long arc, not the whole circle (random part 12000104, simplified).
  const kernel::Model m = kernel::build_model(
      "difference() { union() { cube(size = [51.35, 40, 7.37]);"
      " multmatrix([[1, 0, 0, 37.65], [0, 1, 0, 16.26], [0, 0, 1, 7.37], [0, 0, 0, 1]]) { cylinder($fn = 21, h = 14.77, r1 = 6.92, r2 = 6.92, center = false); } }"
      " multmatrix([[1, 0, 0, 37.65], [0, 1, 0, 16.26], [0, 0, 1, -1], [0, 0, 0, 1]]) { cylinder($fn = 32, h = 24.14, r1 = 4.8, r2 = 4.8, center = false); }"
      " multmatrix([[1, 0, 0, 28.28], [0, 1, 0, 20.46], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [11.04, 16.9, 9.37], center = false); } }",
      "notch.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  t.set_checking(true);
  Decomposition d;
  run_layers(m, t, d);
  for (const auto& n : d.notes) UNSCOPED_INFO(n);
  test::require_valid(t);
  CHECK(d.notes.empty());
  CHECK(d.sweeps.size() == t.bodies().size());
  CHECK(t.bodies().size() >= 4);  // under the boss, beside the notch, the notch's roof, the boss
}

TEST_CASE("reasoners/layers: a pocket's ceiling goes with the slab above the level through it", "[reasoners][property]") {
  // Cut at the ceiling's height, the ceiling has no edge that is not on the cut: it is placed
  // by the wedge rule of split_body (the faces at a cut edge lie on its two sides), not left
  // to whichever side the flood fill did not reach.
  const Layered r = layered(
      "difference() { cube(size = [60, 40, 6]); multmatrix([[1, 0, 0, 20], [0, 1, 0, 10], [0, 0, 1, -1], [0, 0, 0, 1]]) "
      "{ cube(size = [15, 12, 3]); } }");
  CHECK(r.d.sweeps.size() == r.t.bodies().size());  // nothing residual
  CHECK(swept_volume(r) == Approx(60 * 40 * 6 - 15 * 12 * 2));
}

TEST_CASE("reasoners/layers: a level through a deeper pocket leaves its ceiling and upper walls above", "[reasoners][property]") {
  // Two pockets from below, 2.44 and 2.8 deep (random part 71000483 without its rib and
  // hole). The cut at 2.44 runs round the deeper pocket's walls: its ceiling and the walls'
  // upper parts are tied to the slab above by no uncut edge, only by the closed shells the
  // split must leave (split_body's sides); put below, they left both shells open.
  const Layered r = layered(
      "difference() { cube(size = [128.35, 175.89, 6.24]);"
      " multmatrix([[1, 0, 0, 51.96], [0, 1, 0, 31.82], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [7.54, 34.97, 3.44]); }"
      " multmatrix([[1, 0, 0, 19.55], [0, 1, 0, 99.64], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [30.65, 30.08, 3.8]); } }");
  CHECK(r.d.sweeps.size() == r.t.bodies().size());  // nothing residual
  CHECK(swept_volume(r) == Approx(128.35 * 175.89 * 6.24 - 7.54 * 34.97 * 2.44 - 30.65 * 30.08 * 2.8).epsilon(1e-6));
}

TEST_CASE("reasoners/layers: pockets from both faces become columns through the middle slab", "[reasoners][property]") {
  // The middle slab's columns imprint their rings on level pieces shared with the slabs
  // below and above, whose loops run the other way round from the slab's side (imprint_ring
  // orients by the face's own normal).
  const Layered r = layered(
      "difference() { cube(size = [60, 40, 6]); multmatrix([[1, 0, 0, 20], [0, 1, 0, 10], [0, 0, 1, -1], [0, 0, 0, 1]]) "
      "{ cube(size = [15, 12, 3]); } multmatrix([[1, 0, 0, 5], [0, 1, 0, 5], [0, 0, 1, 4], [0, 0, 0, 1]]) "
      "{ cube(size = [10, 20, 3]); } }");
  CHECK(r.d.sweeps.size() == r.t.bodies().size());  // nothing residual
  CHECK(swept_volume(r) == Approx(60 * 40 * 6 - 15 * 12 * 2 - 10 * 20 * 2));
}

TEST_CASE("reasoners/layers: an overlap ring with two points closer than the tolerance has no empty segment", "[reasoners][property]") {
  // A pocket from each face, 1 mm apart (random part 21000116 moved apart, turned to z): the
  // top slab's overlap ring came back from the booleans with a segment of no length, which
  // was classified as a cut with nothing to run along.
  const Layered r = layered(
      "difference() { cube(size = [137.75, 185.36, 5.96]);"
      " multmatrix([[1, 0, 0, 45.29], [0, 1, 0, 6.84], [0, 0, 1, 4.02], [0, 0, 0, 1]]) { cube(size = [38.89, 32.47, 2.94]); }"
      " multmatrix([[1, 0, 0, 85.18], [0, 1, 0, 11.15], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [8.41, 26.91, 3.05]); } }");
  CHECK(r.d.sweeps.size() == r.t.bodies().size());  // nothing residual
  CHECK(swept_volume(r) == Approx(137.75 * 185.36 * 5.96 - 38.89 * 32.47 * 1.94 - 8.41 * 26.91 * 2.05).epsilon(1e-6));
}

TEST_CASE("reasoners/layers: a boss centred on a rib's side face is cut round its whole wall at the rib's top", "[reasoners][property]") {
  // Random part 101000460 without its second rib, turned to lie along z: the boss's axis lies
  // in the rib's side plane, so the level at the rib's top meets the boss's wall at its two
  // points on that plane, and the arc between them has its middle on a facet's vertex. The
  // test whether that arc is on the wall (a ray up from it) missed the rim through that vertex
  // and left the arc out: the section had 1 edge at a vertex and the boss stayed residual.
  const Layered r = layered(
      "union() { cube(size = [108.6, 178.39, 2.61]);"
      " multmatrix([[1, 0, 0, 31.81], [0, 1, 0, 82.44], [0, 0, 1, 2.61], [0, 0, 0, 1]]) { cube(size = [2.82, 14.99, 13.94]); }"
      " multmatrix([[1, 0, 0, 34.63], [0, 1, 0, 89.94], [0, 0, 1, 2.61], [0, 0, 0, 1]]) "
      "{ cylinder($fn = 29, h = 16.69, r1 = 3.81, r2 = 3.81, center = false); } }");
  for (const auto& n : r.d.notes) CHECK(n.find("the section has") == std::string::npos);
  CHECK(r.d.sweeps.size() == r.t.bodies().size());  // nothing residual
  swept_volume(r);  // every plan's walls and ends checked
}

TEST_CASE("reasoners/layers: a dome's cap is cut off at the plate's top, the plate swept and the cap left residual (Step 2e)",
          "[reasoners][unit]") {
  // A 60 x 40 x 4 plate with a spherical cap (radius 12, 6 high) standing on its top.
  const char* csg =
      "union() { cube(size = [60, 40, 4]); intersection() { multmatrix([[1, 0, 0, 30], [0, 1, 0, 20], [0, 0, 1, -2], "
      "[0, 0, 0, 1]]) { sphere($fn = 24, r = 12); } multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 4], [0, 0, 0, 1]]) "
      "{ cube(size = [60, 40, 7]); } } }";
  const kernel::Model m = kernel::build_model(csg, "dome.csg").model;
  const vt::AnalysisTopology t0 = vt::AnalysisTopology::from_design(m);
  const vt::Translator tr0(m, t0);
  CHECK_FALSE(layer_direction(t0, tr0, t0.bodies().front()));
  const auto capped = capped_level(t0, tr0, t0.bodies().front());
  REQUIRE(capped);
  CHECK(capped->first.z == Approx(1));
  CHECK(capped->second == Approx(4));  // the plate's top: the cap stands on it
  const Layered r = layered(csg);
  std::set<vt::ABodyId> swept;
  for (const SweepPlan& s : r.d.sweeps) swept.insert(s.cell);
  int caps = 0;
  for (vt::ABodyId c : r.t.bodies())
    if (r.t.body(c).alive && !swept.count(c)) ++caps;
  CHECK(caps == 1);                                       // the cap alone
  CHECK(swept_volume(r) == Approx(60 * 40 * 4).epsilon(1e-9));  // the whole plate swept
  // A part with no cap is layered as before: capped_level has nothing to cut.
  const kernel::Model plate = kernel::build_model(kPocketHoleCsg, "p.csg").model;
  const vt::AnalysisTopology tp = vt::AnalysisTopology::from_design(plate);
  CHECK_FALSE(capped_level(tp, vt::Translator(plate, tp), tp.bodies().front()));
}
