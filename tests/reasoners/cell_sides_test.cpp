// SPDX-License-Identifier: AGPL-3.0-or-later
// reasoners/cell_sides.h on the decompositions of real parts: none of the models' cells
// overlap; two plans whose prisms overlap are found.
#include <catch2/catch.hpp>

#include <algorithm>

#include "reasoners/cell_sides.h"
#include "reasoners/decompose.h"
#include "reasoners/sheet_geometry.h"
#include "kernel/build_model.h"
#include "tests/support/vt_fixtures.h"
#include "vt/translator.h"

using namespace vtm;
using namespace vtm::reasoners;

TEST_CASE("reasoners/cell_sides: the L-bracket's cells lie on the two sides of every face they share", "[reasoners][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  REQUIRE(d.sweeps.size() == 3);
  const vt::Translator tr(m, t);
  CHECK(one_sided_faces(t, tr, d.sweeps, model_tolerance(m)).empty());
}

TEST_CASE("reasoners/cell_sides: a plan swept away from its cell makes its shared faces one-sided", "[reasoners][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  const vt::Translator tr(m, t);
  for (std::size_t i = 0; i < d.sweeps.size(); ++i) {
    std::vector<SweepPlan> plans = d.sweeps;
    plans[i].direction = -plans[i].direction;  // the prism now lies beyond its source
    const auto bad = one_sided_faces(t, tr, plans, model_tolerance(m));
    INFO("cell " << plans[i].cell.value());
    REQUIRE(!bad.empty());
    for (const OneSidedFace& o : bad) CHECK((o.a == plans[i].cell || o.b == plans[i].cell));
  }
}

TEST_CASE("reasoners/cell_sides: the L-bracket's cells do not overlap, and a copied prism overlaps its cell", "[reasoners][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  REQUIRE(d.sweeps.size() == 3);
  const vt::Translator tr(m, t);
  const double tol = model_tolerance(m);
  CHECK(overlapping_cells(t, tr, d.sweeps, tol).empty());
  // Cell 1's plan given to cell 0 as well: cell 1's faces lie in both prisms.
  std::vector<SweepPlan> plans = d.sweeps;
  const vt::ABodyId c0 = plans[0].cell, c1 = plans[1].cell;
  plans[0] = plans[1];
  plans[0].cell = c0;
  const auto found = overlapping_cells(t, tr, plans, tol);
  REQUIRE(found.size() == 1);
  CHECK(found[0].a == std::min(c0, c1));
  CHECK(found[0].b == std::max(c0, c1));
}

TEST_CASE("reasoners/cell_sides: a boundary face with another cell's prism beyond it is found", "[reasoners][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  REQUIRE(d.sweeps.size() == 3);
  const vt::Translator tr(m, t);
  const double tol = model_tolerance(m);
  CHECK(covered_boundary_faces(t, tr, d.sweeps, tol).empty());
  // The plate's plan swept up instead of down: its prism lies on the upright's outer face.
  std::vector<SweepPlan> plans = d.sweeps;
  const auto plate = std::find_if(plans.begin(), plans.end(), [](const SweepPlan& s) { return s.direction.z < -0.5; });
  REQUIRE(plate != plans.end());
  plate->direction = -plate->direction;
  const auto found = covered_boundary_faces(t, tr, plans, tol);
  REQUIRE(!found.empty());
  for (const CoveredBoundaryFace& c : found) {
    CHECK(c.other == plate->cell);
    CHECK(c.cell != plate->cell);
    CHECK(!t.face(c.face).cells[1].valid());
  }
}

TEST_CASE("reasoners/cell_sides: decompose leaves cells residual when a boundary face reaches over a neighbour",
          "[reasoners][unit]") {
  // Seed 13000172 (tests/support/shape_generator.h): a plate, a rib under it, a short rib on
  // it over the first one's edge. The prism reasoner's cut did not split the plate cell's top
  // face where the upper rib stands on it (0.12 of it), so the strip was both a boundary face
  // and the rib's foot, and their meshes met without sharing nodes (exit 4).
  const char* csg =
      "difference() { union() { cube(size = [126.33, 51.99, 4.48], center = false);"
      " multmatrix([[1, 0, 0, 0], [0, 1, 0, 19.09], [0, 0, 1, -14.4], [0, 0, 0, 1]]) { cube(size = [126.33, 4.92, 14.4], center = false); }"
      " multmatrix([[1, 0, 0, 54.44], [0, 1, 0, 23.89], [0, 0, 1, 4.48], [0, 0, 0, 1]]) { cube(size = [7.46, 10.38, 5.37], center = false); }"
      " multmatrix([[1, 0, 0, 87.78], [0, 1, 0, 35.38], [0, 0, 1, 4.48], [0, 0, 0, 1]]) {"
      " cylinder($fn = 19, $fa = 12, $fs = 2, h = 4.38, r1 = 8.14, r2 = 8.14, center = false); }"
      " multmatrix([[1, 0, 0, 15.93], [0, 1, 0, 33], [0, 0, 1, 4.48], [0, 0, 0, 1]]) {"
      " cylinder($fn = 28, $fa = 12, $fs = 2, h = 9.36, r1 = 5.05, r2 = 5.05, center = false); } }"
      " multmatrix([[1, 0, 0, -1], [0, 1, 0, 13.27], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [24.59, 10.54, 6.48], center = false); } }";
  const kernel::Model m = kernel::build_model(csg, "s13000172.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  DecomposeOptions o;
  o.fallbacks = {};
  const Decomposition d = decompose(m, t, o);
  const auto note = std::find_if(d.notes.begin(), d.notes.end(), [](const std::string& n) {
    return n.find("reaches over cell") != std::string::npos;
  });
  REQUIRE(note != d.notes.end());
  CHECK(!d.residual.empty());
  const vt::Translator tr(m, t);
  CHECK(covered_boundary_faces(t, tr, d.sweeps, model_tolerance(m)).empty());
}
