// SPDX-License-Identifier: AGPL-3.0-or-later
/// IpSolver: the abstract mixed-integer linear programming backend of the reasoners (house
/// style §1, §4). A model is plain data (columns with bounds and costs, sparse rows), so the
/// interval reasoner never sees a solver header; lp_solve sits behind make_lp_solve_backend()
/// (reasoners/lp_solve_backend.h).
///
///   minimise   sum_j cost_j * x_j
///   subject to sum_k coefficient_k * x_{column_k}  (<= | >= | ==)  rhs     for every row
///              lower_j <= x_j <= upper_j,  x_j integer where `integer`
///
/// Source: README "Toolchain notes": lp_solve (lp_solve 5.5 usage and gotchas). Deviations: none.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace vtm::reasoners {

inline constexpr double kIpInfinity = std::numeric_limits<double>::infinity();

enum class RowSense { Le, Ge, Eq };

struct IpTerm {
  int column = 0;  // 0-based column index
  double coefficient = 0;
  friend bool operator==(const IpTerm&, const IpTerm&) = default;
};

/// A row may name a column twice; backends sum the coefficients (lp_solve would drop one).
struct IpRow {
  std::vector<IpTerm> terms;
  RowSense sense = RowSense::Eq;
  double rhs = 0;
  friend bool operator==(const IpRow&, const IpRow&) = default;
};

struct IpColumn {
  double lower = 0;
  double upper = kIpInfinity;
  bool integer = false;
  double cost = 0;
  friend bool operator==(const IpColumn&, const IpColumn&) = default;
};

struct IpModel {
  std::vector<IpColumn> columns;
  std::vector<IpRow> rows;
  friend bool operator==(const IpModel&, const IpModel&) = default;
};

struct IpLimits {
  double time_limit_s = 10;      // wall clock; <= 0 means no limit
  std::int64_t max_nodes = 0;    // branch-and-bound nodes (deterministic work cap); 0: none
  bool break_at_first = false;   // stop at the first integer-feasible solution
  bool relax_integers = false;   // solve the LP relaxation (ignore `integer`)
};

enum class IpStatus {
  Optimal,     // proven optimal (or the LP optimum when relax_integers)
  Feasible,    // a feasible solution, not proven optimal (limit hit or break_at_first)
  Infeasible,  // proven infeasible
  NoSolution,  // a limit was hit before any feasible solution was found
  Failed,      // unbounded, numerical failure, out of memory: see detail
};

struct IpResult {
  IpStatus status = IpStatus::Failed;
  std::vector<double> values;  // one per column when Optimal or Feasible, else empty
  double objective = 0;
  std::int64_t nodes = 0;      // branch-and-bound nodes explored
  std::string detail;          // backend status text, e.g. "lp_solve 5.5: SUBOPTIMAL"
};

/// A MILP backend. Implementations are stateless between calls: the same model and limits
/// (without a time limit that is reached) give the same result.
class IpSolver {
 public:
  virtual ~IpSolver() = default;
  /// Pre: every term's column < model.columns.size(); lower <= upper.
  /// Post: values.size() == columns.size() iff status is Optimal or Feasible.
  virtual IpResult solve(const IpModel& model, const IpLimits& limits) const = 0;
  /// Name and version, for run manifests, e.g. "lp_solve 5.5.2.5".
  virtual std::string name() const = 0;
};

}  // namespace vtm::reasoners
