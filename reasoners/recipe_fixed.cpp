// SPDX-License-Identifier: AGPL-3.0-or-later
#include "reasoners/recipe_fixed.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "kernel/error.h"
#include "reasoners/recipe.h"

namespace vtm::reasoners {
namespace {

std::string height_text(double h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", h);
  return buf;
}

/// (0 edge | 1 cell, id) of an entity name; (2, 0) for anything else.
std::pair<int, unsigned long> entity_key(const std::string& name) {
  for (const auto& [prefix, kind] : {std::pair<std::string, int>{"edge ", 0}, {"cell ", 1}})
    if (name.rfind(prefix, 0) == 0 && name.size() > prefix.size() &&
        std::all_of(name.begin() + static_cast<long>(prefix.size()), name.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return {kind, std::stoul(name.substr(prefix.size()))};
  return {2, 0};
}

std::vector<std::string> ordered(const std::set<std::string>& entities) {
  std::vector<std::string> out(entities.begin(), entities.end());
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
    const auto ka = entity_key(a), kb = entity_key(b);
    return ka != kb ? ka < kb : a < b;
  });
  return out;
}

}  // namespace

std::string edge_entity(vt::AEdgeId e) { return "edge " + std::to_string(e.value()); }
std::string cell_entity(vt::ABodyId c) { return "cell " + std::to_string(c.value()); }

std::vector<double> fixed_levels(const std::vector<vt::Band>& bands, double tol) {
  VTM_REQUIRE(!bands.empty(), "fixed bands: none given for a cell");
  std::vector<double> out{bands.front().from};
  for (const vt::Band& b : bands) {
    const std::string who = "fixed bands of " + cell_entity(b.cell) + ": ";
    VTM_REQUIRE(b.to > b.from + tol, who + "a band from " + height_text(b.from) + " to " + height_text(b.to));
    VTM_REQUIRE(std::abs(b.from - out.back()) <= tol, who + "a band starts at " + height_text(b.from) +
                                                          ", not where the one before ends (" + height_text(out.back()) + ")");
    VTM_REQUIRE(b.layers > 0, who + std::to_string(b.layers) + " layers");
    out.back() = b.from;
    out.push_back(b.to);
  }
  return out;
}

std::optional<std::string> level_mismatch(const std::vector<double>& planned, const std::vector<double>& fixed, double tol) {
  auto missing = [tol](const std::vector<double>& from, const std::vector<double>& in) -> std::optional<double> {
    for (double h : from)
      if (std::none_of(in.begin(), in.end(), [&](double g) { return std::abs(g - h) <= tol; })) return h;
    return std::nullopt;
  };
  if (const auto h = missing(planned, fixed))
    return "its walls and neighbours now make a level at height " + height_text(*h) + ", inside a fixed band";
  if (const auto h = missing(fixed, planned))
    return "its fixed level at height " + height_text(*h) + " is no level of it now (length " + height_text(planned.back()) + ")";
  if (planned.size() != fixed.size())
    return std::to_string(planned.size()) + " levels planned, " + std::to_string(fixed.size()) + " fixed";
  return std::nullopt;
}

Diagnostic FixedEntities::name_conflict(Diagnostic d) const {
  std::set<std::string> named;
  for (const std::string& label : d.entities)
    if (const auto it = of_label_.find(label); it != of_label_.end()) named.insert(it->second);
  if (named.empty()) return d;
  return fixed_conflict_diagnostic(d.message, named);
}

Diagnostic fixed_conflict_diagnostic(const std::string& what, const std::set<std::string>& entities) {
  const std::vector<std::string> list = ordered(entities);
  std::string names;
  for (const std::string& e : list) names += (names.empty() ? "" : ", ") + e;
  return {"fixed_conflict", "meshing recipe: fixed values in conflict (" + names + "): " + what, list};
}

std::optional<FixedConflict> fixed_conflict(const Diagnostic& d) {
  if (d.code != "fixed_conflict") return std::nullopt;
  FixedConflict out;
  for (const std::string& name : d.entities) {
    const auto [kind, id] = entity_key(name);
    if (kind == 0) out.edges.push_back(vt::AEdgeId(static_cast<std::uint32_t>(id)));
    if (kind == 1) out.cells.push_back(vt::ABodyId(static_cast<std::uint32_t>(id)));
  }
  std::sort(out.edges.begin(), out.edges.end());
  std::sort(out.cells.begin(), out.cells.end());
  return out;
}

}  // namespace vtm::reasoners
