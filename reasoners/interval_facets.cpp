// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/interval_facets.h"

#include <cstdint>
#include <set>

#include "kernel/error.h"
#include "kernel/union_find.h"
#include "reasoners/interval_elimination.h"

namespace vtm::reasoners {
namespace {

/// The class (union-find root) of every variable: tied by some equality.
std::vector<int> classes_of(const IntervalProblem& p) {
  kernel::UnionFind uf(p.vars.size());
  for (const SideEquality& eq : p.equalities) {
    const int first = !eq.a.empty() ? eq.a.front() : !eq.b.empty() ? eq.b.front() : -1;
    for (const auto* side : {&eq.a, &eq.b})
      for (int v : *side) {
        VTM_REQUIRE(v >= 0 && static_cast<std::size_t>(v) < p.vars.size(), "facet_multipliers: variable out of range");
        uf.unite(static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(v));
      }
  }
  std::vector<int> root(p.vars.size());
  for (std::size_t v = 0; v < root.size(); ++v) root[v] = static_cast<int>(uf.find(static_cast<std::uint32_t>(v)));
  return root;
}

/// The problem's equalities and even sums mod 2 with every faceted variable fixed to k x its
/// facets (and every other fixed variable to its value): the variables of the rows of a
/// contradiction, or none when the parities can all hold. Faceted curves decide parities
/// beyond a single loop: two paved loops that share a free edge (a ring of 17 + 12 facets cut
/// by one chord) can each hold but not together.
std::vector<int> parity_conflict(const IntervalProblem& p, const std::vector<int>& facets, const std::vector<int>& root,
                                 const std::vector<int>& k) {
  std::vector<std::vector<int>> row_vars;
  for (const SideEquality& eq : p.equalities) {
    std::vector<int> vars = eq.a;
    vars.insert(vars.end(), eq.b.begin(), eq.b.end());
    row_vars.push_back(std::move(vars));
  }
  for (const EvenSum& e : p.even_sums) row_vars.push_back(e.vars);
  std::vector<ParityRow> rows;
  std::size_t nonzeros = 0;
  for (const std::vector<int>& vars : row_vars) {
    ParityRow row;
    std::set<int> odd;  // free variables counted an odd number of times
    for (int v : vars) {
      const auto u = static_cast<std::size_t>(v);
      if (p.vars[u].fixed) row.parity ^= *p.vars[u].fixed & 1;
      else if (facets[u] > 1) row.parity ^= (k[static_cast<std::size_t>(root[u])] * facets[u]) & 1;
      else if (!odd.insert(v).second) odd.erase(v);
    }
    row.columns.assign(odd.begin(), odd.end());
    nonzeros += row.columns.size() + 1;
    rows.push_back(std::move(row));
  }
  const Elimination el = eliminate_parity(rows, 50 * static_cast<std::int64_t>(nonzeros) + 1'000'000);
  std::vector<int> out;
  if (el.contradiction)
    for (int r : el.contradiction_support) {
      const auto& vars = row_vars[static_cast<std::size_t>(r)];
      out.insert(out.end(), vars.begin(), vars.end());
    }
  return out;
}

/// Classes with a faceted member fixed before (a frozen curve of an update, §5.1) are locked
/// at that member's multiplier (its value / facets, the first such member in variable order):
/// the other curves tied to it follow it, and the loops do not double it.
std::vector<bool> lock_fixed_classes(const IntervalProblem& p, const std::vector<int>& facets, const std::vector<int>& root,
                                     std::vector<int>& k) {
  std::vector<bool> locked(p.vars.size(), false);
  for (std::size_t v = 0; v < p.vars.size(); ++v) {
    const auto r = static_cast<std::size_t>(root[v]);
    if (facets[v] <= 1 || !p.vars[v].fixed || locked[r]) continue;
    const int n = *p.vars[v].fixed;
    locked[r] = true;
    k[r] = n % facets[v] == 0 && n / facets[v] == 2 ? 2 : 1;
  }
  return locked;
}

}  // namespace

std::vector<int> facet_multipliers(const IntervalProblem& p, const std::vector<int>& facets, const std::vector<bool>& six) {
  VTM_REQUIRE(facets.size() == p.vars.size(), "facet_multipliers: one facet count per variable");
  VTM_REQUIRE(six.size() == p.even_sums.size(), "facet_multipliers: one flag per even sum");
  const std::vector<int> root = classes_of(p);
  std::vector<int> k(p.vars.size(), 1);  // by class root
  const std::vector<bool> locked = lock_fixed_classes(p, facets, root, k);
  auto grow = [&](int v) {
    const auto r = static_cast<std::size_t>(root[static_cast<std::size_t>(v)]);
    if (locked[r] || k[r] != 1) return false;
    k[r] = 2;
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t s = 0; s < p.even_sums.size(); ++s) {
      const auto& vars = p.even_sums[s].vars;
      long nodes = 0;
      bool all_faceted = !vars.empty();  // faceted or fixed: the loop's parity is decided
      for (int v : vars) {
        VTM_REQUIRE(v >= 0 && static_cast<std::size_t>(v) < facets.size(), "facet_multipliers: variable out of range");
        const auto u = static_cast<std::size_t>(v);
        all_faceted = all_faceted && (facets[u] > 1 || p.vars[u].fixed);
        nodes += p.vars[u].fixed ? *p.vars[u].fixed : static_cast<long>(k[static_cast<std::size_t>(root[u])]) * facets[u];
      }
      if (!all_faceted || (nodes % 2 == 0 && (!six[s] || nodes >= 6))) continue;
      for (int v : vars)
        if (!p.vars[static_cast<std::size_t>(v)].fixed) changed = grow(v) || changed;
    }
    if (changed) continue;
    // Then the parities all loops and equalities must hold together: the odd faceted curves
    // of a contradiction's rows take k = 2 (their classes), until none is left or none changes.
    for (int v : parity_conflict(p, facets, root, k))
      if (facets[static_cast<std::size_t>(v)] % 2 == 1 && !p.vars[static_cast<std::size_t>(v)].fixed)
        changed = grow(v) || changed;
  }
  std::vector<int> out(p.vars.size(), 0);
  for (std::size_t v = 0; v < out.size(); ++v)
    if (facets[v] > 1) out[v] = k[static_cast<std::size_t>(root[v])];
  return out;
}

void fix_faceted(IntervalProblem& p, const std::vector<int>& facets, const std::vector<bool>& six) {
  const std::vector<int> k = facet_multipliers(p, facets, six);
  for (std::size_t v = 0; v < k.size(); ++v)
    if (k[v] > 0 && !p.vars[v].fixed) p.vars[v].fixed = k[v] * facets[v];
}

}  // namespace vtm::reasoners
