// SPDX-License-Identifier: AGPL-3.0-or-later
// read_bdf_lenient: the deck as far as it can be read, and every problem as an issue.
#include <catch2/catch.hpp>

#include <fstream>

#include "io/bdf.h"
#include "kernel/error.h"
#include "tests/support/test_paths.h"

namespace vtm::io {

TEST_CASE("io/bdf_lenient: problems are issues, duplicates and dangling ids are kept", "[io][unit]") {
  test::TempDir dir("vtm-lenient");
  const auto deck = dir.path() / "d.bdf";
  std::ofstream(deck) << "BEGIN BULK\n"
                         "GRID,1,,0.,0.,0.\n"
                         "GRID,2,,1.,0.,0.\n"
                         "GRID,2,,1.,0.,0.\n"
                         "GRID,3,5,0.,1.,0.\n"
                         "GRID,4,,0.,0.,abc\n"
                         "+,1\n"
                         "INCLUDE 'other.bdf'\n"
                         "CTETRA,7,1,1,2,3,99\n"
                         "CTETRA,7,1,1,2,3,4,5,6\n"
                         ",8,9,10,11\n"
                         "ENDDATA\n";
  REQUIRE_THROWS_AS(read_bdf(deck), InputError);
  const BdfLenientDeck r = read_bdf_lenient(deck);
  REQUIRE(r.errors.size() == 2);
  CHECK(r.errors[0] == BdfIssue{6, "GRID", 4, "GRID 4: X3 'abc' is not a real"});
  CHECK(r.errors[1].card == "INCLUDE");
  REQUIRE(r.notes.size() == 2);
  CHECK(r.notes[0].line == 5);
  CHECK(r.notes[0].cause.find("CP '5'") != std::string::npos);
  CHECK(r.notes[1].cause.find("higher-order") != std::string::npos);
  const auto& m = r.deck.mesh;
  REQUIRE(m.nodes.size() == 4);  // GRID 2 twice, GRID 4 left out
  CHECK(m.nodes[1].id == 2);
  CHECK(m.nodes[2].id == 2);
  REQUIRE(m.elements.size() == 2);
  CHECK(m.elements[0].nodes[3] == 99);  // dangling, kept for the checker to report
  CHECK(m.elements[1].nodes[3] == 4);   // the corners of the 10-node tet
}

TEST_CASE("io/bdf_lenient: an orphan continuation is an issue, and a missing file throws", "[io][unit]") {
  test::TempDir dir("vtm-lenient");
  const auto deck = dir.path() / "d.bdf";
  std::ofstream(deck) << "+,1,2\nGRID,1,,0.,0.,0.\n";
  const BdfLenientDeck r = read_bdf_lenient(deck);
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].line == 1);
  CHECK(r.deck.mesh.nodes.size() == 1);
  CHECK_THROWS_AS(read_bdf_lenient(dir.path() / "missing.bdf"), IoError);
}

}  // namespace vtm::io
