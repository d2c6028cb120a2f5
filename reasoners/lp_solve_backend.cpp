// SPDX-License-Identifier: AGPL-3.0-or-later
// The only file that includes lp_lib.h (house style §1): its macros (TRUE, FALSE, EQ, GE, LE,
// REAL, INFINITE, ...) stay inside this translation unit.
#include "reasoners/lp_solve_backend.h"

#include <lpsolve/lp_lib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "kernel/error.h"

namespace vtm::reasoners {
namespace {

using Clock = std::chrono::steady_clock;

struct AbortState {
  bool has_deadline = false;
  Clock::time_point deadline{};
  std::int64_t max_nodes = 0;
};

// Called by lp_solve between iterations; returning TRUE stops the solve (SUBOPTIMAL if an
// integer solution is known, else USERABORT).
int __WINAPI should_abort(lprec* lp, void* handle) {
  const auto* state = static_cast<const AbortState*>(handle);
  if (state->max_nodes > 0 && static_cast<std::int64_t>(get_total_nodes(lp)) >= state->max_nodes)
    return TRUE;
  return state->has_deadline && Clock::now() >= state->deadline ? TRUE : FALSE;
}

struct LpDeleter {
  void operator()(lprec* lp) const { delete_lp(lp); }
};
using LpPtr = std::unique_ptr<lprec, LpDeleter>;

double to_lp(double v) { return std::isinf(v) ? (v > 0 ? 1e30 : -1e30) : v; }

int to_lp(RowSense s) {
  switch (s) {
    case RowSense::Le: return LE;
    case RowSense::Ge: return GE;
    case RowSense::Eq: return EQ;
  }
  return EQ;
}

// Gotchas 1 and 2 (README "Toolchain notes": lp_solve): fresh arrays per row, duplicate columns summed.
bool add_row(lprec* lp, const IpRow& row) {
  std::vector<IpTerm> terms = row.terms;
  std::sort(terms.begin(), terms.end(),
            [](const IpTerm& a, const IpTerm& b) { return a.column < b.column; });
  std::vector<int> colno;
  std::vector<REAL> coef;
  for (const IpTerm& t : terms) {
    if (!colno.empty() && colno.back() == t.column + 1) {
      coef.back() += t.coefficient;
    } else {
      colno.push_back(t.column + 1);
      coef.push_back(t.coefficient);
    }
  }
  for (std::size_t i = colno.size(); i-- > 0;) {  // terms that cancelled (x on both sides)
    if (coef[i] != 0) continue;
    colno.erase(colno.begin() + static_cast<std::ptrdiff_t>(i));
    coef.erase(coef.begin() + static_cast<std::ptrdiff_t>(i));
  }
  return add_constraintex(lp, static_cast<int>(colno.size()), coef.data(), colno.data(),
                          to_lp(row.sense), to_lp(row.rhs)) == TRUE;
}

LpPtr build(const IpModel& model, bool relax) {
  const int n = static_cast<int>(model.columns.size());
  LpPtr lp(make_lp(0, n));
  VTM_REQUIRE(lp != nullptr, "lp_solve backend: make_lp failed");
  set_verbose(lp.get(), NEUTRAL);
  set_add_rowmode(lp.get(), TRUE);
  std::vector<int> colno;
  std::vector<REAL> cost;
  for (int j = 0; j < n; ++j) {
    if (model.columns[j].cost == 0) continue;
    colno.push_back(j + 1);
    cost.push_back(model.columns[j].cost);
  }
  set_obj_fnex(lp.get(), static_cast<int>(colno.size()), cost.data(), colno.data());
  set_minim(lp.get());
  for (const IpRow& row : model.rows) VTM_REQUIRE(add_row(lp.get(), row), "lp_solve: add row failed");
  set_add_rowmode(lp.get(), FALSE);
  for (int j = 0; j < n; ++j) {
    const IpColumn& c = model.columns[j];
    set_bounds(lp.get(), j + 1, to_lp(c.lower), to_lp(c.upper));
    if (c.integer && !relax) set_int(lp.get(), j + 1, TRUE);
  }
  return lp;
}

std::string status_text(int ret) {
  switch (ret) {
    case NOMEMORY: return "NOMEMORY";
    case OPTIMAL: return "OPTIMAL";
    case SUBOPTIMAL: return "SUBOPTIMAL";
    case INFEASIBLE: return "INFEASIBLE";
    case UNBOUNDED: return "UNBOUNDED";
    case DEGENERATE: return "DEGENERATE";
    case NUMFAILURE: return "NUMFAILURE";
    case USERABORT: return "USERABORT";
    case TIMEOUT: return "TIMEOUT";
    case PRESOLVED: return "PRESOLVED";
    default: return "status " + std::to_string(ret);
  }
}

IpStatus to_status(int ret) {
  switch (ret) {
    case OPTIMAL:
    case PRESOLVED: return IpStatus::Optimal;
    case SUBOPTIMAL: return IpStatus::Feasible;
    case INFEASIBLE: return IpStatus::Infeasible;
    case USERABORT:
    case TIMEOUT: return IpStatus::NoSolution;
    default: return IpStatus::Failed;
  }
}

// lp_solve does not run a model without columns (NOTRUN); its rows read 0 (sense) rhs.
IpResult solve_empty(const IpModel& model) {
  const bool feasible = std::all_of(model.rows.begin(), model.rows.end(), [](const IpRow& r) {
    return r.sense == RowSense::Le ? 0 <= r.rhs : r.sense == RowSense::Ge ? 0 >= r.rhs : r.rhs == 0;
  });
  return {feasible ? IpStatus::Optimal : IpStatus::Infeasible, {}, 0, 0, "lp_solve: empty model"};
}

class LpSolveBackend final : public IpSolver {
 public:
  IpResult solve(const IpModel& model, const IpLimits& limits) const override {
    for (const IpRow& row : model.rows)
      for (const IpTerm& t : row.terms)
        VTM_REQUIRE(t.column >= 0 && t.column < static_cast<int>(model.columns.size()),
                    "lp_solve backend: row names column " + std::to_string(t.column));
    if (model.columns.empty()) return solve_empty(model);
    LpPtr lp = build(model, limits.relax_integers);
    AbortState state;
    state.max_nodes = limits.max_nodes;
    if (limits.time_limit_s > 0) {
      state.has_deadline = true;
      state.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(limits.time_limit_s));
      set_timeout(lp.get(), static_cast<long>(std::ceil(limits.time_limit_s)) + 1);  // backstop
    }
    put_abortfunc(lp.get(), should_abort, &state);
    set_bb_floorfirst(lp.get(), BRANCH_CEILING);
    if (limits.break_at_first) set_break_at_first(lp.get(), TRUE);
    const int ret = ::solve(lp.get());
    IpResult r;
    r.status = to_status(ret);
    r.nodes = static_cast<std::int64_t>(get_total_nodes(lp.get()));
    r.detail = "lp_solve: " + status_text(ret);
    if (r.status == IpStatus::Optimal || r.status == IpStatus::Feasible) {
      r.values.assign(model.columns.size(), 0.0);
      get_variables(lp.get(), r.values.data());
      r.objective = get_objective(lp.get());
    }
    return r;
  }

  std::string name() const override {
    int major = 0, minor = 0, release = 0, build = 0;
    lp_solve_version(&major, &minor, &release, &build);
    return "lp_solve " + std::to_string(major) + "." + std::to_string(minor) + "." +
           std::to_string(release) + "." + std::to_string(build);
  }
};

}  // namespace

std::unique_ptr<IpSolver> make_lp_solve_backend() { return std::make_unique<LpSolveBackend>(); }

}  // namespace vtm::reasoners
