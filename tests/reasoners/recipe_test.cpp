// SPDX-License-Identifier: AGPL-3.0-or-later
// The meshing recipe on decomposed parts: the interval problem is feasible, every constraint
// holds, sheets get their layers through the thickness, and mapped walls match.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/openscad.h"
#include "kernel/build_model.h"
#include "reasoners/decompose.h"
#include "reasoners/recipe.h"
#include "tests/support/corpus.h"
#include "tests/support/test_paths.h"
#include "tests/support/vt_fixtures.h"
#include "vt/translator.h"

using namespace vtm;
using namespace vtm::reasoners;

TEST_CASE("reasoners/recipe: the L-bracket's divisions", "[reasoners][golden]") {
  const kernel::Model m = kernel::build_model(test::kLBracketCsg, "l.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  const auto r = make_recipe(m, t, d, {.size = 2.5, .min_layers = 2, .intervals = {}, .fixed_divisions = {}, .fixed_bands = {}});
  REQUIRE(r.has_value());
  CHECK(check_solution(r.value().problem, r.value().solution.divisions).empty());
  // Thickness 5 at size 2.5: two layers in each sheet.
  for (const Band& b : r.value().bands)
    if (b.to - b.from == Approx(5)) CHECK(b.layers == 2);
  // The 100 mm bottom edge of the base: 95 mm in the sheet -> 38 divisions at 2.5.
  int long_edges = 0;
  for (vt::AEdgeId e : t.edges())
    if (r.value().edge_divisions[e.value()] == 38) ++long_edges;
  CHECK(long_edges >= 4);
}

TEST_CASE("reasoners/recipe: every decomposed corpus model gets a feasible recipe", "[reasoners][property]") {
  for (const test::CorpusModel& cm : test::corpus()) {
    INFO("model " << cm.name);
    const kernel::Model m = test::build_corpus_model(cm);
    vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
    const Decomposition d = decompose(m, t);
    const auto r = make_recipe(m, t, d);
    if (!r) FAIL(r.error().message);
    CHECK(check_solution(r.value().problem, r.value().solution.divisions).empty());
    WARN(cm.name << ": " << r.value().problem.vars.size() << " variables, " << r.value().problem.equalities.size()
                 << " equalities, " << r.value().problem.even_sums.size() << " even sums, status "
                 << r.value().solution.solver_status << ", " << r.value().solution.stats.seconds << " s");
  }
}

TEST_CASE("reasoners/recipe: every loop of a paved face with holes gets >= 6 divisions", "[reasoners][unit]") {
  // A plate with a 3 x 3 square hole at the default size (10.3): one division a side would
  // give the hole a ring of 4 nodes, which the quad mesher cannot pave around.
  const kernel::Model m = kernel::build_model(
                              "difference() { cube(size = [400, 100, 3]);"
                              " multmatrix([[1,0,0,100],[0,1,0,50],[0,0,1,-1],[0,0,0,1]]) { cube(size = [3, 3, 5]); } }",
                              "plate.csg")
                              .model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  const auto r = make_recipe(m, t, d);
  REQUIRE(r.has_value());
  CHECK(check_solution(r.value().problem, r.value().solution.divisions).empty());
  int holed = 0;
  for (vt::AFaceId f : r.value().paved) {
    if (t.face(f).loops.size() < 2) continue;
    ++holed;
    for (const vt::ALoop& l : t.face(f).loops) {
      int n = 0;
      for (const vt::AOrientedEdge& oe : l.edges) n += r.value().edge_divisions[oe.edge.value()];
      CHECK(n >= 6);
    }
  }
  CHECK(holed == 2);  // the plate's top and bottom
}

// ---- The update's recipe (paper §5.1): fixed divisions and bands of kept cells ----------

namespace {

struct Solved {
  kernel::Model m;
  vt::AnalysisTopology t;
  Decomposition d;
  Recipe r;
};

/// A corpus model decomposed with its default recipe (box_stiffened: 20 swept cells, six with
/// more than one band, walls shared by cells swept along one axis).
const Solved& solved(const std::string& name) {
  static std::map<std::string, Solved> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  for (const test::CorpusModel& cm : test::corpus()) {
    if (cm.name != name) continue;
    kernel::Model m = test::build_corpus_model(cm);
    vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
    Decomposition d = decompose(m, t);
    auto r = make_recipe(m, t, d);
    REQUIRE(r.has_value());
    return cache.emplace(name, Solved{std::move(m), std::move(t), std::move(d), std::move(r).value()}).first->second;
  }
  FAIL("no corpus model " << name);
  throw;
}

std::map<vt::ABodyId, std::vector<Band>> bands_by_cell(const std::vector<Band>& bands) {
  std::map<vt::ABodyId, std::vector<Band>> out;
  for (const Band& b : bands) out[b.cell].push_back(b);
  return out;
}

/// Every edge (with divisions) and every cell fixed as `r` has them, except the cells in
/// `free_cells` and the edges of their faces.
RecipeOptions frozen(const Solved& s, const std::set<vt::ABodyId>& free_cells) {
  std::set<vt::AEdgeId> free_edges;
  for (vt::ABodyId c : free_cells)
    for (const vt::AOrientedFace& of : s.t.body(c).faces)
      for (const vt::ALoop& l : s.t.face(of.face).loops)
        for (const vt::AOrientedEdge& oe : l.edges) free_edges.insert(oe.edge);
  RecipeOptions o;
  for (vt::AEdgeId e : s.t.edges())
    if (s.r.edge_divisions[e.value()] > 0 && !free_edges.count(e)) o.fixed_divisions[e] = s.r.edge_divisions[e.value()];
  for (const auto& [cell, bands] : bands_by_cell(s.r.bands))
    if (!free_cells.count(cell)) o.fixed_bands[cell] = bands;
  return o;
}

/// Variables of the problem that are not fixed (hard goals before the solve).
int unfixed_variables(const IntervalProblem& p) {
  int n = 0;
  for (const IntervalVariable& v : p.vars) n += !v.fixed;
  return n;
}

}  // namespace

TEST_CASE("reasoners/recipe: everything fixed to a solution gives that solution back", "[reasoners][update]") {
  const Solved& s = solved("box_stiffened");
  const auto r = make_recipe(s.m, s.t, s.d, frozen(s, {}));
  if (!r) FAIL(r.error().message);
  CHECK(r.value().edge_divisions == s.r.edge_divisions);
  CHECK(r.value().bands == s.r.bands);
  CHECK(r.value().paved == s.r.paved);
  CHECK(check_solution(r.value().problem, r.value().solution.divisions).empty());
  // Nothing is left to lp_solve: every class is fixed by a frozen value or by propagation.
  CHECK(r.value().solution.stats.free_classes == 0);
  CHECK(r.value().solution.stats.lp_components == 0);
  CHECK(r.value().solution.stats.columns == 0);
  CHECK(s.r.solution.stats.free_classes > 0);
}

TEST_CASE("reasoners/recipe: all but one cell fixed keeps the kept cells' values exactly", "[reasoners][update]") {
  const Solved& s = solved("box_stiffened");
  const IntervalStats& full = s.r.solution.stats;
  for (const SweepPlan& free : s.d.sweeps) {
    INFO("free cell " << free.cell.value());
    const RecipeOptions o = frozen(s, {free.cell});
    const auto r = make_recipe(s.m, s.t, s.d, o);
    if (!r) FAIL(r.error().message);
    CHECK(check_solution(r.value().problem, r.value().solution.divisions).empty());
    for (const auto& [e, n] : o.fixed_divisions) CHECK(r.value().edge_divisions[e.value()] == n);
    const auto bands = bands_by_cell(r.value().bands);
    for (const auto& [cell, fixed] : o.fixed_bands) CHECK(bands.at(cell) == fixed);
    // The solver sees the free region only: no more free classes than the variables left
    // unfixed (the free cell's edges and bands, its faces' across layers), fewer than in the
    // whole problem, and no larger integer programs.
    const IntervalStats& local = r.value().solution.stats;
    CHECK(local.variables == full.variables);
    CHECK(local.free_classes <= unfixed_variables(r.value().problem));
    CHECK(local.free_classes < full.free_classes);
    CHECK(local.columns <= full.columns);
    CHECK(local.rows <= full.rows);
  }
}

TEST_CASE("reasoners/recipe: a fixed value against a sweep's equality names both edges", "[reasoners][update]") {
  const Solved& s = solved("box_stiffened");
  // A source edge and its twin on the target: equal divisions. Fix them one apart.
  const SideEquality* twin = nullptr;
  for (const SideEquality& eq : s.r.problem.equalities)
    if (eq.reason.find("= target edge") != std::string::npos && eq.a.size() == 1 && eq.b.size() == 1 && eq.a != eq.b) {
      twin = &eq;
      break;
    }
  REQUIRE(twin);
  auto edge_of = [&](int var) {
    const std::string& name = s.r.problem.vars[static_cast<std::size_t>(var)].name;
    REQUIRE(name.rfind("edge ", 0) == 0);
    return vt::AEdgeId(static_cast<std::uint32_t>(std::stoul(name.substr(5))));
  };
  const vt::AEdgeId a = edge_of(twin->a[0]), b = edge_of(twin->b[0]);
  RecipeOptions o;
  o.fixed_divisions[a] = s.r.edge_divisions[a.value()];
  o.fixed_divisions[b] = s.r.edge_divisions[b.value()] + 1;
  const auto r = make_recipe(s.m, s.t, s.d, o);
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().code == "fixed_conflict");
  const auto c = fixed_conflict(r.error());
  REQUIRE(c);
  CHECK(c->edges == std::vector<vt::AEdgeId>{std::min(a, b), std::max(a, b)});
  CHECK(c->cells.empty());
  CHECK(r.error().message.find("edge " + std::to_string(a.value())) != std::string::npos);
  // The same values unfixed by one: no conflict.
  o.fixed_divisions[b] = s.r.edge_divisions[b.value()];
  CHECK(make_recipe(s.m, s.t, s.d, o).has_value());
}

TEST_CASE("reasoners/recipe: fixed layers against a fixed climbing edge name the cell and the edge", "[reasoners][update]") {
  const Solved& s = solved("box_stiffened");
  RecipeOptions o = frozen(s, {});
  // One band more in the first cell: its climbing edges, fixed, no longer add up.
  auto& bands = o.fixed_bands.begin()->second;
  const vt::ABodyId cell = o.fixed_bands.begin()->first;
  bands.front().layers += 1;
  const auto r = make_recipe(s.m, s.t, s.d, o);
  REQUIRE_FALSE(r.has_value());
  const auto c = fixed_conflict(r.error());
  REQUIRE(c);
  CHECK(std::find(c->cells.begin(), c->cells.end(), cell) != c->cells.end());
  CHECK_FALSE(c->edges.empty());
}

TEST_CASE("reasoners/recipe: a kept cell whose walls no longer fit its fixed bands is named", "[reasoners][update]") {
  const Solved& s = solved("box_stiffened");
  // Its walls make several levels; fixed as one band, the cell's band structure changed.
  RecipeOptions o = frozen(s, {});
  vt::ABodyId cell;
  for (auto& [c, bands] : o.fixed_bands) {
    if (bands.size() < 2) continue;
    int layers = 0;
    for (const Band& b : bands) layers += b.layers;
    bands = {Band{c, bands.front().from, bands.back().to, layers}};
    cell = c;
    break;
  }
  REQUIRE(cell.valid());
  const auto r = make_recipe(s.m, s.t, s.d, o);
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().code == "fixed_conflict");
  CHECK(r.error().entities == std::vector<std::string>{"cell " + std::to_string(cell.value())});
  CHECK(r.error().message.find("inside a fixed band") != std::string::npos);

  // A cell fixed with another length than it has now (its source or target moved).
  o = frozen(s, {});
  auto& first = o.fixed_bands.begin()->second;
  first.back().to += 1;
  const auto longer = make_recipe(s.m, s.t, s.d, o);
  REQUIRE_FALSE(longer.has_value());
  CHECK(longer.error().entities == std::vector<std::string>{"cell " + std::to_string(o.fixed_bands.begin()->first.value())});

  // A fixed cell the decomposition does not sweep.
  o = frozen(s, {});
  const vt::ABodyId stray(static_cast<std::uint32_t>(s.t.body_count() + 5));
  o.fixed_bands[stray] = {Band{stray, 0, 1, 1}};
  const auto unswept = make_recipe(s.m, s.t, s.d, o);
  REQUIRE_FALSE(unswept.has_value());
  CHECK(fixed_conflict(unswept.error())->cells == std::vector<vt::ABodyId>{stray});
}

TEST_CASE("reasoners/recipe: a kept cell's extra level reaches its neighbours", "[reasoners][update]") {
  const Solved& s = solved("box_stiffened");
  // Split a band of one kept cell in two: the new level must reach the cells swept along the
  // same axis that share a wall with it there. A kept neighbour then has a level inside one of
  // its fixed bands (a conflict naming the neighbour, not the cell); a free neighbour takes the
  // level and the split cell keeps its bands exactly.
  int named_neighbours = 0, followed = 0;
  for (const auto& [cell, bands] : bands_by_cell(s.r.bands)) {
    INFO("split cell " << cell.value());
    RecipeOptions o = frozen(s, {});
    auto& split = o.fixed_bands[cell];
    const Band b = split.front();
    if (b.layers < 2) continue;
    const double mid = 0.5 * (b.from + b.to);  // the layers as they were: its edges still fit
    split.front() = Band{cell, b.from, mid, b.layers / 2};
    split.insert(split.begin() + 1, Band{cell, mid, b.to, b.layers - b.layers / 2});
    const auto r = make_recipe(s.m, s.t, s.d, o);
    if (r) {  // no cell shares a wall with it there: its bands come out split
      CHECK(bands_by_cell(r.value().bands).at(cell) == split);
      continue;
    }
    const auto c = fixed_conflict(r.error());
    REQUIRE(c);
    CHECK(c->edges.empty());
    CHECK(std::find(c->cells.begin(), c->cells.end(), cell) == c->cells.end());
    if (c->cells.empty()) continue;
    ++named_neighbours;
    // Free the neighbours named, and grow the free region by what the next conflicts name
    // (as the update does): the split level goes into the neighbours instead.
    std::set<vt::ABodyId> region(c->cells.begin(), c->cells.end());
    const std::set<vt::ABodyId> neighbours = region;
    std::optional<Expected<Recipe>> r2;
    for (int round = 0; round < 10; ++round) {
      RecipeOptions o2 = frozen(s, region);
      o2.fixed_bands[cell] = split;
      r2 = make_recipe(s.m, s.t, s.d, o2);
      if (r2->has_value()) break;
      const auto more = fixed_conflict(r2->error());
      REQUIRE(more);
      INFO(r2->error().message);
      REQUIRE(std::find(more->cells.begin(), more->cells.end(), cell) == more->cells.end());
      const std::size_t before = region.size();
      region.insert(more->cells.begin(), more->cells.end());
      for (vt::AEdgeId e : more->edges)
        for (vt::AFaceId f : s.t.faces_of(e))
          for (vt::ABodyId b : s.t.face(f).cells)
            if (b.valid() && b != cell) region.insert(b);
      REQUIRE(region.size() > before);
    }
    REQUIRE(r2);
    if (!r2->has_value()) FAIL(r2->error().message);
    const Recipe& grown = r2->value();
    CHECK(bands_by_cell(grown.bands).at(cell) == split);
    CHECK(check_solution(grown.problem, grown.solution.divisions).empty());
    for (vt::ABodyId n : neighbours) CHECK(bands_by_cell(grown.bands).at(n).size() > bands_by_cell(s.r.bands).at(n).size());
    ++followed;
  }
  WARN("split cells whose neighbours were named: " << named_neighbours);
  CHECK(named_neighbours > 0);
  CHECK(followed == named_neighbours);
}

TEST_CASE("reasoners/recipe: a given size sets the goals, whatever the bounding box", "[reasoners][update]") {
  const Solved& s = solved("box_stiffened");
  const double size = 3.7;
  const auto r = make_recipe(s.m, s.t, s.d, {.size = size, .min_layers = 2, .intervals = {}, .fixed_divisions = {}, .fixed_bands = {}});
  REQUIRE(r.has_value());
  CHECK(r.value().size == size);
  for (const IntervalVariable& v : r.value().problem.vars) {
    INFO(v.name);
    CHECK(v.goal == Approx(std::max(v.length / size, 1e-3)).epsilon(1e-12));
  }
}

TEST_CASE("reasoners/recipe: a paved loop of fixed and free edges that cannot be even names its fixed edges", "[reasoners][update]") {
  const Solved& s = solved("box_stiffened");
  const IntervalProblem& p = s.r.problem;
  auto edge_of = [&](int var) {
    return vt::AEdgeId(static_cast<std::uint32_t>(std::stoul(p.vars[static_cast<std::size_t>(var)].name.substr(5))));
  };
  // A paved loop with an edge e whose twin on the target is e': e left free, e' fixed, every
  // other edge of the loop fixed, one of them one division more than before. e must equal e',
  // so the loop's sum is odd.
  for (const EvenSum& loop : p.even_sums) {
    int e = -1, twin = -1;
    for (int v : loop.vars)
      for (const SideEquality& eq : p.equalities)
        if (e < 0 && eq.a.size() == 1 && eq.b.size() == 1 && eq.a[0] == v && eq.b[0] != v &&
            eq.reason.find("= target edge") != std::string::npos)
          e = v, twin = eq.b[0];
    if (e < 0 || std::count(loop.vars.begin(), loop.vars.end(), e) != 1) continue;
    const auto bumped = std::find_if(loop.vars.begin(), loop.vars.end(), [&](int v) { return v != e; });
    if (bumped == loop.vars.end()) continue;
    RecipeOptions o;
    for (int v : loop.vars)
      if (v != e) o.fixed_divisions[edge_of(v)] = s.r.edge_divisions[edge_of(v).value()];
    o.fixed_divisions[edge_of(twin)] = s.r.edge_divisions[edge_of(twin).value()];
    o.fixed_divisions[edge_of(*bumped)] += 1;
    INFO(loop.reason << ", free edge " << edge_of(e).value() << ", one more in edge " << edge_of(*bumped).value());
    const auto r = make_recipe(s.m, s.t, s.d, o);
    REQUIRE_FALSE(r.has_value());
    const auto c = fixed_conflict(r.error());
    REQUIRE(c);
    CHECK(std::binary_search(c->edges.begin(), c->edges.end(), edge_of(*bumped)));
    CHECK_FALSE(std::binary_search(c->edges.begin(), c->edges.end(), edge_of(e)));  // free: not named
    // Without the extra division the same fixed values hold.
    o.fixed_divisions[edge_of(*bumped)] -= 1;
    CHECK(make_recipe(s.m, s.t, s.d, o).has_value());
    return;
  }
  FAIL("no paved loop with a source edge and its twin");
}

// Not in ctest (hidden): the update's integer program against the whole one, on a grid of
// crossing ribs with a hole in every bay (26 cells, 610 variables) and box_stiffened (20 cells),
// at sizes 5 and 1. Run: reasoners_tests "[.bench]". Measured (session 10, loaded machine):
// the solve takes about 0.4-1 ms whatever is fixed; with one cell free the free classes drop
// from 118 to 0-97 (grid; 97 when the plate cell with every hole is the free one) and from 18
// to 0-1 (box_stiffened, whose 30-column MILP disappears); what is left is the reduction's
// linear pass over the whole problem, which dominates.
TEST_CASE("reasoners/recipe: bench of the local problem", "[.bench]") {
  const char* grid =
      "n = 4; pitch = 50; t = 4; rib_h = 20; hole_d = 12; L = (n + 1) * pitch;\n"
      "difference() {\n  union() {\n    cube([L, L, t]);\n"
      "    for (i = [1:n]) translate([i * pitch - t / 2, 0, 0]) cube([t, L, rib_h]);\n"
      "    for (j = [1:n]) translate([0, j * pitch - t / 2, 0]) cube([L, t, rib_h]);\n  }\n"
      "  for (i = [0:n], j = [0:n]) translate([(i + 0.5) * pitch, (j + 0.5) * pitch, -1]) cylinder(h = t + 2, d = hole_d, $fn = 16);\n}\n";
  const test::TempDir dir("vtm-recipe-bench");
  {
    std::ofstream(dir.path() / "grid.scad") << grid;
  }
  for (const std::filesystem::path& file : {dir.path() / "grid.scad", test::models_dir() / "box_stiffened.scad"})
  for (double size : {5.0, 1.0}) {
  const io::ModelSource src = io::load_model(file, {});
  Solved s{kernel::build_model(src.csg_text, file.string()).model, {}, {}, {}};
  s.t = vt::AnalysisTopology::from_design(s.m);
  s.d = decompose(s.m, s.t);
    RecipeOptions base;
    base.size = size;
    auto timed = [&](const RecipeOptions& o) {
      std::vector<double> ts, solve;
      std::optional<Expected<Recipe>> r;
      for (int i = 0; i < 5; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        r = make_recipe(s.m, s.t, s.d, o);
        ts.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (!r->has_value()) FAIL(r->error().message);
        solve.push_back(r->value().solution.stats.seconds);
      }
      std::sort(ts.begin(), ts.end());
      std::sort(solve.begin(), solve.end());
      Recipe out = std::move(*r).value();
      out.solution.stats.seconds = solve[2];  // the median of 5
      return std::pair{std::move(out), ts[2]};
    };
    auto [full, full_s] = timed(base);
    s.r = full;
    auto line = [](const char* what, const Recipe& r, double total) {
      const IntervalStats& st = r.solution.stats;
      return fmt::format("bench {}: {} variables, {} equalities, {} even sums; {} free classes, {} MILP, {} columns, "
                         "{} rows, {} removed; solve {:.3f} ms, make_recipe {:.1f} ms",
                         what, r.problem.vars.size(), r.problem.equalities.size(), r.problem.even_sums.size(),
                         st.free_classes, st.lp_components, st.columns, st.rows, r.solution.removed_constraints.size(),
                         1e3 * st.seconds, 1e3 * total);
    };
    WARN(file.filename().string() << ", size " << size << ", " << s.d.sweeps.size() << " cells\n" << line("all free", full, full_s));
    double worst_solve = 0, sum_solve = 0, sum_total = 0;
    int worst_classes = 0;
    for (const SweepPlan& c : s.d.sweeps) {
      RecipeOptions o = frozen(s, {c.cell});
      o.size = size;
      auto [local, local_s] = timed(o);
      CHECK(check_solution(local.problem, local.solution.divisions).empty());
      worst_solve = std::max(worst_solve, local.solution.stats.seconds);
      worst_classes = std::max(worst_classes, local.solution.stats.free_classes);
      sum_solve += local.solution.stats.seconds, sum_total += local_s;
      if (c.cell == s.d.sweeps.front().cell) WARN(line("one cell free", local, local_s));
    }
    const double n = static_cast<double>(s.d.sweeps.size());
    WARN(fmt::format("bench one cell free, over {} cells: solve mean {:.3f} ms, max {:.3f} ms; make_recipe mean {:.1f} ms; "
                     "free classes max {}",
                     s.d.sweeps.size(), 1e3 * sum_solve / n, 1e3 * worst_solve, 1e3 * sum_total / n, worst_classes));
    RecipeOptions all = frozen(s, {});
    all.size = size;
    auto [fixed, fixed_s] = timed(all);
    CHECK(fixed.edge_divisions == full.edge_divisions);
    WARN(line("all fixed", fixed, fixed_s));
  }
}

TEST_CASE("reasoners/recipe: the edges of a residual cell get divisions (§3.5)", "[reasoners][unit]") {
  // A square pyramid on a plate: the plate's sheet takes the plate, the pyramid and the
  // column under it stay residual.
  const kernel::Model m = kernel::build_model(R"(union() {
  cube(size = [60, 40, 5], center = false);
  multmatrix([[1, 0, 0, 20], [0, 1, 0, 10], [0, 0, 1, 5], [0, 0, 0, 1]]) {
    polyhedron(points = [[0, 0, 0], [20, 0, 0], [20, 20, 0], [0, 20, 0], [10, 10, 15]],
               faces = [[0, 4, 1], [1, 4, 2], [2, 4, 3], [3, 4, 0], [0, 1, 2, 3]], convexity = 1);
  }
})", "plate_pyramid.csg").model;
  vt::AnalysisTopology t = vt::AnalysisTopology::from_design(m);
  const Decomposition d = decompose(m, t);
  REQUIRE(d.residual.size() == 1);
  const auto r = make_recipe(m, t, d, {.size = 2, .min_layers = 2, .intervals = {}, .fixed_divisions = {}, .fixed_bands = {}});
  REQUIRE(r.has_value());
  const vt::Translator tr(m, t);
  for (const vt::AOrientedFace& of : t.body(d.residual[0]).faces)
    for (const vt::ALoop& l : t.face(of.face).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        INFO("edge " << oe.edge.value() << ", length " << tr.edge_length(oe.edge));
        const int n = r.value().edge_divisions[oe.edge.value()];
        CHECK(n >= 1);
        CHECK(std::abs(n - tr.edge_length(oe.edge) / 2) <= 1.0);  // near its length over the size
      }
  CHECK(r.value().attributes(d).residual == d.residual);
}
