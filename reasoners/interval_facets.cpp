// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/interval_facets.h"

#include <cstdint>

#include "kernel/error.h"
#include "kernel/union_find.h"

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

}  // namespace

std::vector<int> facet_multipliers(const IntervalProblem& p, const std::vector<int>& facets, const std::vector<bool>& six) {
  VTM_REQUIRE(facets.size() == p.vars.size(), "facet_multipliers: one facet count per variable");
  VTM_REQUIRE(six.size() == p.even_sums.size(), "facet_multipliers: one flag per even sum");
  const std::vector<int> root = classes_of(p);
  std::vector<int> k(p.vars.size(), 1);  // by class root
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t s = 0; s < p.even_sums.size(); ++s) {
      const auto& vars = p.even_sums[s].vars;
      long nodes = 0;
      bool all_faceted = !vars.empty();
      for (int v : vars) {
        VTM_REQUIRE(v >= 0 && static_cast<std::size_t>(v) < facets.size(), "facet_multipliers: variable out of range");
        all_faceted = all_faceted && facets[static_cast<std::size_t>(v)] > 1;
        nodes += static_cast<long>(k[static_cast<std::size_t>(root[static_cast<std::size_t>(v)])]) * facets[static_cast<std::size_t>(v)];
      }
      if (!all_faceted || (nodes % 2 == 0 && (!six[s] || nodes >= 6))) continue;
      for (int v : vars) {
        int& kc = k[static_cast<std::size_t>(root[static_cast<std::size_t>(v)])];
        if (kc == 1) kc = 2, changed = true;
      }
    }
  }
  std::vector<int> out(p.vars.size(), 0);
  for (std::size_t v = 0; v < out.size(); ++v)
    if (facets[v] > 1) out[v] = k[static_cast<std::size_t>(root[v])];
  return out;
}

void fix_faceted(IntervalProblem& p, const std::vector<int>& facets, const std::vector<bool>& six) {
  const std::vector<int> k = facet_multipliers(p, facets, six);
  for (std::size_t v = 0; v < k.size(); ++v)
    if (k[v] > 0) p.vars[v].fixed = k[v] * facets[v];
}

}  // namespace vtm::reasoners
