// SPDX-License-Identifier: AGPL-3.0-or-later
// reasoners/long_slender.h (paper §3.6): a rod meeting two blocks at an angle is capped a
// little inside its oblique ends and swept along its axis; what is not slender is left alone.
#include <catch2/catch.hpp>

#include <cmath>

#include "kernel/build_model.h"
#include "reasoners/decompose.h"
#include "reasoners/long_slender.h"
#include "reasoners/sweepable.h"
#include "tests/support/vt_fixtures.h"
#include "vt/analysis_topology.h"

using namespace vtm;
using namespace vtm::reasoners;
using kernel::Vec3;

namespace {

// Two 20 mm blocks joined by a rod of diameter 8 from the centre of one to the centre of the
// other, along (2, 0, 1) / sqrt(5): OpenSCAD's rotate([0, 63.435, 0]) of a cylinder on z.
constexpr const char* kRodBlocksCsg = R"(union() {
  cube(size = [20, 20, 20], center = false);
  multmatrix([[1, 0, 0, 120], [0, 1, 0, 0], [0, 0, 1, 60], [0, 0, 0, 1]]) { cube(size = [20, 20, 20], center = false); }
  multmatrix([[0.447213595499958, 0, 0.894427190999916, 10], [0, 1, 0, 10], [-0.894427190999916, 0, 0.447213595499958, 10], [0, 0, 0, 1]]) {
    cylinder($fn = 24, h = 134.164078649987, r1 = 4, r2 = 4, center = false);
  }
})";

}  // namespace

TEST_CASE("reasoners/long_slender: a rod between two blocks is capped inside its oblique ends and swept along its axis",
          "[reasoners][unit]") {
  const kernel::Model m = kernel::build_model(kRodBlocksCsg, "rod.csg").model;
  const Vec3 axis = kernel::normalized(Vec3{2, 0, 1});
  // Without the reasoner the rod is residual whole; with it, its middle is a sweep along the axis.
  for (bool with : {false, true}) {
    INFO("long-slender " << with);
    vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
    DecomposeOptions o;
    o.sequence = {"thin-sheet", "sweepable", "prism", "layers"};
    if (with) o.sequence.push_back("long-slender");
    o.fallbacks.clear();
    const Decomposition d = decompose(m, t, o);
    test::require_valid(t);
    const SweepPlan* rod = nullptr;
    for (const SweepPlan& s : d.sweeps)
      if (std::abs(std::abs(kernel::dot(s.direction, axis)) - 1) < 1e-9) rod = &s;
    if (!with) {
      CHECK(rod == nullptr);
      CHECK(d.residual.size() == 1);
      continue;
    }
    REQUIRE(rod != nullptr);
    CHECK_FALSE(is_tapered(t, *rod));
    // The caps lie inside the run between the blocks' faces the rod crosses obliquely: shorter
    // than the centre-to-centre distance less a block's half at each end, longer than slender.
    CHECK(rod->length > kMinSlenderness * 8);
    CHECK(rod->length < std::sqrt(120.0 * 120 + 60 * 60) - 2 * 10);
    CHECK(t.body(rod->cell).faces.size() == 3);  // two caps and the rod's side
    // The end pieces, between each oblique face and its cap, are what is left residual.
    CHECK(d.residual.size() == 2);
  }
}

TEST_CASE("reasoners/long_slender: a stubby boss or a cell with no cylinder is left alone", "[reasoners][unit]") {
  // A boss 12 high and 16 wide on a plate (not slender), and a long bar with no cylinder.
  for (const char* csg : {"union() { cube(size = [40, 40, 5], center = false); multmatrix([[1, 0, 0, 20], [0, 1, 0, 20], "
                          "[0, 0, 1, 4], [0, 0, 0, 1]]) { cylinder($fn = 16, h = 12, r1 = 8, r2 = 8, center = false); } }",
                          "cube(size = [10, 10, 100], center = false);"}) {
    INFO(csg);
    const kernel::Model m = kernel::build_model(csg, "s.csg").model;
    vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
    const std::size_t before = t.body_count();
    Decomposition d;
    run_long_slender(m, t, d);
    test::require_valid(t);
    CHECK(t.body_count() == before);  // no cut
  }
}
