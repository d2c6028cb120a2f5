// SPDX-License-Identifier: AGPL-3.0-or-later
/// Disjoint sets over 0..n-1 with path halving; the smallest index of a set represents it, so
/// results do not depend on the order of unions. ParityUnionFind also keeps, for every element,
/// its parity relative to its set's representative: "x and y are on the same side / on
/// opposite sides" constraints, checked for contradiction as they are added (a 2-colouring).
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace vtm::kernel {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

class ParityUnionFind {
 public:
  explicit ParityUnionFind(std::size_t n) : parent_(n), parity_(n, 0) { std::iota(parent_.begin(), parent_.end(), 0u); }
  /// The representative of x's set; `parity` gets x's parity relative to it.
  std::uint32_t find(std::uint32_t x, int& parity) {
    int p = 0;
    std::uint32_t r = x;
    while (parent_[r] != r) p ^= parity_[r], r = parent_[r];
    // Path compression: every element on the path points at r with its own parity.
    for (int q = p; parent_[x] != x;) {
      const std::uint32_t next = parent_[x];
      const int step = parity_[x];
      parent_[x] = r, parity_[x] = static_cast<char>(q);
      q ^= step, x = next;
    }
    parity = p;
    return r;
  }
  /// Records parity(a) ^ parity(b) == p (0: same side, 1: opposite sides). Returns false,
  /// changing nothing, if that contradicts the constraints recorded before.
  bool unite(std::uint32_t a, std::uint32_t b, int p) {
    int pa = 0, pb = 0;
    a = find(a, pa);
    b = find(b, pb);
    if (a == b) return (pa ^ pb) == p;
    if (a > b) std::swap(a, b);
    parent_[b] = a, parity_[b] = static_cast<char>(pa ^ pb ^ p);
    return true;
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<char> parity_;  // relative to parent_
};

}  // namespace vtm::kernel
