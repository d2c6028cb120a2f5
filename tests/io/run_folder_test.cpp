// SPDX-License-Identifier: AGPL-3.0-or-later
// io/run_folder.h through its API (tests/app/run_folder_test.cpp runs the binary).
#include "io/run_folder.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

#include "kernel/error.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

}  // namespace

TEST_CASE("io/run_folder: an abandoned run leaves no RUN.tmp and the earlier run as it was", "[io][unit]") {
  test::TempDir dir;
  const fs::path run = dir.path() / "run";
  {
    io::RunFolder first(run, {"a.txt"});
    first.start();
    std::ofstream(first.file("a.txt"), std::ios::binary) << "earlier";
    REQUIRE_FALSE(first.commit());
  }
  io::RunFolder second(run, {"a.txt"});
  second.start();
  std::ofstream(second.file("a.txt"), std::ios::binary) << "unfit";
  CHECK(fs::exists(dir.path() / "run.tmp"));
  second.abandon();
  CHECK_FALSE(fs::exists(dir.path() / "run.tmp"));
  CHECK(entries(dir.path()) == 1);
  CHECK(read(run / "a.txt") == "earlier");
  CHECK_THROWS_AS(second.file("a.txt"), ContractError);  // no longer open
  // Started again, it is an ordinary run.
  second.start();
  std::ofstream(second.file("a.txt"), std::ios::binary) << "later";
  CHECK(second.commit());
  CHECK(read(run / "a.txt") == "later");
  second.abandon();  // after a commit: nothing to remove
  CHECK(read(run / "a.txt") == "later");
}
