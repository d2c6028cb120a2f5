// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/lp_solve_backend.h"

#include <catch2/catch.hpp>

#include "kernel/error.h"

namespace vtm::reasoners {
namespace {

// The README "Toolchain notes": lp_solve case as a raw model: x0..x2 integer, d0..d2 >= |x - g|, x0 = x2,
// x0 + x1 + x2 = 2k.
IpModel toolchain_model() {
  const double g[3] = {3.2, 5.6, 4.1};
  IpModel m;
  for (int i = 0; i < 3; ++i) m.columns.push_back({1, kIpInfinity, true, 0});
  for (int i = 0; i < 3; ++i) m.columns.push_back({0, kIpInfinity, false, 1 / g[i]});
  m.columns.push_back({0, kIpInfinity, true, 0});
  for (int i = 0; i < 3; ++i) {
    m.rows.push_back({{{3 + i, 1}, {i, -1}}, RowSense::Ge, -g[i]});
    m.rows.push_back({{{i, 1}, {3 + i, 1}}, RowSense::Ge, g[i]});  // columns out of order
  }
  m.rows.push_back({{{0, 1}, {2, -1}}, RowSense::Eq, 0});
  m.rows.push_back({{{6, -2}, {2, 1}, {1, 1}, {0, 1}}, RowSense::Eq, 0});
  return m;
}

TEST_CASE("reasoners/lp_solve_backend: the toolchain case solves to (4, 6, 4)", "[reasoners][unit]") {
  const auto solver = make_lp_solve_backend();
  CHECK(solver->name().rfind("lp_solve 5.5", 0) == 0);
  const IpResult r = solver->solve(toolchain_model(), {});
  REQUIRE(r.status == IpStatus::Optimal);
  REQUIRE(r.values.size() == 7);
  CHECK(r.values[0] == Approx(4));
  CHECK(r.values[1] == Approx(6));
  CHECK(r.values[2] == Approx(4));
  CHECK(r.objective == Approx(0.8 / 3.2 + 0.4 / 5.6 + 0.1 / 4.1));
  CHECK(r.detail == "lp_solve: OPTIMAL");
}

TEST_CASE("reasoners/lp_solve_backend: a repeated column is summed, not dropped", "[reasoners][unit]") {
  // Gotcha 2 (README "Toolchain notes": lp_solve): lp_solve would read x + x = 4 as x = 4.
  IpModel m;
  m.columns = {{0, 10, true, -1}, {0, 10, true, -1}};
  m.rows = {{{{0, 1}, {1, 1}, {0, 1}}, RowSense::Eq, 4}, {{{1, 1}, {1, -1}}, RowSense::Eq, 0}};
  const IpResult r = make_lp_solve_backend()->solve(m, {});
  REQUIRE(r.status == IpStatus::Optimal);
  CHECK(r.values[0] == Approx(0));
  CHECK(r.values[1] == Approx(4));
}

TEST_CASE("reasoners/lp_solve_backend: statuses and limits", "[reasoners][unit]") {
  const auto solver = make_lp_solve_backend();
  IpModel infeasible;
  infeasible.columns = {{0, 3, true, 1}};
  infeasible.rows = {{{{0, 2}}, RowSense::Eq, 3}};
  CHECK(solver->solve(infeasible, {}).status == IpStatus::Infeasible);
  const IpResult relaxed = solver->solve(infeasible, {.relax_integers = true});
  REQUIRE(relaxed.status == IpStatus::Optimal);
  CHECK(relaxed.values[0] == Approx(1.5));
  const IpResult first = solver->solve(toolchain_model(), {.break_at_first = true});
  CHECK((first.status == IpStatus::Feasible || first.status == IpStatus::Optimal));
  IpModel bad = infeasible;
  bad.rows[0].terms[0].column = 1;
  CHECK_THROWS_AS(solver->solve(bad, {}), ContractError);
}

}  // namespace
}  // namespace vtm::reasoners
