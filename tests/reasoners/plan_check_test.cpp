// SPDX-License-Identifier: AGPL-3.0-or-later
// reasoners/plan_check.h: the plans of real decompositions pass; a plan whose target is not at
// its length, whose target is another face, or whose walls climb off its direction fails,
// naming the face; decompose leaves such a cell residual with a note.
#include <catch2/catch.hpp>

#include <algorithm>

#include "kernel/build_model.h"
#include "reasoners/decompose.h"
#include "reasoners/plan_check.h"
#include "reasoners/sheet_geometry.h"
#include "tests/support/vt_fixtures.h"

using namespace vtm;
using namespace vtm::reasoners;

namespace {

struct Decomposed {
  kernel::Model model;
  vt::AnalysisTopology t;
  Decomposition d;
};

Decomposed decomposed(const char* csg, const DecomposeOptions& options = {}) {
  Decomposed out{kernel::build_model(csg, "part.csg").model, {}, {}};
  out.t = vt::AnalysisTopology::from_design(out.model);
  out.d = decompose(out.model, out.t, options);
  return out;
}

}  // namespace

TEST_CASE("reasoners/plan_check: the L-bracket's plans are sweeps", "[reasoners][unit]") {
  const Decomposed x = decomposed(test::kLBracketCsg);
  REQUIRE(x.d.sweeps.size() == 3);
  CHECK(plan_defects(x.t, x.d.sweeps, model_tolerance(x.model)).empty());
}

TEST_CASE("reasoners/plan_check: a target away from the plan's length fails", "[reasoners][unit]") {
  const Decomposed x = decomposed(test::kLBracketCsg);
  for (SweepPlan s : x.d.sweeps) {
    s.length *= 1.01;
    const auto d = plan_defect(x.t, s, model_tolerance(x.model));
    INFO("cell " << s.cell.value());
    REQUIRE(d.has_value());
    CHECK(d->cell == s.cell);
    CHECK(d->face == s.target);
    CHECK(d->reason.find("leaves the plane at height") != std::string::npos);
  }
}

TEST_CASE("reasoners/plan_check: a target that is not the source moved along the sweep fails", "[reasoners][unit]") {
  // Every plan given any other face as its target fails; the plate's, given the corner
  // block's bottom (in the plane of its own target), because that is another face.
  const Decomposed x = decomposed(test::kLBracketCsg);
  const double tol = model_tolerance(x.model);
  std::size_t found = 0;
  for (const SweepPlan& a : x.d.sweeps)
    for (vt::AFaceId f : x.t.faces()) {
      if (f == a.target) continue;
      SweepPlan s = a;
      s.target = f;
      const auto d = plan_defect(x.t, s, tol);
      INFO("cell " << a.cell.value() << ", target face " << f.value());
      REQUIRE(d.has_value());
      if (d->reason.find("moved along the sweep is not target face") != std::string::npos) ++found;
    }
  CHECK(found >= 1);
}

TEST_CASE("reasoners/plan_check: decompose leaves a cell whose wall climbs off the sweep residual", "[reasoners][unit]") {
  // Seed 21000066 (tests/support/shape_generator.h): a plate with a hole, a rib along it sunk
  // 0.5 into it and a rib across. In layers first, the cross rib's cell had a wall whose side
  // runs across the sweep; the recipe found it ("bottom = top (mapped)") instead of the
  // decomposition. Now the cell is residual, with the wall named in a note.
  const char* csg =
      "multmatrix([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]]) { union() {"
      " difference() { cube(size = [192.34, 60.5, 2.74], center = false);"
      " multmatrix([[1, 0, 0, 22.21], [0, 1, 0, 30.25], [0, 0, 1, -1], [0, 0, 0, 1]]) {"
      " cylinder($fn = 21, $fa = 12, $fs = 2, h = 4.74, r1 = 6.19, r2 = 6.19, center = false); } }"
      " multmatrix([[1, 0, 0, 0], [0, 1, 0, 4.68], [0, 0, 1, 2.24], [0, 0, 0, 1]]) {"
      " cube(size = [192.34, 6.02, 11.02], center = false); }"
      " multmatrix([[1, 0, 0, 16.18], [0, 1, 0, 0], [0, 0, 1, 2.74], [0, 0, 0, 1]]) {"
      " cube(size = [6.03, 60.5, 17.36], center = false); } } }";
  DecomposeOptions o;
  o.sequence = {"layers", "thin-sheet", "sweepable", "prism"};
  o.fallbacks = {};
  const Decomposed x = decomposed(csg, o);
  const auto note = std::find_if(x.d.notes.begin(), x.d.notes.end(), [](const std::string& n) {
    return n.find("not a sweep: wall face") != std::string::npos && n.find("is neither level nor along the sweep") != std::string::npos;
  });
  INFO(x.d.notes.size() << " notes");
  REQUIRE(note != x.d.notes.end());
  CHECK(!x.d.residual.empty());
  CHECK(plan_defects(x.t, x.d.sweeps, model_tolerance(x.model)).empty());  // the plans kept pass
}

TEST_CASE("reasoners/plan_check: a short segment next to a corner is no overlap of edges", "[reasoners][unit]") {
  // Seed 101001120: a rectangular hole overlaps a through pocket; the booleans left a point
  // 3.4e-4 (about 1.5 tolerances) before the corner where the hole's side meets the pocket's,
  // so that segment's midpoint lies within the tolerance of the next edge. The slit test took
  // that for a loop running along a line and back, and left the plate's cell residual.
  const char* csg =
      "multmatrix([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]]) { difference() { union() {"
      " difference() { cube(size = [172.83, 131.37, 3.67], center = false);"
      " multmatrix([[1, 0, 0, 29.46], [0, 1, 0, 41.02], [0, 0, 1, -1], [0, 0, 0, 1]]) {"
      " cube(size = [46.43, 35.76, 5.67], center = false); } }"
      " multmatrix([[1, 0, 0, 0], [0, 1, 0, 91.64], [0, 0, 1, 3.67], [0, 0, 0, 1]]) {"
      " cube(size = [172.83, 6.22, 60.83], center = false); } }"
      " multmatrix([[1, 0, 0, 24.89], [0, 1, 0, 48.99], [0, 0, 1, -1], [0, 0, 0, 1]]) {"
      " cube(size = [25.91, 9.91, 5.67], center = false); }"
      " multmatrix([[1, 0, 0, 51.25], [0, 1, 0, 110.97], [0, 0, 1, -1], [0, 0, 0, 1]]) {"
      " cube(size = [14.99, 21.4, 5.67], center = false); } } }";
  DecomposeOptions o;
  o.sequence = {"thin-sheet", "sweepable", "prism", "layers"};
  o.fallbacks = {};
  const Decomposed x = decomposed(csg, o);
  for (const std::string& n : x.d.notes) UNSCOPED_INFO(n);
  CHECK(x.d.residual.empty());
  CHECK(x.d.sweeps.size() == 4);
  CHECK(plan_defects(x.t, x.d.sweeps, model_tolerance(x.model)).empty());
}
