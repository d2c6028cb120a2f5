// SPDX-License-Identifier: AGPL-3.0-or-later
// reasoners/cell_sides.h on the decompositions of real parts: none of the models' cells
// overlap; two plans whose prisms overlap are found.
#include <catch2/catch.hpp>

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

TEST_CASE("reasoners/cell_sides: the L-bracket's cells do not overlap; a copied prism overlaps its cell", "[reasoners][unit]") {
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
