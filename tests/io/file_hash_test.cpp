// SPDX-License-Identifier: AGPL-3.0-or-later
// io/file_hash: FNV-1a 64, the hash of a model's source and of a run's decks.
#include <catch2/catch.hpp>

#include <fstream>

#include "io/file_hash.h"
#include "io/openscad.h"
#include "kernel/error.h"
#include "tests/support/test_paths.h"

using namespace vtm;

TEST_CASE("io/file_hash: FNV-1a 64 of the bytes, in pieces or whole, from a file or memory", "[io][unit]") {
  io::Fnv1a64 empty;
  CHECK(empty.hex() == "cbf29ce484222325");  // the offset basis: the hash of no bytes
  io::Fnv1a64 a, b;
  a.feed("a");
  CHECK(a.hex() == "af63dc4c8601ec8c");  // the published FNV-1a 64 of "a"
  b.feed("foo");
  b.feed("bar");
  io::Fnv1a64 whole;
  whole.feed("foobar");
  CHECK(b.hex() == whole.hex());
  CHECK(whole.hex() == "85944171f73967e8");  // FNV-1a 64 of "foobar"
  test::TempDir dir;
  const auto file = dir.path() / "deck.bdf";
  std::string big(3 << 20, 'x');  // more than one read block
  big += "end";
  std::ofstream(file, std::ios::binary) << big;
  io::Fnv1a64 mem;
  mem.feed(big);
  CHECK(io::file_hash(file) == mem.hex());
  std::ofstream(file, std::ios::binary | std::ios::app) << "\n";
  CHECK(io::file_hash(file) != mem.hex());
  CHECK_THROWS_AS(io::file_hash(dir.path() / "missing.bdf"), IoError);
  // model_source_hash is the same hash over the source and its sorted overrides.
  io::Fnv1a64 src;
  src.feed("cube(t);");
  src.feed("t");
  src.feed("=");
  src.feed("2");
  CHECK(io::model_source_hash("cube(t);", {{"t", "2"}}) == src.hex());
}
