// SPDX-License-Identifier: AGPL-3.0-or-later
// Hard goals of faceted curves: one multiplier for the curves tied by equalities, 2 only where
// a paved loop of faceted curves alone would be odd or short of 6 nodes.
#include <catch2/catch.hpp>

#include "kernel/error.h"
#include "reasoners/interval_facets.h"

using namespace vtm;
using namespace vtm::reasoners;

namespace {

IntervalProblem problem_of(int n) {
  IntervalProblem p;
  for (int i = 0; i < n; ++i) p.vars.push_back({"x" + std::to_string(i), 1, 1, {}, 1, 1 << 20});
  return p;
}

}  // namespace

TEST_CASE("reasoners/interval_facets: a ring whole on one side and cut on the other stays additive", "[reasoners][unit]") {
  // Seed 71000566: 18 facets on a wall's top against arcs of 5 + 13 on its bottom.
  IntervalProblem p = problem_of(3);
  p.equalities.push_back({{0, 1}, {2}, "bottom = top"});
  const std::vector<int> facets{5, 13, 18};
  CHECK(facet_multipliers(p, facets, {}) == std::vector<int>{1, 1, 1});
  fix_faceted(p, facets, {});
  CHECK(*p.vars[0].fixed + *p.vars[1].fixed == *p.vars[2].fixed);
  CHECK(solve_intervals(p).has_value());
}

TEST_CASE("reasoners/interval_facets: an odd paved loop of faceted edges doubles its whole class", "[reasoners][unit]") {
  // A hole of 23 facets alone in its loop, its ring tied to arcs 9 + 14 on the other side of a
  // wall, and an unrelated arc of 7 facets.
  IntervalProblem p = problem_of(5);
  p.equalities.push_back({{0}, {1, 2}, "bottom = top"});
  p.even_sums.push_back({{0}, "hole"});
  const std::vector<int> facets{23, 9, 14, 7, 1};
  CHECK(facet_multipliers(p, facets, {false}) == std::vector<int>{2, 2, 2, 1, 0});
  fix_faceted(p, facets, {false});
  CHECK(*p.vars[0].fixed == 46);
  CHECK(*p.vars[1].fixed + *p.vars[2].fixed == 46);
  CHECK(*p.vars[3].fixed == 7);
  CHECK_FALSE(p.vars[4].fixed.has_value());
  CHECK(solve_intervals(p).has_value());
}

TEST_CASE("reasoners/interval_facets: a loop with a free edge is left to the solver", "[reasoners][unit]") {
  IntervalProblem p = problem_of(2);
  p.even_sums.push_back({{0, 1}, "loop"});
  CHECK(facet_multipliers(p, {5, 1}, {true}) == std::vector<int>{1, 0});
}

TEST_CASE("reasoners/interval_facets: a faceted loop short of 6 nodes is doubled where asked", "[reasoners][unit]") {
  IntervalProblem p = problem_of(2);
  p.even_sums.push_back({{0, 1}, "small hole"});
  CHECK(facet_multipliers(p, {2, 2}, {false}) == std::vector<int>{1, 1});
  CHECK(facet_multipliers(p, {2, 2}, {true}) == std::vector<int>{2, 2});
}

TEST_CASE("reasoners/interval_facets: doubling one class can make another loop odd, which doubles it too", "[reasoners][unit]") {
  // Loop A: x0 (3) alone, odd -> class {x0} doubled; loop B: x0 + x1 (3 + 3) even at k = 1,
  // odd (6 + 3) once x0 is doubled -> x1 doubled as well.
  IntervalProblem p = problem_of(2);
  p.even_sums.push_back({{0, 1}, "B"});
  p.even_sums.push_back({{0}, "A"});
  CHECK(facet_multipliers(p, {3, 3}, {false, false}) == std::vector<int>{2, 2});
}

TEST_CASE("reasoners/interval_facets: contracts", "[reasoners][unit]") {
  IntervalProblem p = problem_of(2);
  CHECK_THROWS_AS(facet_multipliers(p, {1}, {}), ContractError);
  p.equalities.push_back({{0}, {7}, "out of range"});
  CHECK_THROWS_AS(facet_multipliers(p, {1, 1}, {}), ContractError);
}

TEST_CASE("reasoners/interval_facets: two loops sharing a free edge that cannot both be even double their arcs",
          "[reasoners][unit]") {
  // Seed 71000457: a ring cut by one chord (x4, free) into arcs of 10 + 7 facets on one side
  // and 9 + 3 on the other; each loop alone can be even, both together cannot with k = 1.
  IntervalProblem p = problem_of(6);
  p.even_sums.push_back({{4, 0, 1}, "one side"});
  p.even_sums.push_back({{2, 4, 3}, "other side"});
  const std::vector<int> facets{10, 7, 9, 3, 1, 1};
  const std::vector<int> k = facet_multipliers(p, facets, {false, false});
  CHECK(k[1] == 2);  // an odd arc of the contradiction
  CHECK(k[5] == 0);
  fix_faceted(p, facets, {false, false});
  CHECK_FALSE(p.vars[4].fixed.has_value());
  CHECK(solve_intervals(p).has_value());
}

TEST_CASE("reasoners/interval_facets: loops whose parities hold together keep k = 1", "[reasoners][unit]") {
  IntervalProblem p = problem_of(5);
  p.even_sums.push_back({{4, 0, 1}, "one side"});
  p.even_sums.push_back({{2, 4, 3}, "other side"});
  CHECK(facet_multipliers(p, {10, 7, 9, 4, 1}, {false, false}) == std::vector<int>{1, 1, 1, 1, 0});
}

TEST_CASE("reasoners/interval_facets: a curve fixed before locks its class's multiplier (an update)", "[reasoners][unit]") {
  // The ring of 23 + its arcs 9 + 14 as above, the ring frozen by an update at 2 x 23: the arcs
  // follow with k = 2 though no loop asks for it, and the frozen value is kept.
  IntervalProblem p = problem_of(3);
  p.equalities.push_back({{0}, {1, 2}, "bottom = top"});
  p.vars[0].fixed = 46;
  const std::vector<int> facets{23, 9, 14};
  CHECK(facet_multipliers(p, facets, {}) == std::vector<int>{2, 2, 2});
  fix_faceted(p, facets, {});
  CHECK(*p.vars[0].fixed == 46);
  CHECK(*p.vars[1].fixed + *p.vars[2].fixed == 46);
  // Frozen at 1 x: a loop that would double the class cannot; the contradiction is left to the
  // solve, which names the loop.
  IntervalProblem q = problem_of(3);
  q.equalities.push_back({{0}, {1, 2}, "bottom = top"});
  q.even_sums.push_back({{0}, "hole"});
  q.vars[0].fixed = 23;
  CHECK(facet_multipliers(q, facets, {false}) == std::vector<int>{1, 1, 1});
  fix_faceted(q, facets, {false});
  CHECK(*q.vars[0].fixed == 23);
  const auto r = solve_intervals(q);
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().message.find("hole") != std::string::npos);
}
