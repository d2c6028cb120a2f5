// SPDX-License-Identifier: AGPL-3.0-or-later
// vtmesh_shapes: the random thin-walled parts of tests/support/shape_generator.h as files.
//   vtmesh_shapes SEED                         the part of SEED on stdout
//   vtmesh_shapes --tags SEED                  its tags (feature kinds, relations, normal)
//   vtmesh_shapes --base S --count N --out DIR parts 1..N of campaign S: DIR/<seed>.scad with
//                                              seed = S * 1000003 + i; prints the seeds
// Exit 0, or 2 on a bad command line (the message says which argument), 3 if a file cannot be
// written.
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "tests/support/shape_generator.h"

namespace {

std::optional<std::uint64_t> number(const std::string& s) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

int usage(const std::string& why) {
  std::cerr << "vtmesh_shapes: " << why << "\n"
            << "usage: vtmesh_shapes [--tags] SEED | vtmesh_shapes --base S --count N --out DIR\n";
  return 2;
}

int write_campaign(std::uint64_t base, std::uint64_t count, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  for (std::uint64_t i = 1; i <= count; ++i) {
    const std::uint64_t seed = vtm::test::campaign_seed(base, i);
    const std::filesystem::path file = dir / (std::to_string(seed) + ".scad");
    std::ofstream out(file);
    out << vtm::test::random_part(seed).to_scad();
    if (!out.flush()) {
      std::cerr << "vtmesh_shapes: cannot write '" << file.string() << "'\n";
      return 3;
    }
    std::cout << seed << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--tags") {
    const auto seed = number(args[1]);
    if (!seed) return usage("SEED '" + args[1] + "' is not a non-negative integer");
    for (const std::string& t : vtm::test::random_part(*seed).tags) std::cout << t << "\n";
    return 0;
  }
  if (args.size() == 1) {
    const auto seed = number(args[0]);
    if (!seed) return usage("SEED '" + args[0] + "' is not a non-negative integer");
    std::cout << vtm::test::random_part(*seed).to_scad();
    return 0;
  }
  std::optional<std::uint64_t> base, count;
  std::optional<std::filesystem::path> out;
  for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
    if (args[i] == "--base") base = number(args[i + 1]);
    else if (args[i] == "--count") count = number(args[i + 1]);
    else if (args[i] == "--out") out = args[i + 1];
    else return usage("unknown argument '" + args[i] + "'");
    if ((args[i] == "--base" && !base) || (args[i] == "--count" && !count))
      return usage(args[i] + " '" + args[i + 1] + "' is not a non-negative integer");
  }
  if (args.size() % 2 != 0 || !base || !count || !out) return usage("give SEED, or --base, --count and --out");
  return write_campaign(*base, *count, *out);
}
