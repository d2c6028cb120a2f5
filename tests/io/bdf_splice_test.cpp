// SPDX-License-Identifier: AGPL-3.0-or-later
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <fstream>
#include <set>
#include <sstream>

#include "io/bdf.h"
#include "io/bdf_diff.h"
#include "io/stl.h"
#include "kernel/error.h"
#include "tests/support/external_tools.h"
#include "tests/support/mesh_fixtures.h"
#include "tests/support/test_paths.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;
using hexmesh::Element;
using hexmesh::ElementType;
using hexmesh::Mesh;
using hexmesh::Node;
using test::shell_quoted;

std::uint32_t block_node(int i, int j, int k) { return static_cast<std::uint32_t>(1 + i + 5 * (j + 3 * k)); }

// The 4 x 2 x 2 block (45 nodes, 16 hexes) in three collectors:
//
//   x = 0     1     2     3     4
//       | P1  |    P2     | P3  |      PID 2 spans two slabs; its nodes at x = 2 are used
//       |     |     .     |     |      by PID 2 only
Mesh slab_block() {
  Mesh m = test::structured_block(4, 2, 2);
  for (Element& e : m.elements) e.property = e.property == 1 ? 1 : (e.property == 4 ? 3 : 2);
  return m;
}

// PID 2 re-meshed with 3 layers at x = 1, 1.75, 2.5, 3: the interface nodes at x = 1 and 3
// keep their ids (frozen), 18 new nodes (46..63), 12 new hexes (17..28); the 9 nodes at
// x = 2 become unused.
BdfSplice remesh_pid2() {
  BdfSplice s;
  s.replaced_pids = {2};
  const double xs[] = {1, 1.75, 2.5, 3};
  const auto node = [](int p, int j, int k) {
    if (p == 0) return block_node(1, j, k);
    if (p == 3) return block_node(3, j, k);
    return static_cast<std::uint32_t>(46 + (p - 1) * 9 + j + 3 * k);
  };
  for (int p = 1; p <= 2; ++p)
    for (int k = 0; k <= 2; ++k)
      for (int j = 0; j <= 2; ++j) s.replacement.nodes.push_back({node(p, j, k), {xs[p], double(j), double(k)}});
  std::sort(s.replacement.nodes.begin(), s.replacement.nodes.end(),
            [](const Node& a, const Node& b) { return a.id < b.id; });
  std::uint32_t id = 17;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int p = 0; p < 3; ++p)
        s.replacement.elements.push_back(
            {id++, ElementType::Hex8, 2,
             {node(p, j, k), node(p + 1, j, k), node(p + 1, j + 1, k), node(p, j + 1, k),
              node(p, j, k + 1), node(p + 1, j, k + 1), node(p + 1, j + 1, k + 1), node(p, j + 1, k + 1)}});
  return s;
}

// The element cards (with their continuation lines) of `pids`, in file order.
std::vector<std::string> element_cards(const std::string& deck, const std::set<int>& pids) {
  std::vector<std::string> cards;
  std::istringstream in(deck);
  bool keep = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("+", 0) == 0) {
      if (keep) cards.back() += "\n" + line;
      continue;
    }
    keep = (line.rfind("CHEXA", 0) == 0 || line.rfind("CPENTA", 0) == 0) &&
           pids.count(std::stoi(line.substr(16, 8)));
    if (keep) cards.push_back(line);
  }
  return cards;
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

/// The PIDs that `vtmesh diff` (io/bdf_diff.h) does not find untouched.
std::set<std::uint32_t> touched_pids(const BdfDiff& d) {
  std::set<std::uint32_t> out;
  for (const auto& [pid, p] : d.pids)
    if (!p.untouched()) out.insert(pid);
  return out;
}

struct Decks {
  test::TempDir dir{"vtm-splice"};
  fs::path old_deck = dir.path() / "old.bdf";
  fs::path new_deck = dir.path() / "new.bdf";
  Mesh old_mesh = slab_block();
  Decks() { write_bdf(old_deck, old_mesh, test::properties_for(old_mesh)); }
};

}  // namespace

TEST_CASE("io/bdf_splice: a re-meshed collector replaces the old one in place", "[io][slow]") {
  Decks d;
  const BdfSplice s = remesh_pid2();
  const BdfSpliceStats stats = splice_bdf(d.old_deck, d.new_deck, s);
  CHECK(stats == BdfSpliceStats{.kept_elements = 8, .removed_elements = 8, .added_elements = 12,
                                .kept_nodes = 36, .updated_nodes = 0, .added_nodes = 18,
                                .removed_nodes = 9});
  // The expected mesh: kept nodes and elements plus the new ones.
  Mesh expected;
  for (const Node& n : d.old_mesh.nodes)
    if (n.point.x != 2) expected.nodes.push_back(n);
  for (const Element& e : d.old_mesh.elements)
    if (e.property != 2) expected.elements.push_back(e);
  expected.nodes.insert(expected.nodes.end(), s.replacement.nodes.begin(), s.replacement.nodes.end());
  expected.elements.insert(expected.elements.end(), s.replacement.elements.begin(), s.replacement.elements.end());
  const BdfDeck back = read_bdf(d.new_deck);
  CHECK(back.mesh == expected);
  CHECK(back.properties == test::properties_for(d.old_mesh));
  // Untouched collectors byte for byte; one header for the new PID 2 collector.
  const std::string old_text = test::read_bytes(d.old_deck), new_text = test::read_bytes(d.new_deck);
  CHECK(element_cards(new_text, {1, 3}) == element_cards(old_text, {1, 3}));
  CHECK(element_cards(new_text, {1, 3}).size() == 8);
  CHECK(count_of(new_text, "$ Mesh collector PID 2: cell 2\nCHEXA         17       2") == 1);
  CHECK(count_of(new_text, "$ Mesh collector PID") == 3);
  // New GRIDs follow the last old one.
  CHECK(new_text.find("GRID          45") < new_text.find("GRID          46"));
  CHECK(new_text.find("GRID          63") < new_text.find("$ Mesh collector PID 1"));
  // The independent checker: still a valid block, and only PID 2 changed.
  const test::Surface surface = test::boundary_surface(d.old_mesh);
  write_stl(d.dir.path() / "block.stl", surface.points, surface.triangles);
  const auto r = test::vtmesh_check(d.dir.path(), shell_quoted(d.new_deck) + " --ref " +
                                                     shell_quoted(d.dir.path() / "block.stl"));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  const BdfDiff j = diff_bdf(d.old_deck, d.new_deck);
  CHECK(j.nodes.removed == 9);
  CHECK(j.nodes.added == 18);
  CHECK(j.nodes.moved == 0);
  CHECK(j.elements.kept == 8);
  CHECK(j.elements.removed == 8);
  CHECK(j.elements.added == 12);
  CHECK(j.elements.changed() == 0);
  CHECK(touched_pids(j) == std::set<std::uint32_t>{2});  // PIDs 1 and 3 untouched; the control: 2 changed
}

TEST_CASE("io/bdf_splice: moved GRIDs, a new collector and a new property card", "[io][slow]") {
  Decks d;
  // PID 3 (x in [3, 4]) becomes 8 wedges: the first of each hex's pair stays in PID 3, the
  // second goes to the new PID 7. GRID 25 at (4, 1, 1), used by PID 3 only, moves outwards.
  BdfSplice s;
  s.replaced_pids = {3, 7};
  s.properties = {{3, "PSOLID", "slab 3 as wedges"}, {7, "PSOLID", "wedges"}};
  s.replacement.nodes = {{25, {4.25, 1, 1}}};
  std::uint32_t id = 17;
  for (const Element& h : d.old_mesh.elements) {
    if (h.property != 3) continue;
    const auto& n = h.nodes;  // bottom 0-1-2-3 split along 0-2
    s.replacement.elements.push_back({id++, ElementType::Wedge6, 3, {n[0], n[1], n[2], n[4], n[5], n[6]}});
    s.replacement.elements.push_back({id++, ElementType::Wedge6, 7, {n[0], n[2], n[3], n[4], n[6], n[7]}});
  }
  const BdfSpliceStats stats = splice_bdf(d.old_deck, d.new_deck, s);
  CHECK(stats == BdfSpliceStats{.kept_elements = 12, .removed_elements = 4, .added_elements = 8,
                                .kept_nodes = 44, .updated_nodes = 1, .added_nodes = 0,
                                .removed_nodes = 0});
  const BdfDeck back = read_bdf(d.new_deck);
  CHECK(back.properties == std::vector<BdfProperty>{{1, "PSOLID", "cell 1"}, {2, "PSOLID", "cell 2"},
                                                    {3, "PSOLID", "slab 3 as wedges"}, {7, "PSOLID", "wedges"}});
  CHECK(back.mesh.nodes[24] == Node{25, {4.25, 1, 1}});
  CHECK(back.mesh.elements.size() == 20);
  const std::string text = test::read_bytes(d.new_deck);
  CHECK(count_of(text, "$ PID 3: slab 3 as wedges\nPSOLID         3       1\n"
                       "$ PID 7: wedges\nPSOLID         7       1\nGRID") == 1);
  CHECK(count_of(text, "cell 3") == 0);
  CHECK(text.find("$ Mesh collector PID 3: slab 3 as wedges") < text.find("$ Mesh collector PID 7: wedges"));
  CHECK(text.find("$ Mesh collector PID 7: wedges") < text.find("ENDDATA"));
  const auto r = test::vtmesh_check(d.dir.path(), shell_quoted(d.new_deck));
  INFO(r.output);
  CHECK(r.exit_code == 0);
  const BdfDiff j = diff_bdf(d.old_deck, d.new_deck);
  CHECK(j.nodes.moved == 1);
  CHECK(j.elements.added == 8);
  CHECK(touched_pids(j) == std::set<std::uint32_t>{3, 7});
}

TEST_CASE("io/bdf_splice: other lines survive byte for byte, splicing in place works",
          "[io][unit]") {
  Decks d;
  const std::string head = "SOL 101\nCEND\nTITLE = spliced\n  DISP = ALL\n";
  const std::string tail = "$ after the bulk data\nnot bulk data at all\n";
  std::string text = test::read_bytes(d.old_deck);
  text.insert(text.find("GRID           1"), "SPC1           1     123       1\r\n");
  std::ofstream(d.old_deck, std::ios::binary) << head << text << tail;
  const std::string before = test::read_bytes(d.old_deck);
  splice_bdf(d.old_deck, d.old_deck, remesh_pid2());
  const std::string after = test::read_bytes(d.old_deck);
  const auto prefix = before.substr(0, before.find("GRID           1"));  // through SPC1
  CHECK(after.substr(0, prefix.size()) == prefix);
  CHECK(after.substr(after.size() - tail.size() - 8) == "ENDDATA\n" + tail);
  CHECK(read_bdf(d.old_deck).mesh.elements.size() == 20);
}

TEST_CASE("io/bdf_splice: drop_unused_nodes = false keeps the deprecated GRIDs", "[io][unit]") {
  Decks d;
  BdfSplice s = remesh_pid2();
  s.drop_unused_nodes = false;
  s.removed_nodes = {block_node(2, 1, 1)};  // one of them, by name
  const BdfSpliceStats stats = splice_bdf(d.old_deck, d.new_deck, s);
  CHECK(stats.removed_nodes == 1);
  CHECK(stats.kept_nodes == 44);
  CHECK(read_bdf(d.new_deck).mesh.nodes.size() == 44 + 18);
}

TEST_CASE("io/bdf_splice: a deleted collector's property card goes with it when asked", "[io][unit]") {
  Decks d;
  BdfSplice s;  // PID 3 deleted: its elements dropped, nothing in its place
  s.replaced_pids = {3};
  SECTION("by default its card stays") {
    splice_bdf(d.old_deck, d.new_deck, s);
    const BdfDeck back = read_bdf(d.new_deck);
    CHECK(back.properties.size() == 3);
    CHECK(back.mesh.elements.size() == 12);
  }
  SECTION("drop_emptied_properties: its card and its comment go, the others stay byte for byte") {
    s.drop_emptied_properties = true;
    splice_bdf(d.old_deck, d.new_deck, s);
    const BdfDeck back = read_bdf(d.new_deck);
    REQUIRE(back.properties.size() == 2);
    CHECK(back.properties[0].id == 1);
    CHECK(back.properties[1].id == 2);
    CHECK(back.mesh.elements.size() == 12);
    const std::string text = test::read_bytes(d.new_deck);
    CHECK(text.find("$ PID 3:") == std::string::npos);
    CHECK(text.find("PSOLID         3") == std::string::npos);
    CHECK(text.find("$ PID 2:") != std::string::npos);
  }
}

TEST_CASE("io/bdf_splice: inconsistent splices fail and leave the new deck alone", "[io][unit]") {
  Decks d;
  std::ofstream(d.new_deck) << "previous";
  const auto fails = [&](const BdfSplice& s, const std::string& why) {
    INFO(why);
    CHECK_THROWS_WITH(splice_bdf(d.old_deck, d.new_deck, s),
                      Catch::Matchers::StartsWith("splice_bdf: '" + d.old_deck.string() + "'") &&
                          Catch::Matchers::Contains(why));
    CHECK_THROWS_AS(splice_bdf(d.old_deck, d.new_deck, s), InputError);
    CHECK(test::read_bytes(d.new_deck) == "previous");
  };
  BdfSplice s = remesh_pid2();
  s.removed_nodes = {1};
  fails(s, "line 56: CHEXA 1 (PID 1, kept) uses GRID 1, which the splice removes");
  s = remesh_pid2();
  s.replacement.elements[0].nodes[0] = 999;
  fails(s, "replacement element 17 uses GRID 999, which neither the deck nor the replacement has");
  s = remesh_pid2();
  s.replacement.elements.back().id = 99;
  s.replacement.elements.front().id = 1;
  std::sort(s.replacement.elements.begin(), s.replacement.elements.end(),
            [](const Element& a, const Element& b) { return a.id < b.id; });
  fails(s, "CHEXA 1 (PID 1, kept) has the id of a replacement element");
  s = remesh_pid2();
  s.replaced_pids.insert(8);
  for (Element& e : s.replacement.elements) e.property = 8;
  fails(s, "new collector PID 8 has no property card");
  s = remesh_pid2();
  s.replaced_pids = {3};
  CHECK_THROWS_AS(splice_bdf(d.old_deck, d.new_deck, s), ContractError);  // PID 2 not replaced
  CHECK(test::read_bytes(d.new_deck) == "previous");
}

}  // namespace vtm::io
