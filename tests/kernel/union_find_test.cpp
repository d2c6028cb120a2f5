// SPDX-License-Identifier: AGPL-3.0-or-later
// Disjoint sets (kernel/union_find.h): representatives independent of the order of unions,
// and the parity version's 2-colouring with its contradictions.
#include <catch2/catch.hpp>

#include "kernel/union_find.h"

using namespace vtm::kernel;

TEST_CASE("kernel/union_find: the smallest element represents its set", "[kernel][unit]") {
  UnionFind a(5), b(5);
  a.unite(3, 4), a.unite(1, 4), a.unite(0, 2);
  b.unite(0, 2), b.unite(4, 1), b.unite(1, 3);
  for (std::uint32_t i = 0; i < 5; ++i) CHECK(a.find(i) == b.find(i));
  CHECK(a.find(4) == 1);
  CHECK(a.find(2) == 0);
}

TEST_CASE("kernel/union_find: parities follow the chain of constraints and refuse a contradiction", "[kernel][unit]") {
  ParityUnionFind u(6);
  CHECK(u.unite(0, 1, 1));  // opposite
  CHECK(u.unite(1, 2, 1));  // opposite: 2 is on 0's side
  CHECK(u.unite(3, 2, 0));  // same
  CHECK(u.unite(4, 5, 1));
  CHECK(u.unite(5, 3, 1));  // joins the two groups: 4 on 3's side
  int p0 = 0, p = 0;
  const auto r = u.find(0, p0);
  for (auto [x, side] : {std::pair{1u, 1}, {2u, 0}, {3u, 0}, {4u, 0}, {5u, 1}}) {
    CHECK(u.find(x, p) == r);
    CHECK((p ^ p0) == side);
  }
  CHECK(u.unite(2, 4, 0));   // agrees
  CHECK_FALSE(u.unite(0, 3, 1));  // 0 and 3 are on one side: refused
  CHECK(u.find(3, p) == r);
  CHECK((p ^ p0) == 0);            // and nothing changed
}
