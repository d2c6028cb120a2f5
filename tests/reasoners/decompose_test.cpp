// SPDX-License-Identifier: AGPL-3.0-or-later
// The decomposition reasoners on real parts: thin sheets and sweepable blocks, the analysis
// topology valid after the whole sequence, every claimed cell a proper one-to-one sweep.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

#include "kernel/build_model.h"
#include "reasoners/decompose.h"
#include "reasoners/sheet_geometry.h"
#include "reasoners/strategy_cds.h"
#include "reasoners/sweepable.h"
#include "tests/support/corpus.h"
#include "tests/support/vt_fixtures.h"
#include "vt/analysis_cds.h"
#include "vt/carry_forward.h"
#include "vt/translator.h"

using namespace vtm;
using namespace vtm::reasoners;

namespace {

/// Every plan: source and target opposite and equal (unless the sweep is tapered: its walls
/// slant or are cones, and its ends differ), walls along the direction, the cell's faces
/// exactly source + target + walls.
void check_plans(const kernel::Model& m, const vt::AnalysisTopology& t, const Decomposition& d) {
  const vt::Translator tr(m, t);
  for (const SweepPlan& s : d.sweeps) {
    INFO("cell " << s.cell.value() << " (" << s.reasoner << ")");
    CHECK(t.body(s.cell).alive);
    if (!is_tapered(t, s)) CHECK(tr.face_area(s.source) == Approx(tr.face_area(s.target)).epsilon(1e-6));
    CHECK(walls_contain(t, s));
    CHECK(s.length > 0);
    CHECK(t.body(s.cell).faces.size() == s.walls.size() + 2);
  }
}

}  // namespace

TEST_CASE("reasoners/decompose: the L-bracket becomes two sheets and a corner block", "[reasoners][golden]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  for (const auto& n : d.notes) UNSCOPED_INFO(n);
  test::require_valid(t);
  CHECK(t.bodies().size() == 3);
  CHECK(d.residual.empty());
  REQUIRE(d.sweeps.size() == 3);
  std::map<std::string, int> by;
  for (const SweepPlan& s : d.sweeps) ++by[s.reasoner];
  CHECK(by["thin-sheet"] == 2);
  CHECK(by["sweepable"] == 1);
  check_plans(m, t, d);
}

TEST_CASE("reasoners/decompose: unknown reasoners are named", "[reasoners][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  DecomposeOptions o;
  o.sequence = {"thin-sheet", "medial-axis"};
  CHECK_THROWS_WITH(decompose(m, t, o), Catch::Contains("medial-axis") && Catch::Contains("thin-sheet, sweepable"));
  o.sequence = {"thin-sheet"};
  o.fallbacks = {{"layers", "slicer"}};
  CHECK_THROWS_WITH(decompose(m, t, o), Catch::Contains("slicer"));
}

TEST_CASE("reasoners/decompose: what the sheets leave residual is decomposed again in layers first", "[reasoners][unit]") {
  // A round hole that cuts into a rib's foot (random part 103000350, along z): sheets first
  // leave a residual cell beside the hole; layers first claim every cell. (Random part
  // 12000071, a blind pocket that a rectangular hole cuts into, was the example until the
  // sheets learnt to cut it too.)
  const kernel::Model m = kernel::build_model(
      "union() { difference() { cube(size = [110.75, 33.77, 6.33], center = false);"
      " multmatrix([[1, 0, 0, 74.69], [0, 1, 0, 19.13], [0, 0, 1, -1], [0, 0, 0, 1]]) {"
      " cylinder($fn = 32, $fa = 12, $fs = 2, h = 8.33, r1 = 2.89, r2 = 2.89, center = false); } }"
      " multmatrix([[1, 0, 0, 71.57], [0, 1, 0, 5.45], [0, 0, 1, 6.33], [0, 0, 0, 1]]) {"
      " cube(size = [3.12, 27.36, 8.79], center = false); } }",
      "rib_hole.csg").model;
  DecomposeOptions alone;
  alone.fallbacks.clear();
  vt::AnalysisTopology t1 = vt::AnalysisTopology::from_design(m);
  const Decomposition first = decompose(m, t1, alone);
  CHECK_FALSE(first.residual.empty());
  CHECK(first.sequence == DecomposeOptions{}.sequence);
  vt::AnalysisTopology t2 = vt::AnalysisTopology::from_design(m);
  t2.set_checking(true);
  const Decomposition d = decompose(m, t2);
  test::require_valid(t2);
  CHECK(d.residual.empty());
  CHECK(d.sequence == DecomposeOptions{}.fallbacks.front());
  check_plans(m, t2, d);
}

TEST_CASE("reasoners/decompose: cuts that meet at an edge of their cell keep every sequence's topology valid", "[reasoners][property]") {
  // Random parts 71000256 (a rib into a wall over a through pocket: the prism pair's two cut
  // pieces meet at an edge of the cell's faces) and 71000244 (four walls and a rib: a column
  // cut's strips likewise). Cut as one sheet, the rest of the cell is pinched at that edge
  // (four of its faces there): split_body's sides refuse such a sheet, and the pieces are cut
  // one by one. Before, the topology was left invalid without a word (checking off).
  const char* parts[] = {
      "multmatrix([[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]) { difference() { union() {"
      " cube(size = [193.84, 34.72, 3.18]);"
      " multmatrix([[1, 0, 0, 86.33], [0, 1, 0, 0], [0, 0, 1, 3.13], [0, 0, 0, 1]]) { cube(size = [7.67, 34.72, 65.99]); }"
      " multmatrix([[1, 0, 0, 12.44], [0, 1, 0, 9.38], [0, 0, 1, 3.18], [0, 0, 0, 1]]) { cube(size = [77.72, 4.33, 7.98]); } }"
      " multmatrix([[1, 0, 0, 65.43], [0, 1, 0, 10.12], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [49.47, 11.09, 5.18]); } } }",
      "multmatrix([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]]) { difference() { union() {"
      " cube(size = [196.31, 117, 3.87]);"
      " multmatrix([[1, 0, 0, 190.04], [0, 1, 0, 0], [0, 0, 1, 3.87], [0, 0, 0, 1]]) { cube(size = [6.27, 117, 30.42]); }"
      " cube(size = [5.39, 117, 69.63]);"
      " multmatrix([[1, 0, 0, 0], [0, 1, 0, 75.11], [0, 0, 1, 3.87], [0, 0, 0, 1]]) { cube(size = [196.31, 7.73, 30.15]); }"
      " multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -16.02], [0, 0, 0, 1]]) { cube(size = [196.31, 7.75, 38.54]); }"
      " multmatrix([[1, 0, 0, 186.78], [0, 1, 0, 3.88], [0, 0, 1, 3.87], [0, 0, 0, 1]]) { cube(size = [6.78, 71.08, 10.98]); } }"
      " multmatrix([[1, 0, 0, 91.25], [0, 1, 0, 60.48], [0, 0, 1, -1], [0, 0, 0, 1]]) { cylinder($fn = 19, h = 5.87, r1 = 8.41, r2 = 8.41); } } }"};
  const DecomposeOptions defaults;
  std::vector<std::vector<std::string>> sequences{defaults.sequence};
  sequences.insert(sequences.end(), defaults.fallbacks.begin(), defaults.fallbacks.end());
  for (const char* csg : parts) {
    const kernel::Model m = kernel::build_model(csg, "part.csg").model;
    for (const auto& seq : sequences) {
      INFO(csg << "\n" << seq.front() << " first");
      DecomposeOptions alone;
      alone.sequence = seq;
      alone.fallbacks.clear();
      vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
      t.set_checking(true);
      const Decomposition d = decompose(m, t, alone);
      test::require_valid(t);
      check_plans(m, t, d);
    }
  }
}

TEST_CASE("reasoners/decompose: a lateral cut through a notch's corner is refused, not made with a spike", "[reasoners][property]") {
  // Random part 101000931 (turned to lie along y): a notch through the plate bites 1 mm into a
  // wall's foot. A thin-sheet pair's lateral cut on the plate's bottom face ran from the
  // wall's side up along the notch's edge and on through the face: split_face left a face
  // whose loop runs back along itself, the cells round it overlapped the notch's faces, and
  // the layers' section at the notch's floor missed edges (the part was refused). The cut
  // passes through a vertex of the face, which split_or_refuse refuses now.
  const kernel::Model m = kernel::build_model(
      "multmatrix([[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]]) { difference() { union() {"
      " cube(size = [148.77, 56.92, 7.59]);"
      " multmatrix([[1, 0, 0, 0], [0, 1, 0, 33.3], [0, 0, 1, 7.59], [0, 0, 0, 1]]) { cube(size = [148.77, 2.65, 20.35]); } }"
      " multmatrix([[1, 0, 0, -1], [0, 1, 0, 27.67], [0, 0, 1, -1], [0, 0, 0, 1]]) { cube(size = [28.92, 6.68, 9.59]); } } }",
      "n.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  t.set_checking(true);
  const Decomposition d = decompose(m, t);
  for (const auto& n : d.notes) UNSCOPED_INFO(n);
  test::require_valid(t);
  CHECK(d.residual.empty());
  check_plans(m, t, d);
  // Every face's loops turn at every vertex: no edge runs back along the one before it.
  for (vt::AFaceId f : t.faces())
    for (const vt::ALoop& l : t.face(f).loops)
      for (std::size_t i = 0; i < l.edges.size(); ++i) {
        auto a = t.edge(l.edges[i].edge).polyline, b = t.edge(l.edges[(i + 1) % l.edges.size()].edge).polyline;
        if (l.edges[i].sense == kernel::Sense::Reversed) std::reverse(a.begin(), a.end());
        if (l.edges[(i + 1) % l.edges.size()].sense == kernel::Sense::Reversed) std::reverse(b.begin(), b.end());
        const kernel::Vec3 back = kernel::normalized(a[a.size() - 2] - a.back()), on = kernel::normalized(b[1] - b.front());
        INFO("face " << f.value() << ", edges " << l.edges[i].edge.value() << " and " << l.edges[(i + 1) % l.edges.size()].edge.value());
        CHECK(kernel::dot(back, on) < 1 - 1e-9);
      }
}

TEST_CASE("reasoners/decompose: every corpus model decomposes into valid cells", "[reasoners][property]") {
  for (const test::CorpusModel& cm : test::corpus()) {
    INFO("model " << cm.name);
    const kernel::Model m = test::build_corpus_model(cm);
    vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
    t.set_checking(true);  // every VT operator checks the topology it leaves
    const Decomposition d = decompose(m, t);
    test::require_valid(t);
    check_plans(m, t, d);
    CHECK(d.sweeps.size() + d.residual.size() == t.bodies().size());
    WARN(cm.name << ": " << d.sweeps.size() << " swept cells, " << d.residual.size() << " residual");
    for (const auto& n : d.notes) WARN(cm.name << ": " << n);
  }
}

TEST_CASE("reasoners/decompose: the decomposition and its strategies persist in the CDS", "[reasoners][unit]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  vt::Cds cds = vt::make_cds(m, "hash");
  vt::store_analysis(cds, m, t);
  store_strategies(cds, d, available_reasoners());
  const auto violations = vt::check_valid(cds);
  for (const auto& v : violations) UNSCOPED_INFO(v);
  REQUIRE(violations.empty());
  CHECK(cds.reasoners == available_reasoners());
  int sweeps = 0;
  for (const vt::RecipeRow& r : cds.recipe)
    if (r.key == "strategy" && std::get<std::string>(r.value) == "sweep") ++sweeps;
  CHECK(sweeps == 3);
  const vt::AnalysisTopology back = vt::load_analysis(cds);
  test::require_valid(back);
  CHECK(back.bodies() == t.bodies());
  // load_sweeps reads the sweeps back, in analysis ids.
  CHECK(load_sweeps(cds) == d.sweeps);
  // A sweep row that names no face is refused, naming the cell.
  for (vt::RecipeRow& r : cds.recipe)
    if (r.key == "source") r.value = std::string("99999");
  CHECK_THROWS_WITH(load_sweeps(cds), Catch::Contains("entity 99999 is not an analysis face"));
}

TEST_CASE("reasoners/decompose: the decomposition holds over the parameter ranges", "[reasoners][property]") {
  for (const test::CorpusModel& cm : test::corpus()) {
    const kernel::Model base = test::build_corpus_model(cm);
    vt::AnalysisTopology tb = vt::AnalysisTopology::from_design(base);
    const Decomposition db = decompose(base, tb);
    for (const io::ModelParameter& p : io::read_parameters(cm.scad))
      for (const std::string& value : test::range_samples(p)) {
        INFO("model " << cm.name << " -D " << p.name << "=" << value);
        const kernel::Model m = test::build_corpus_model(cm, {{p.name, value}});
        vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
        t.set_checking(true);
        const Decomposition d = decompose(m, t);
        check_plans(m, t, d);
        // Where the design topology is unchanged, so is what the reasoners can claim: the
        // residual count. (The number of cells may differ: pairs are taken largest overlap
        // first, and a change of proportions can change which wall of a box takes a corner.
        // Keeping the cells themselves across a change is the update's job, §4, not a fresh
        // decomposition's.)
        if (m.num_faces() == base.num_faces() && m.num_edges() == base.num_edges())
          CHECK(d.residual.size() == db.residual.size());
      }
  }
}

namespace {

/// t carried onto the variant by index (vt/carry_forward.h); its replay must succeed.
vt::CarriedTopology carried_onto(const vt::AnalysisTopology& t, const kernel::Model& variant) {
  Expected<vt::CarriedTopology> carried = vt::carry_forward(t, variant, {}, model_tolerance(variant));
  INFO(carried.error().message);
  REQUIRE(carried);
  return std::move(carried).value();
}

/// continue_decomposition with the stored sequence alone; it must succeed.
Decomposition continued(const kernel::Model& variant, const vt::AnalysisTopology& before, vt::CarriedTopology& k,
                        const std::vector<SweepPlan>& stored, const std::vector<std::string>& sequence) {
  DecomposeOptions options;
  options.fallbacks.clear();
  options.sequence = sequence;
  Expected<Decomposition> again = continue_decomposition(variant, before, k, stored, options);
  INFO(again.error().message);
  REQUIRE(again);
  return std::move(again).value();
}

}  // namespace

TEST_CASE("reasoners/decompose: the L-bracket's decomposition carried onto a thicker upright keeps its plans, re-measured",
          "[reasoners][update]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  REQUIRE(d.sweeps.size() == 3);
  const kernel::Model thicker =
      kernel::build_model("union() { cube(size = [100, 40, 5]); cube(size = [6, 40, 80]); }", "l6.csg").model;
  vt::CarriedTopology k = carried_onto(t, thicker);
  const Decomposition c = continued(thicker, t, k, d.sweeps, d.sequence);
  REQUIRE(c.sweeps.size() == 3);
  CHECK(c.residual.empty());
  check_plans(thicker, k.topology, c);
  // The same cells and faces; the upright's sheet is 6 thick now, the base's 5 as before.
  std::vector<double> lengths;
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(c.sweeps[i].cell == d.sweeps[i].cell);
    CHECK(c.sweeps[i].source == d.sweeps[i].source);
    CHECK(c.sweeps[i].walls == d.sweeps[i].walls);
    lengths.push_back(c.sweeps[i].length);
  }
  std::sort(lengths.begin(), lengths.end());
  CHECK(lengths[0] == Approx(5));
  CHECK(std::count_if(lengths.begin(), lengths.end(), [](double x) { return std::abs(x - 6) < 1e-9; }) >= 1);
}

TEST_CASE("reasoners/decompose: a stored cell the carry did not make whole is decomposed again", "[reasoners][update]") {
  // The L-bracket carried onto itself, but one cell left out of what was carried (as when the
  // split that made it was skipped): that cell has no stored plan to stand on, the reasoners
  // decompose it again (§4.4), and the other two keep their plans as stored.
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  REQUIRE(d.sweeps.size() == 3);
  vt::CarriedTopology k = carried_onto(t, m);
  const vt::ABodyId lost = d.sweeps[0].cell;
  k.ids[3].erase(lost.value());
  const Decomposition c = continued(m, t, k, d.sweeps, d.sequence);
  CHECK(c.residual.empty());
  REQUIRE(c.sweeps.size() == 3);
  check_plans(m, k.topology, c);
  CHECK(std::find(c.notes.begin(), c.notes.end(),
                  "stored cell " + std::to_string(lost.value()) + " is not carried whole; decomposed again") != c.notes.end());
  for (std::size_t i = 1; i < 3; ++i)
    CHECK(std::any_of(c.sweeps.begin(), c.sweeps.end(), [&](const SweepPlan& s) { return s == d.sweeps[i]; }));
  CHECK(std::any_of(c.sweeps.begin(), c.sweeps.end(), [&](const SweepPlan& s) { return s.cell == lost; }));
}
