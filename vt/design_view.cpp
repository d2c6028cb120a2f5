// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vt/design_view.h"

#include <algorithm>
#include <limits>

#include "kernel/error.h"

namespace vtm::vt {
namespace {

void sort_unique(std::vector<std::uint32_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

DesignView::DesignView(const Cds& cds) : cds_(cds) {
  for (std::uint32_t i = 0; i < cds.entities.size(); ++i) {
    const Entity& e = cds.entities[i];
    if (e.origin == Origin::Design) slots_[index(e.type)].push_back(i);
  }
  for (std::size_t t = 0; t < 6; ++t) {
    below_[t].resize(slots_[t].size());
    above_[t].resize(slots_[t].size());
  }
  for (const TopologyRow& r : cds.design_topology) {
    const auto find = [&](EntityId id) -> std::pair<EntityType, std::uint32_t> {
      VTM_REQUIRE(has_entity(cds, id), "DesignView: design_topology row names missing entity " + std::to_string(id.value()));
      const Entity& e = entity(cds, id);
      const auto slot = slot_of(e.type, id);
      VTM_REQUIRE(slot.has_value(), "DesignView: design_topology row names analysis entity " + std::to_string(id.value()));
      return {e.type, *slot};
    };
    const auto [bt, bs] = find(r.bounded);
    const auto [ct, cs] = find(r.bounding);
    VTM_REQUIRE(index(bt) == index(ct) + 1, "DesignView: design_topology row " + std::to_string(r.bounded.value()) + " <- " +
                                                std::to_string(r.bounding.value()) + " joins a " + std::string(to_string(bt)) +
                                                " and a " + std::string(to_string(ct)));
    // Canonical order: the rows of one bounded entity come in position order.
    below_[index(bt)][bs].push_back({cs, r.orientation});
    above_[index(ct)][cs].push_back({bs, r.orientation});
  }
  for (auto& per_type : above_)
    for (auto& links : per_type)
      std::stable_sort(links.begin(), links.end(), [](const DesignLink& a, const DesignLink& b) { return a.slot < b.slot; });
}

const Entity& DesignView::at(EntityType t, std::uint32_t slot) const {
  VTM_REQUIRE(slot < slots_[index(t)].size(), "DesignView: no design " + std::string(to_string(t)) + " at slot " + std::to_string(slot));
  return cds_.entities[slots_[index(t)][slot]];
}

std::optional<std::uint32_t> DesignView::slot_of(EntityType t, EntityId id) const {
  const auto& s = slots_[index(t)];
  const auto it = std::lower_bound(s.begin(), s.end(), id, [&](std::uint32_t i, EntityId x) { return cds_.entities[i].id < x; });
  if (it == s.end() || cds_.entities[*it].id != id) return std::nullopt;
  return static_cast<std::uint32_t>(it - s.begin());
}

const std::vector<DesignLink>& DesignView::below(EntityType t, std::uint32_t slot) const {
  VTM_REQUIRE(slot < below_[index(t)].size(), "DesignView::below: slot out of range");
  return below_[index(t)][slot];
}

const std::vector<DesignLink>& DesignView::above(EntityType t, std::uint32_t slot) const {
  VTM_REQUIRE(slot < above_[index(t)].size(), "DesignView::above: slot out of range");
  return above_[index(t)][slot];
}

std::vector<DesignLink> DesignView::faces_of_edge(std::uint32_t e) const {
  std::vector<DesignLink> out;
  for (const DesignLink& loop : above(EntityType::Edge, e))
    for (const DesignLink& face : above(EntityType::Loop, loop.slot)) out.push_back({face.slot, loop.orientation});
  std::stable_sort(out.begin(), out.end(), [](const DesignLink& a, const DesignLink& b) { return a.slot < b.slot; });
  return out;
}

std::vector<std::uint32_t> DesignView::edges_of_face(std::uint32_t f) const {
  std::vector<std::uint32_t> out;
  for (const DesignLink& loop : below(EntityType::Face, f))
    for (const DesignLink& edge : below(EntityType::Loop, loop.slot)) out.push_back(edge.slot);
  sort_unique(out);
  return out;
}

std::vector<std::uint32_t> DesignView::vertices_of_face(std::uint32_t f) const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t e : edges_of_face(f))
    for (std::uint32_t v : ends(e)) out.push_back(v);
  sort_unique(out);
  return out;
}

std::vector<std::uint32_t> DesignView::faces_of_shell(std::uint32_t s) const {
  std::vector<std::uint32_t> out;
  for (const DesignLink& face : below(EntityType::Shell, s)) out.push_back(face.slot);
  sort_unique(out);
  return out;
}

std::array<std::uint32_t, 2> DesignView::ends(std::uint32_t e) const {
  const auto& b = below(EntityType::Edge, e);
  VTM_REQUIRE(b.size() == 2, "DesignView: design edge " + std::to_string(at(EntityType::Edge, e).id.value()) + " has " +
                                 std::to_string(b.size()) + " end rows, expected 2");
  return {b[0].slot, b[1].slot};
}

std::vector<std::string> DesignView::provenance(std::uint32_t f) const {
  const Entity& e = at(EntityType::Face, f);
  std::vector<std::string> out = e.face().provenance;
  if (out.empty()) out.push_back(e.name);
  std::sort(out.begin(), out.end());
  return out;
}

std::array<kernel::Vec3, 2> DesignView::bounding_box() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  kernel::Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  bool any = false;
  const auto add = [&](const kernel::Vec3& p) {
    any = true;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  };
  for (std::uint32_t v = 0; v < count(EntityType::Vertex); ++v) add(point(v));
  for (std::uint32_t e = 0; e < count(EntityType::Edge); ++e)
    for (const kernel::Vec3& p : at(EntityType::Edge, e).edge().polyline) add(p);
  if (!any) return {kernel::Vec3{}, kernel::Vec3{}};
  return {lo, hi};
}

}  // namespace vtm::vt
