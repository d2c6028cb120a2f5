// SPDX-License-Identifier: AGPL-3.0-or-later
// The columns reasoner (reasoners/layers.h with LayersOptions::columns): the projection
// imprint of the stack's levels (reasoners/projection_imprint.h) and the column cut of each
// slab (reasoners/columns.h), on parts whose features overlap in projection.
#include <catch2/catch.hpp>

#include <cmath>

#include "kernel/build_model.h"
#include "kernel/planar_geometry.h"
#include "reasoners/decompose.h"
#include "reasoners/layers.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/sweepable.h"
#include "tests/support/vt_fixtures.h"
#include "vt/translator.h"

using namespace vtm;
using namespace vtm::reasoners;

namespace {

// A boss under a plate and a pocket in its top that overlaps the boss in projection (random
// part 41000203, turned to lie along z): the pocket's floor, the boss's foot and their
// crossing split every level differently.
constexpr const char* kBossPocketCsg =
    "difference() { union() { cube(size = [79.06, 122.17, 5.22]);"
    " multmatrix([[1, 0, 0, 22.25], [0, 1, 0, 71.97], [0, 0, 1, -8.55], [0, 0, 0, 1]]) { cylinder($fn = 24, h = 8.55, r1 = 11.05, r2 = 11.05, center = false); } }"
    " multmatrix([[1, 0, 0, 26.03], [0, 1, 0, 58.15], [0, 0, 1, 3.37], [0, 0, 0, 1]]) { cube(size = [14.54, 27.64, 2.85]); } }";

// A rib on a plate over a blind pocket from below that reaches beyond the rib on one side.
constexpr const char* kRibPocketCsg =
    "difference() { union() { cube(size = [90, 60, 5]);"
    " multmatrix([[1, 0, 0, 40], [0, 1, 0, 0], [0, 0, 1, 5], [0, 0, 0, 1]]) { cube(size = [6, 60, 12]); } }"
    " multmatrix([[1, 0, 0, 30], [0, 1, 0, 20], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [14, 18, 3]); } }";

struct Run {
  kernel::Model model;
  vt::AnalysisTopology t;
  Decomposition d;
};

/// The part through the layers reasoner, with or without the columns. With them the
/// topology is checked after every operator; the prism pairs alone do not keep it valid on
/// these parts (their shells open where a cut runs along an imprint), so there it is not.
Run run(const char* csg, bool columns) {
  Run r{kernel::build_model(csg, "p.csg").model, {}, {}};
  r.t = vt::AnalysisTopology::from_design(r.model);
  r.t.set_checking(columns);
  run_layers(r.model, r.t, r.d, LayersOptions{columns});
  for (const auto& n : r.d.notes) UNSCOPED_INFO(n);
  if (columns) test::require_valid(r.t);
  return r;
}

bool level(const vt::AnalysisTopology& t, vt::AFaceId f) {
  const auto* p = std::get_if<kernel::Plane>(&t.face(f).surface);
  return p && std::abs(std::abs(p->normal.z) - 1) < 1e-9;
}

/// How many segments of level edges, projected along z, run through the inside of a level
/// face at another height (midpoints farther than 1e-6 from its boundary).
int projections_inside(const Run& r) {
  const vt::Translator tr(r.model, r.t);
  const Frame fr = frame_of({0, 0, 0}, {0, 0, 1});
  int inside = 0;
  for (vt::AFaceId f : r.t.faces()) {
    if (!level(r.t, f)) continue;
    const kernel::Polygon2 poly = face_polygon(tr, f, fr);
    const double z = r.t.vertex(r.t.edge(r.t.face(f).loops[0].edges[0].edge).start).point.z;
    for (vt::AEdgeId e : r.t.edges()) {
      const auto faces = r.t.faces_of(e);
      if (std::none_of(faces.begin(), faces.end(), [&](vt::AFaceId x) { return level(r.t, x); })) continue;
      const auto& poly3 = r.t.edge(e).polyline;
      if (std::abs(poly3.front().z - z) < 1e-6) continue;
      for (std::size_t i = 0; i + 1 < poly3.size(); ++i) {
        const kernel::Point2 m = fr.to2(0.5 * (poly3[i] + poly3[i + 1]));
        double dist = kernel::distance_to_loop(poly.outer, m);
        for (const auto& h : poly.holes) dist = std::min(dist, kernel::distance_to_loop(h, m));
        inside += dist > 1e-6 && kernel::contains(poly, m);
      }
    }
  }
  return inside;
}

double swept_volume(const Run& r) {
  const vt::Translator tr(r.model, r.t);
  double volume = 0;
  for (const SweepPlan& s : r.d.sweeps) {
    INFO("cell " << s.cell.value());
    CHECK(walls_contain(r.t, s));
    CHECK(std::abs(s.direction.z) == Approx(1));
    CHECK(tr.face_area(s.source) == Approx(tr.face_area(s.target)).epsilon(1e-6));
    volume += tr.face_area(s.source) * s.length;
  }
  return volume;
}

double polygon_area(int n, double r) { return n * 0.5 * r * r * std::sin(2 * 3.141592653589793 / n); }

}  // namespace

TEST_CASE("reasoners/columns: every level carries the projections of the others", "[reasoners][property]") {
  const Run with = run(kBossPocketCsg, true);
  CHECK(projections_inside(with) == 0);
  // Without the imprint the boss's foot and the pocket's rim cross the other levels' faces.
  const Run without = run(kBossPocketCsg, false);
  CHECK(projections_inside(without) > 0);
}

TEST_CASE("reasoners/columns: a boss under a pocket that overlaps it becomes columns", "[reasoners][property]") {
  const Run r = run(kBossPocketCsg, true);
  CHECK(r.d.sweeps.size() == r.t.bodies().size());  // nothing residual
  CHECK(r.d.sweeps.size() >= 8);  // boss: 2 columns; plate below the floor: 4; above it: 2
  const double boss = polygon_area(24, 11.05);
  CHECK(swept_volume(r) ==
        Approx(79.06 * 122.17 * 5.22 + boss * 8.55 - 14.54 * 27.64 * (5.22 - 3.37)).epsilon(1e-6));
  // The prism pairs alone leave the plate's lower slab residual.
  const Run pairs = run(kBossPocketCsg, false);
  CHECK(pairs.d.sweeps.size() < pairs.t.bodies().size());
}

TEST_CASE("reasoners/columns: a rib over a pocket that reaches beyond its foot", "[reasoners][property]") {
  const Run r = run(kRibPocketCsg, true);
  CHECK(r.d.sweeps.size() == r.t.bodies().size());
  CHECK(swept_volume(r) == Approx(90 * 60 * 5 + 6 * 60 * 12 - 14 * 18 * 2).epsilon(1e-6));
}

TEST_CASE("reasoners/columns: the default decomposition takes the columns where the sheets leave residual", "[reasoners][unit]") {
  const kernel::Model m = kernel::build_model(kBossPocketCsg, "p.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  CHECK(d.residual.empty());
  CHECK(d.sequence.front() == "columns");
}
