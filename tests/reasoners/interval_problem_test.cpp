// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/interval_problem.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "kernel/error.h"
#include "reasoners/lp_solve_backend.h"
#include "tests/support/interval_fixtures.h"

namespace vtm::reasoners {
namespace {

using test::brute_force;
using test::fixed_var;
using test::pick;
using test::random_problem;
using test::thin_wall_grid;
using test::var;

// Solves, requires success and checks every constraint.
IntervalSolution solved(const IntervalProblem& p, const IntervalOptions& o = {}) {
  Expected<IntervalSolution> s = solve_intervals(p, o);
  INFO((s ? std::string() : s.error().message));
  REQUIRE(s.has_value());
  CHECK(check_solution(p, s.value().divisions).empty());
  return s.value();
}

IntervalProblem with_max(IntervalProblem p, int max) {
  for (IntervalVariable& v : p.vars) v.max = max;
  return p;
}

bool has_line(const std::vector<std::string>& lines, std::initializer_list<std::string> parts) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
    return std::all_of(parts.begin(), parts.end(), [&](const std::string& p) { return l.find(p) != std::string::npos; });
  });
}

bool mentions(const std::string& text, std::initializer_list<std::string> parts) {
  return has_line({text}, parts);
}

TEST_CASE("reasoners/interval_problem: toolchain case gives (4, 6, 4) reduced and unreduced",
          "[reasoners][unit]") {
  IntervalProblem p;
  p.vars = {var("x1", 3.2), var("x2", 5.6), var("x3", 4.1)};
  p.equalities = {{{0}, {2}, "map F1"}};
  p.even_sums = {{{0, 1, 2}, "pave F2"}};
  const IntervalSolution s = solved(p);
  CHECK(s.divisions == std::vector<int>{4, 6, 4});
  CHECK(s.solver_status == "optimal");
  CHECK(s.objective == Approx(0.8 / 3.2 + 0.4 / 5.6 + 0.1 / 4.1));
  CHECK(s.stats.classes == 2);
  const IntervalSolution u = solved(p, {.reduce = false});
  CHECK(u.divisions == s.divisions);
  CHECK(u.objective == Approx(s.objective));
}

TEST_CASE("reasoners/interval_problem: mapped face with chains on opposite sides", "[reasoners][unit]") {
  //   +--- c (5.1) ---+        sides: bottom a + b, top c; left d, right e
  //   d               e        mapped: a + b = c, d = e
  //   +- a 2.4 + b 3.3+
  IntervalProblem p;
  p.vars = {var("a", 2.4), var("b", 3.3), var("c", 5.1), var("d", 2.2), var("e", 2.9)};
  p.equalities = {{{0, 1}, {2}, "F1 bottom/top"}, {{3}, {4}, "F1 left/right"}};
  const IntervalSolution s = solved(p);
  CHECK(s.objective == Approx(solved(with_max(p, 9)).objective));
  CHECK(s.divisions[0] + s.divisions[1] == s.divisions[2]);
  CHECK(s.divisions[3] == s.divisions[4]);
  CHECK(s.objective == Approx(brute_force(with_max(p, 9))));
  CHECK(s.components == 2);
  CHECK(s.solver_status == "optimal");
}

TEST_CASE("reasoners/interval_problem: sweep source and target match, layers are hard", "[reasoners][unit]") {
  // A sweep of a 4-sided source (s0..s3) to its target (t0..t3) through 3 hard layers on the
  // four wall edges w0..w3; the walls are mapped, so source and target edges pair up.
  IntervalProblem p;
  const double goals[4] = {4.2, 2.6, 4.4, 2.5};
  for (int i = 0; i < 4; ++i) p.vars.push_back(var("s" + std::to_string(i), goals[i]));
  for (int i = 0; i < 4; ++i) p.vars.push_back(var("t" + std::to_string(i), goals[i] + 0.3));
  for (int i = 0; i < 4; ++i) p.vars.push_back(fixed_var("w" + std::to_string(i), 3));
  for (int i = 0; i < 4; ++i) {
    p.equalities.push_back({{i}, {4 + i}, "wall " + std::to_string(i) + " source/target"});
    p.equalities.push_back({{8 + i}, {8 + (i + 1) % 4}, "wall " + std::to_string(i) + " sides"});
  }
  p.equalities.push_back({{0}, {2}, "source mapped"});
  p.equalities.push_back({{1}, {3}, "source mapped"});
  const IntervalSolution s = solved(p);
  for (int i = 0; i < 4; ++i) CHECK(s.divisions[i] == s.divisions[4 + i]);
  for (int i = 8; i < 12; ++i) CHECK(s.divisions[i] == 3);
  CHECK(s.divisions[0] == 4);  // goals 4.2, 4.4, 4.5, 4.7 (weights 1/g)
  CHECK(s.divisions[1] == 3);  // goals 2.6, 2.5, 2.9, 2.8
  CHECK(has_line(s.removed_constraints, {"wall 3 sides", "redundant", "wall 0 sides"}));
}

TEST_CASE("reasoners/interval_problem: a hard goal propagates through equalities", "[reasoners][unit]") {
  // §5.1: the interface edge i is frozen at 7; i = a, a + b = c, c is frozen at 10 -> b = 3.
  IntervalProblem p;
  p.vars = {fixed_var("i", 7), var("a", 4.0), var("b", 6.0), fixed_var("c", 10), var("d", 2.5)};
  p.equalities = {{{0}, {1}, "interface"}, {{1, 2}, {3}, "F2 sides"}, {{2}, {4}, "F3 sides"}};
  const IntervalSolution s = solved(p);
  CHECK(s.divisions == std::vector<int>{7, 7, 3, 10, 3});
  CHECK(s.stats.free_classes == 0);
  CHECK(s.components == 0);
  CHECK(solved(p, {.reduce = false}).divisions == s.divisions);
}

TEST_CASE("reasoners/interval_problem: contradictions name their constraints", "[reasoners][unit]") {
  SECTION("two hard goals made equal") {
    IntervalProblem p;
    p.vars = {fixed_var("top", 3), var("mid", 3), fixed_var("bottom", 4), var("other", 2)};
    p.equalities = {{{0}, {1}, "map F1"}, {{3}, {3}, "trivial"}, {{1}, {2}, "map F2"}};
    const auto s = solve_intervals(p);
    REQUIRE_FALSE(s.has_value());
    CHECK(s.error().code == "infeasible");
    CHECK(mentions(s.error().message, {"map F1", "map F2", "top = 3", "bottom = 4"}));
    CHECK_FALSE(mentions(s.error().message, {"trivial"}));
    CHECK(s.error().entities == std::vector<std::string>{"top", "mid", "bottom"});
  }
  SECTION("a chain longer than the side allows") {
    IntervalProblem p;
    p.vars = {fixed_var("a", 5), fixed_var("b", 5), var("c", 6)};
    p.vars[2].max = 8;
    p.equalities = {{{0, 1}, {2}, "F4 bottom/top"}};
    const auto s = solve_intervals(p);
    REQUIRE_FALSE(s.has_value());
    CHECK(mentions(s.error().message, {"F4 bottom/top", "a = 5", "b = 5", "c in [1, 8]"}));
  }
  SECTION("loops whose parities disagree") {
    IntervalProblem p;
    p.vars = {var("a", 2), var("b", 2), var("c", 2), fixed_var("d", 1), var("e", 3)};
    p.even_sums = {{{0, 1}, "L1"}, {{1, 2}, "L2"}, {{4, 4}, "L3"}, {{0, 2, 3}, "L4"}};
    const auto s = solve_intervals(p);
    REQUIRE_FALSE(s.has_value());
    CHECK(mentions(s.error().message, {"L1", "L2", "L4", "d = 1"}));
    CHECK_FALSE(mentions(s.error().message, {"L3"}));
  }
  SECTION("equalities with no integer solution") {
    IntervalProblem p;
    p.vars = {var("a", 2), var("b", 2), fixed_var("c", 5)};
    p.equalities = {{{0, 0}, {1}, "double"}, {{0, 1}, {2}, "sum"}};  // 2a = b, a + b = 5
    const auto s = solve_intervals(p);
    REQUIRE_FALSE(s.has_value());
    CHECK(mentions(s.error().message, {"double", "sum", "c = 5"}));
  }
  IntervalProblem below;
  below.vars = {var("z", 1)};
  below.vars[0].fixed = 0;  // below min 1
  CHECK(mentions(solve_intervals(below).error().message, {"z = 0", "z in [1, 1048576]"}));
}

TEST_CASE("reasoners/interval_problem: redundant constraints are removed and reported", "[reasoners][unit]") {
  IntervalProblem p;
  p.vars = {var("a", 2.2), var("b", 3.1), var("c", 5.4), var("d", 4.9), var("e", 3), var("f", 3.4)};
  p.equalities = {{{4}, {5}, "ring 1"},    {{0, 1}, {2}, "F1"},    {{2}, {3}, "F2"},
                  {{0, 1}, {3}, "F3"},     {{5}, {4}, "ring 2"}, {{0, 1, 4}, {3, 5}, "F4"}};
  p.even_sums = {{{0, 0, 4, 5}, "loop twice"}, {{2, 3}, "loop cd"}};
  const IntervalSolution s = solved(p);
  CHECK(s.removed_constraints.size() == 5);
  CHECK(has_line(s.removed_constraints, {"equality 3 'F3'", "redundant", "F1", "F2"}));
  CHECK(has_line(s.removed_constraints, {"equality 4 'ring 2'", "implied by equality 0 'ring 1'"}));
  CHECK(has_line(s.removed_constraints, {"equality 5 'F4'", "F1", "F2", "ring 1"}));
  CHECK(has_line(s.removed_constraints, {"even sum 0 'loop twice'", "ring 1"}));
  CHECK(has_line(s.removed_constraints, {"even sum 1 'loop cd'", "implied by equality 2 'F2'"}));
  const IntervalSolution u = solved(p, {.reduce = false});
  CHECK(u.objective == Approx(s.objective).margin(1e-5));
}

TEST_CASE("reasoners/interval_problem: paved loops get even sums", "[reasoners][unit]") {
  IntervalProblem p;  // a paved 4-edge face next to a paved triangle sharing edge e2
  p.vars = {var("e0", 3.2), var("e1", 3.2), var("e2", 3.2), var("e3", 3.2), var("e4", 2.6), var("e5", 1.4)};
  p.even_sums = {{{0, 1, 2, 3}, "quad face"}, {{2, 4, 5}, "triangle face"}};
  const IntervalSolution s = solved(p);
  CHECK((s.divisions[0] + s.divisions[1] + s.divisions[2] + s.divisions[3]) % 2 == 0);
  CHECK((s.divisions[2] + s.divisions[4] + s.divisions[5]) % 2 == 0);
  CHECK(s.objective == Approx(brute_force(with_max(p, 7))).margin(1e-6));
  IntervalProblem single;  // one curve whose loop is itself: the nearest even value
  single.vars = {var("ring", 4.9)};
  single.even_sums = {{{0}, "ring face"}};
  CHECK(solved(single).divisions == std::vector<int>{4});
  CHECK(solved(single).stats.closed_form == 1);
}

TEST_CASE("reasoners/interval_problem: check_solution names each violation", "[reasoners][unit]") {
  IntervalProblem p;
  p.vars = {var("a", 2), fixed_var("b", 3), var("c", 2)};
  p.vars[2].max = 4;
  p.equalities = {{{0}, {1}, "F1"}};
  p.even_sums = {{{0, 2}, "L1"}};
  const auto v = check_solution(p, {2, 2, 5});
  CHECK(v.size() == 3);
  CHECK(has_line(v, {"'c'", "5", "outside [1, 4]"}));
  CHECK(has_line(v, {"'b'", "hard goal 3"}));
  CHECK_FALSE(has_line(v, {"equality 0 'F1'"}));  // 2 = 2 holds
  CHECK(has_line(check_solution(p, {4, 3, 3}), {"equality 0 'F1': a = b does not hold: 4 != 3"}));
  CHECK(has_line(v, {"even sum 0 'L1': a + c even", "7"}));
  CHECK(check_solution(p, {3, 3, 3}).size() == 0);
  CHECK(check_solution(p, {1, 2}).size() == 1);
  CHECK_THROWS_AS(solve_intervals({{var("bad", 0)}, {}, {}}), ContractError);
}

TEST_CASE("reasoners/interval_problem: reduced = unreduced = brute force on small random problems",
          "[reasoners][property]") {
  const std::uint64_t seed = 20240611;
  std::mt19937_64 rng(seed);
  int feasible = 0;
  for (int iteration = 0; iteration < 300; ++iteration) {
    const IntervalProblem p = random_problem(rng, pick(rng, 2, 5), 7);
    INFO("seed " << seed << ", iteration " << iteration);
    const auto r = solve_intervals(p);
    const auto u = solve_intervals(p, {.reduce = false});
    const double best = brute_force(p);
    REQUIRE(r.has_value() == (best >= 0));
    REQUIRE(u.has_value() == (best >= 0));
    if (!r) continue;
    ++feasible;
    CHECK(check_solution(p, r.value().divisions).empty());
    CHECK(check_solution(p, u.value().divisions).empty());
    CHECK(r.value().objective == Approx(best).margin(1e-5));
    CHECK(u.value().objective == Approx(best).margin(1e-5));
  }
  CHECK(feasible > 100);
}

TEST_CASE("reasoners/interval_problem: reduced = unreduced on larger random problems", "[reasoners][property]") {
  const std::uint64_t seed = 77;
  std::mt19937_64 rng(seed);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const IntervalProblem p = random_problem(rng, pick(rng, 10, 40), 1 << 20);
    INFO("seed " << seed << ", iteration " << iteration);
    const auto r = solve_intervals(p);
    const auto u = solve_intervals(p, {.reduce = false});
    REQUIRE(r.has_value() == u.has_value());
    if (!r) continue;
    CHECK(check_solution(p, r.value().divisions).empty());
    CHECK(r.value().objective == Approx(u.value().objective).margin(1e-5));
  }
}

TEST_CASE("reasoners/interval_problem: parity split = unreduced on small thin-walled grids", "[reasoners][property]") {
  const std::uint64_t seed = 31;
  std::mt19937_64 rng(seed);
  int split = 0;
  for (int iteration = 0; iteration < 25; ++iteration) {
    const IntervalProblem p = thin_wall_grid(rng, pick(rng, 1, 3), pick(rng, 2, 3), 40);
    INFO("seed " << seed << ", iteration " << iteration << ", " << p.vars.size() << " curves");
    const IntervalSolution r = solved(p);
    const IntervalSolution u = solved(p, {.reduce = false});
    CHECK(r.objective == Approx(u.objective).margin(1e-5));
    CHECK(r.solver_status == "optimal");
    split += r.stats.split_parts > 0 ? 1 : 0;
  }
  CHECK(split > 5);
}

TEST_CASE("reasoners/interval_problem: parity split with a general master, and no split", "[reasoners][unit]") {
  SECTION("a curve in three loops: its flip changes three parities (not a T-join)") {
    IntervalProblem p;
    p.vars = {var("x", 3.4), var("y1", 2.5), var("y2", 4.5), var("y3", 1.5), var("z", 2.2), var("w", 4.4)};
    p.equalities = {{{4, 4}, {5}, "w doubles z"}};
    p.even_sums = {{{0, 1}, "L1"}, {{0, 2}, "L2"}, {{0, 3, 4}, "L3"}};
    const IntervalSolution s = solved(with_max(p, 7));
    CHECK(s.stats.split_parts == 5);
    CHECK(s.objective == Approx(brute_force(with_max(p, 7))).margin(1e-6));
  }
  SECTION("a part with four independent parities is solved as one model") {
    IntervalProblem p;
    p.vars = {var("a", 1.5), var("b", 2.5), var("c", 1.5), var("d", 2.5), var("e", 7.5), var("f", 3.5)};
    p.equalities = {{{0, 1, 2, 3}, {4}, "F1"}};
    p.even_sums = {{{0, 5}, "L1"}, {{1, 5}, "L2"}, {{2, 5}, "L3"}, {{3, 5}, "L4"}};
    const IntervalSolution s = solved(with_max(p, 8));
    CHECK(s.stats.split_parts == 0);
    CHECK(s.objective == Approx(brute_force(with_max(p, 8))).margin(1e-6));
  }
}

// Refuses every integer solve that is not a fallback step, as if each timed out.
class NoIntegerSolution final : public IpSolver {
 public:
  IpResult solve(const IpModel& m, const IpLimits& l) const override {
    if (!l.relax_integers && !l.break_at_first) return {IpStatus::NoSolution, {}, 0, 0, "refused"};
    return inner_->solve(m, l);
  }
  std::string name() const override { return "refusing " + inner_->name(); }

 private:
  std::unique_ptr<IpSolver> inner_ = make_lp_solve_backend();
};

TEST_CASE("reasoners/interval_problem: a component without solution in time falls back", "[reasoners][unit]") {
  IntervalProblem p;
  p.vars = {var("a", 3.5), var("b", 2.5), var("c", 6.5), var("d", 1.5)};
  p.equalities = {{{0, 1}, {2}, "F1"}};
  p.even_sums = {{{0, 1, 2, 3}, "L1"}, {{1, 3}, "L2"}};
  const Expected<IntervalSolution> s = solve_intervals(p, {}, NoIntegerSolution());
  REQUIRE(s.has_value());
  CHECK(check_solution(p, s.value().divisions).empty());
  CHECK(s.value().solver_status == "suboptimal");
  CHECK(s.value().stats.fallbacks == 1);
  CHECK(s.value().objective <= solved(p).objective + 0.5);
}

TEST_CASE("reasoners/interval_problem: solving twice gives identical solutions", "[reasoners][unit]") {
  for (bool reduce : {true, false}) {
    std::mt19937_64 rng(6);
    const IntervalProblem grid = thin_wall_grid(rng, 5, 6, 20);
    IntervalSolution x = solved(grid, {.reduce = reduce}), y = solved(grid, {.reduce = reduce});
    x.stats.seconds = y.stats.seconds = 0;
    CHECK(x == y);
  }
  CHECK(solved({}).divisions.empty());
  CHECK(solved({}, {.reduce = false}).divisions.empty());
  CHECK_THROWS_AS(solve_intervals({}, {.time_limit_s = 0}), ContractError);
  std::mt19937_64 rng(5);
  for (int iteration = 0; iteration < 10; ++iteration) {
    const IntervalProblem p = random_problem(rng, 30, 1 << 20);
    const auto a = solve_intervals(p), b = solve_intervals(p);
    REQUIRE(a.has_value() == b.has_value());
    if (!a) {
      CHECK(a.error().message == b.error().message);
      continue;
    }
    IntervalSolution x = a.value(), y = b.value();
    x.stats.seconds = y.stats.seconds = 0;
    CHECK(x == y);
  }
}

TEST_CASE("reasoners/interval_problem: 5,000 curves of a thin-walled grid solve", "[reasoners][bench]") {
  const std::uint64_t seed = 2024;
  std::mt19937_64 rng(seed);
  const IntervalProblem p = thin_wall_grid(rng, 31, 32, 10);
  INFO("seed " << seed << ": " << p.vars.size() << " variables, " << p.equalities.size()
               << " equalities, " << p.even_sums.size() << " even sums");
  REQUIRE(p.vars.size() >= 5000);
  std::vector<double> seconds;
  IntervalSolution first;
  for (int run = 0; run < 5; ++run) {
    const Expected<IntervalSolution> s = solve_intervals(p);
    REQUIRE(s.has_value());
    CHECK(check_solution(p, s.value().divisions).empty());
    seconds.push_back(s.value().stats.seconds);
    if (run == 0) first = s.value();
  }
  std::sort(seconds.begin(), seconds.end());
  WARN("thin-walled grid, " << p.vars.size() << " curves: median " << seconds[2] << " s (min "
                            << seconds.front() << ", max " << seconds.back() << ")\n"
                            << format_report(first).substr(0, 600));
  CHECK(first.solver_status == "optimal");
  CHECK(first.stats.split_parts > 100);
  // Its time (about 0.3 s in Release on 2 cores) is reported above, not checked: a test
  // does not time anything (scripts/bench measures), and a busy machine took 1.15 s.
}

}  // namespace
}  // namespace vtm::reasoners
