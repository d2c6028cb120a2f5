// SPDX-License-Identifier: AGPL-3.0-or-later
// reasoners/sweepable.h: which walls a sweep follows, and the tapered sweeps it claims (a
// frustum, a drafted block) or leaves (a cone steeper than 45 degrees, a plain box is no
// tapered sweep).
#include <catch2/catch.hpp>

#include <cmath>

#include "kernel/build_model.h"
#include "reasoners/decompose.h"
#include "reasoners/plan_check.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/sweepable.h"
#include "tests/support/vt_fixtures.h"
#include "vt/analysis_topology.h"

using namespace vtm;
using namespace vtm::reasoners;
using kernel::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The sweepable reasoner alone on the model's one cell.
Decomposition sweepable_alone(const kernel::Model& m, vt::AnalysisTopology& t) {
  DecomposeOptions o;
  o.sequence = {"sweepable"};
  o.fallbacks.clear();
  return decompose(m, t, o);
}

}  // namespace

TEST_CASE("reasoners/sweepable: walls a tapered sweep follows", "[reasoners][unit]") {
  const Vec3 z{0, 0, 1};
  const double deg = kPi / 180;
  CHECK(tapers_along(kernel::Cone{{0, 0, 10}, {0, 0, -1}, 30 * deg}, z));
  CHECK(tapers_along(kernel::Cone{{0, 0, 10}, {0, 0, -1}, 45 * deg}, z));
  CHECK_FALSE(tapers_along(kernel::Cone{{0, 0, 10}, {0, 0, -1}, 50 * deg}, z));  // too steep
  CHECK_FALSE(tapers_along(kernel::Cone{{0, 0, 10}, {1, 0, 0}, 30 * deg}, z));   // axis across
  const double s = std::sin(20 * deg), c = std::cos(20 * deg);
  CHECK(tapers_along(kernel::Plane{{0, 0, 0}, {c, 0, s}}, z));         // 20 degrees off the direction
  CHECK_FALSE(tapers_along(kernel::Plane{{0, 0, 0}, {1, 0, 0}}, z));   // contains it: not tapered
  CHECK_FALSE(tapers_along(kernel::Plane{{0, 0, 0}, {s, 0, c}}, z));   // 70 degrees off
  CHECK_FALSE(tapers_along(kernel::Cylinder{{0, 0, 0}, {0, 0, 1}, 3}, z));
  CHECK(contains_direction(kernel::Cylinder{{0, 0, 0}, {0, 0, 1}, 3}, z));
}

TEST_CASE("reasoners/sweepable: a frustum and a drafted block are tapered sweeps between their ends", "[reasoners][unit]") {
  for (const char* csg : {"cylinder($fn = 24, h = 10, r1 = 12, r2 = 6, center = false);",
                          "linear_extrude(height = 8, center = false, scale = 0.7) { square(size = [20, 16], center = true); }"}) {
    INFO(csg);
    const kernel::Model m = kernel::build_model(csg, "t.csg").model;
    vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
    const Decomposition d = sweepable_alone(m, t);
    test::require_valid(t);
    REQUIRE(d.sweeps.size() == 1);
    CHECK(d.residual.empty());
    const SweepPlan& s = d.sweeps.front();
    CHECK(is_tapered(t, s));
    CHECK(walls_contain(t, s));
    CHECK(std::abs(s.direction.z) == Approx(1));
    CHECK(s.length == Approx(std::string(csg).find("cylinder") == 0 ? 10.0 : 8.0));
    CHECK_FALSE(plan_defect(t, s, model_tolerance(m)).has_value());
  }
}

TEST_CASE("reasoners/sweepable: a cone steeper than 45 degrees, or a box, is no tapered sweep", "[reasoners][unit]") {
  {
    const kernel::Model m = kernel::build_model("cylinder($fn = 24, h = 4, r1 = 12, r2 = 6, center = false);", "t.csg").model;
    vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
    const Decomposition d = sweepable_alone(m, t);
    CHECK(d.sweeps.empty());  // 56 degrees off the axis: left residual
    CHECK(d.residual.size() == 1);
  }
  {
    const kernel::Model m = kernel::build_model("cube(size = [10, 8, 6], center = false);", "b.csg").model;
    vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
    const Decomposition d = sweepable_alone(m, t);
    REQUIRE(d.sweeps.size() == 1);
    CHECK_FALSE(is_tapered(t, d.sweeps.front()));
  }
}
