// SPDX-License-Identifier: AGPL-3.0-or-later
// app/update_plan: whether a variant's decomposition continues the stored one, and which
// cells of it keep their mesh.
#include <catch2/catch.hpp>

#include "app/update_plan.h"
#include "kernel/build_model.h"
#include "reasoners/decompose.h"
#include "reasoners/strategy_cds.h"
#include "vt/analysis_cds.h"
#include "vt/carry_forward.h"
#include "vt/design_classification.h"

using namespace vtm;

namespace {

/// A plate with a rib on top and a hole through the plate, decomposed and stored.
struct Run {
  kernel::Model model;
  vt::AnalysisTopology t;
  reasoners::Decomposition d;
  vt::Cds cds;
};

std::string moved(double x, double y, double z) {
  return "multmatrix([[1, 0, 0, " + std::to_string(x) + "], [0, 1, 0, " + std::to_string(y) + "], [0, 0, 1, " + std::to_string(z) +
         "], [0, 0, 0, 1]]) { ";
}

/// The part of `csg` decomposed with the default sequence alone and stored in a CDS.
Run stored(const std::string& csg) {
  Run r{kernel::build_model(csg, "part.csg").model, {}, {}, {}};
  r.t = vt::AnalysisTopology::from_design(r.model);
  reasoners::DecomposeOptions opt;
  opt.fallbacks.clear();
  r.d = reasoners::decompose(r.model, r.t, opt);
  r.cds = vt::make_cds(r.model, "h");
  vt::store_analysis(r.cds, r.model, r.t);
  reasoners::store_strategies(r.cds, r.d, r.d.sequence);
  return r;
}

Run decomposed(double hole_r, double rib_h, bool second_rib = false) {
  const std::string csg = "difference() { union() { cube(size = [60, 40, 4]); " + moved(0, 18, 4) + "cube(size = [60, 4, " +
                          std::to_string(rib_h) + "]); }" + (second_rib ? moved(28, 0, 4) + "cube(size = [4, 18, 10]); }" : "") +
                          " } " + moved(45, 8, -1) + "cylinder(h = 6, r1 = " + std::to_string(hole_r) + ", r2 = " +
                          std::to_string(hole_r) + ", $fn = 16); } }";
  return stored(csg);
}

}  // namespace

TEST_CASE("app/update_plan: the same part continues itself and keeps every cell", "[app][unit]") {
  const Run a = decomposed(3, 10), b = decomposed(3, 10);
  const vt::AnalysisTopology stored = vt::load_analysis(a.cds);
  INFO(app::continuation_gap(a.cds, stored, b.model, b.t));
  CHECK(app::continuation_gap(a.cds, stored, b.model, b.t).empty());
  const auto fates = app::cell_fates(stored, reasoners::load_sweeps(a.cds), b.t, b.d, app::same_indices(b.t), 1e-9);
  REQUIRE(fates.size() == b.d.sweeps.size());
  for (const auto& f : fates) CHECK(f.kept());
}

TEST_CASE("app/update_plan: a taller rib re-meshes the cells it bounds, not the plate's far end", "[app][unit]") {
  const Run a = decomposed(3, 10), b = decomposed(3, 14);
  const vt::AnalysisTopology stored = vt::load_analysis(a.cds);
  REQUIRE(app::continuation_gap(a.cds, stored, b.model, b.t).empty());
  const auto fates = app::cell_fates(stored, reasoners::load_sweeps(a.cds), b.t, b.d, app::same_indices(b.t), 1e-9);
  std::size_t kept = 0;
  for (const auto& f : fates) {
    INFO("cell " << f.cell.value() << ": " << f.remesh_because);
    kept += f.kept();
    // Every cell of the rib above the plate moved; a kept cell has none of its points above z = 4.
    if (f.kept())
      for (const auto& of : b.t.body(f.cell).faces)
        for (const auto& l : b.t.face(of.face).loops)
          for (const auto& oe : l.edges) CHECK(b.t.vertex(b.t.edge(oe.edge).start).point.z <= 4 + 1e-9);
  }
  CHECK(kept >= 1);
  CHECK(kept < fates.size());
}

TEST_CASE("app/update_plan: a feature added does not continue the stored decomposition, and says why", "[app][unit]") {
  const Run a = decomposed(3, 10), b = decomposed(3, 10, true);
  const vt::AnalysisTopology stored = vt::load_analysis(a.cds);
  const std::string gap = app::continuation_gap(a.cds, stored, b.model, b.t);
  CHECK_FALSE(gap.empty());
  CHECK(gap.find("design") != std::string::npos);
}

TEST_CASE("app/update_plan: the stored thin-sheet pairs carry the decomposition over a swap of proportions", "[app][unit]") {
  // The L-bracket's base leg (z) is the longer: its sheet is taken first and gets the corner.
  // With the legs' lengths swapped a fresh decomposition takes the upright first; with the
  // stored pairs preferred it continues the stored decomposition.
  const Run a = stored("union() { cube(size = [100, 40, 5]); cube(size = [5, 40, 80]); }");
  reasoners::DecomposeOptions opt;
  opt.fallbacks.clear();
  const vt::AnalysisTopology before = vt::load_analysis(a.cds);
  const kernel::Model b = kernel::build_model("union() { cube(size = [80, 40, 5]); cube(size = [5, 40, 100]); }", "l.csg").model;
  const auto dc = vt::classify_design(a.cds, vt::make_cds(b, "h2"));
  const auto pairs = app::stored_pairs(a.cds, before, vt::design_map(a.cds, dc));
  REQUIRE(pairs.size() == 2);
  CHECK(b.face(pairs[0].first).name == "cube0:zmax");  // the base leg's pair first, as stored
  CHECK(b.face(pairs[0].second).name == "cube0:zmin");
  vt::AnalysisTopology fresh = vt::AnalysisTopology::from_design(b);
  reasoners::decompose(b, fresh, opt);
  CHECK_FALSE(app::continuation_gap(a.cds, before, b, fresh).empty());  // a fresh decomposition differs
  vt::AnalysisTopology guided = vt::AnalysisTopology::from_design(b);
  opt.thin_sheet.preferred = pairs;
  reasoners::decompose(b, guided, opt);
  INFO(app::continuation_gap(a.cds, before, b, guided));
  CHECK(app::continuation_gap(a.cds, before, b, guided).empty());
}
