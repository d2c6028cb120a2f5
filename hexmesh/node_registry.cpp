// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/node_registry.h"

#include <array>
#include <cmath>

#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

std::uint64_t mix(std::uint64_t h) {  // splitmix64's finaliser
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

}  // namespace

NodeRegistry::NodeRegistry(double tol) : tol_(tol), side_(4 * tol), slots_(1024, 0) {
  VTM_REQUIRE(std::isfinite(tol) && tol > 0, "NodeRegistry: tolerance must be > 0");
}

std::int64_t NodeRegistry::index(double v) const { return static_cast<std::int64_t>(std::floor(v / side_)); }

NodeRegistry::Cell NodeRegistry::cell_of(kernel::Vec3 p) const { return {index(p.x), index(p.y), index(p.z)}; }

std::size_t NodeRegistry::slot_of(const Cell& c) const {
  const std::size_t mask = slots_.size() - 1;
  std::size_t s = mix(static_cast<std::uint64_t>(c.i) ^ mix(static_cast<std::uint64_t>(c.j) ^
                                                              mix(static_cast<std::uint64_t>(c.k)))) & mask;
  while (slots_[s] != 0 && !(cell_of(points_[slots_[s] - 1]) == c)) s = (s + 1) & mask;
  return s;
}

std::uint32_t NodeRegistry::find_in(const Cell& c, kernel::Vec3 p) const {
  for (std::uint32_t id = slots_[slot_of(c)]; id != 0; id = next_[id - 1])
    if (kernel::distance(points_[id - 1], p) <= tol_) return id;
  return 0;
}

std::uint32_t NodeRegistry::at(kernel::Vec3 p) {
  // A point q with distance(q, p) <= tol has |q.x - p.x| <= tol (1 + 1e-15); the margin adds
  // ulps of p.x so that the rounded p.x - m still lies below q.x (likewise above, and in y, z).
  const auto range = [&](double v) {
    const double m = 1.001 * tol_ + 1e-15 * std::abs(v);
    return std::array<std::int64_t, 2>{index(v - m), index(v + m)};
  };
  const auto ri = range(p.x), rj = range(p.y), rk = range(p.z);
  for (std::int64_t i = ri[0]; i <= ri[1]; ++i)
    for (std::int64_t j = rj[0]; j <= rj[1]; ++j)
      for (std::int64_t k = rk[0]; k <= rk[1]; ++k)
        if (const std::uint32_t id = find_in({i, j, k}, p)) return id;
  points_.push_back(p);
  next_.push_back(0);
  const auto id = static_cast<std::uint32_t>(points_.size());
  const std::size_t s = slot_of(cell_of(p));
  if (slots_[s] == 0) {
    slots_[s] = id;
    if (2 * ++cells_ > slots_.size()) grow();
  } else {
    std::uint32_t last = slots_[s];
    while (next_[last - 1] != 0) last = next_[last - 1];
    next_[last - 1] = id;
  }
  return id;
}

void NodeRegistry::grow() {
  std::vector<std::uint32_t> heads;
  heads.reserve(cells_);
  for (std::uint32_t h : slots_)
    if (h != 0) heads.push_back(h);
  slots_.assign(2 * slots_.size(), 0);
  for (std::uint32_t h : heads) slots_[slot_of(cell_of(points_[h - 1]))] = h;
}

}  // namespace vtm::hexmesh
