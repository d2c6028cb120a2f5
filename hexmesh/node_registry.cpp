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

NodeRegistry::NodeRegistry(double tol) : tol_(tol), side_(4 * tol), slots_(1024, 0), occupied_(1024 / 8, 0) {
  VTM_REQUIRE(std::isfinite(tol) && tol > 0, "NodeRegistry: tolerance must be > 0");
}

std::int64_t NodeRegistry::index(double v) const { return static_cast<std::int64_t>(std::floor(v / side_)); }

NodeRegistry::Cell NodeRegistry::cell_of(kernel::Vec3 p) const { return {index(p.x), index(p.y), index(p.z)}; }

std::uint64_t NodeRegistry::hash(const Cell& c) {
  return mix(static_cast<std::uint64_t>(c.i) ^ mix(static_cast<std::uint64_t>(c.j) ^ mix(static_cast<std::uint64_t>(c.k))));
}

std::size_t NodeRegistry::slot_of(const Cell& c, std::uint64_t h) const {
  const std::size_t mask = slots_.size() - 1;
  const std::uint64_t tag = tag_of(h);
  std::size_t s = (h >> 32) & mask;
  // A slot of another cell is passed by its tag alone, mostly: only an equal tag costs the
  // cell of the slot's first point.
  while (slots_[s] != 0 && ((slots_[s] & kTagMask) != tag || !(cell_of(points_[head(s) - 1]) == c))) s = (s + 1) & mask;
  return s;
}

bool NodeRegistry::may_hold(std::uint64_t h) const {
  const std::uint64_t bit = (h >> 32) & (64 * occupied_.size() - 1);
  return (occupied_[bit / 64] >> (bit % 64)) & 1;
}

void NodeRegistry::mark(std::uint64_t h) {
  const std::uint64_t bit = (h >> 32) & (64 * occupied_.size() - 1);
  occupied_[bit / 64] |= std::uint64_t{1} << (bit % 64);
}

std::uint32_t NodeRegistry::find_in(const Cell& c, kernel::Vec3 p) const {
  const std::uint64_t h = hash(c);
  if (!may_hold(h)) return 0;  // an empty cell, known without probing the table
  for (std::uint32_t id = head(slot_of(c, h)); id != 0; id = next_[id - 1])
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
  const Cell c = cell_of(p);
  const std::uint64_t h = hash(c);
  const std::size_t s = slot_of(c, h);
  if (slots_[s] == 0) {
    slots_[s] = tag_of(h) | id;
    mark(h);
    if (2 * ++cells_ > slots_.size()) grow();
  } else {
    std::uint32_t last = head(s);
    while (next_[last - 1] != 0) last = next_[last - 1];
    next_[last - 1] = id;
  }
  return id;
}

void NodeRegistry::grow() {
  std::vector<std::uint64_t> heads;
  heads.reserve(cells_);
  for (std::uint64_t e : slots_)
    if (e != 0) heads.push_back(e);
  slots_.assign(2 * slots_.size(), 0);
  occupied_.assign(slots_.size() / 8, 0);
  // The cells are distinct and a slot's place follows from its tag alone: each goes to the
  // first empty slot from there.
  const std::size_t mask = slots_.size() - 1;
  for (std::uint64_t e : heads) {
    std::size_t s = (e >> 32) & mask;
    while (slots_[s] != 0) s = (s + 1) & mask;
    slots_[s] = e;
    mark(e);  // the tag is the upper half of the hash
  }
}

}  // namespace vtm::hexmesh
