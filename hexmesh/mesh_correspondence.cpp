// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/mesh_correspondence.h"

#include <deque>
#include <set>
#include <string>
#include <utility>

namespace vtm::hexmesh {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;
Edge key(std::uint32_t a, std::uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

Diagnostic structure(const std::string& what) { return {"structure", "quad_correspondence: " + what, {}}; }

}  // namespace

Expected<std::map<std::uint32_t, std::uint32_t>> quad_correspondence(const Quads& source, const Quads& target,
                                                                    const std::map<std::uint32_t, std::uint32_t>& seeds) {
  if (source.size() != target.size())
    return structure(std::to_string(source.size()) + " source quads, " + std::to_string(target.size()) + " target quads");
  std::map<Edge, std::vector<std::size_t>> target_quads;  // edge -> quads holding it
  for (std::size_t i = 0; i < target.size(); ++i)
    for (int c = 0; c < 4; ++c) target_quads[key(target[i][c], target[i][(c + 1) % 4])].push_back(i);
  std::map<Edge, std::vector<std::size_t>> source_quads;
  for (std::size_t i = 0; i < source.size(); ++i)
    for (int c = 0; c < 4; ++c) source_quads[key(source[i][c], source[i][(c + 1) % 4])].push_back(i);

  std::map<std::uint32_t, std::uint32_t> map = seeds, inverse;
  for (const auto& [s, t] : seeds)
    if (!inverse.emplace(t, s).second) return structure("two seeds map onto target node " + std::to_string(t));
  auto bind = [&](std::uint32_t s, std::uint32_t t) {
    const auto [it, fresh] = map.emplace(s, t);
    if (!fresh) return it->second == t;
    const auto [jt, fresh_inv] = inverse.emplace(t, s);
    return fresh_inv || jt->second == s;
  };
  std::vector<char> done(source.size(), 0), used(target.size(), 0);
  // Maps source quad q through its edge at corner c, whose ends are mapped already.
  auto match = [&](std::size_t q, int c) -> bool {
    const auto& sq = source[q];
    const std::uint32_t a = map.at(sq[c]), b = map.at(sq[(c + 1) % 4]);
    const auto it = target_quads.find(key(a, b));
    if (it == target_quads.end()) return false;
    for (std::size_t tq : it->second) {
      if (used[tq]) continue;
      const auto& t = target[tq];
      int ia = 0;
      while (ia < 4 && t[ia] != a) ++ia;
      const int step = t[(ia + 1) % 4] == b ? 1 : 3;  // the same way round, or the other
      for (int k = 2; k < 4; ++k)
        if (!bind(sq[(c + k) % 4], t[(ia + step * k) % 4])) return false;
      used[tq] = 1;
      return true;
    }
    return false;
  };
  std::deque<std::size_t> queue;
  for (std::size_t q = 0; q < source.size(); ++q) queue.push_back(q);
  // Breadth first from the seeded quads: a quad waits until one of its edges is mapped.
  std::size_t stalled = 0;
  while (!queue.empty() && stalled <= queue.size()) {
    const std::size_t q = queue.front();
    queue.pop_front();
    if (done[q]) continue;
    // An edge with both ends mapped, preferring one whose image bounds a single unused quad
    // (two boundary nodes may also be joined by an interior chord).
    int c = 4;
    for (int e = 0; e < 4; ++e) {
      const auto a = map.find(source[q][e]), b = map.find(source[q][(e + 1) % 4]);
      if (a == map.end() || b == map.end()) continue;
      const auto it = target_quads.find(key(a->second, b->second));
      std::size_t free = 0;
      if (it != target_quads.end())
        for (std::size_t tq : it->second) free += !used[tq];
      if (c == 4 || free == 1) c = e;
      if (free == 1) break;
    }
    if (c == 4) {
      queue.push_back(q);
      ++stalled;
      continue;
    }
    if (!match(q, c)) return structure("source quad " + std::to_string(q) + " has no image in the target");
    done[q] = 1;
    stalled = 0;
    for (int e = 0; e < 4; ++e)
      for (std::size_t n : source_quads.at(key(source[q][e], source[q][(e + 1) % 4])))
        if (!done[n]) {
          // Move the neighbour to the front: breadth first over the mesh, not over the list.
          queue.push_front(n);
        }
  }
  for (std::size_t q = 0; q < source.size(); ++q)
    if (!done[q]) return structure("source quad " + std::to_string(q) + " is not reached from the seeds");
  return map;
}

}  // namespace vtm::hexmesh
