// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/fuzz_sampler.h"

#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <map>
#include <set>

#include "kernel/error.h"

namespace vtm::io {
namespace {

const char* kModel = R"(
/* [Shape] */
a = 5;        // [2:0.5:10]
b = 0.5;      // [0:1]
c = 3;        // [1:1:5]
d = 0.2;      // [0:0.3:1]
flag = true;
opt = "x";    // [x, y, z]
size = 10;    // [10:Small, 20:Large]
free = 4;
vec = [1, 2];
/* [Hidden] */
h = 3;        // [1:1:9]
)";

// name -> value of one sample's "NAME=VALUE" list.
std::map<std::string, std::string> values(const std::vector<std::string>& defines) {
  std::map<std::string, std::string> out;
  for (const std::string& d : defines) out[d.substr(0, d.find('='))] = d.substr(d.find('=') + 1);
  return out;
}

}  // namespace

TEST_CASE("io/fuzz_sampler: uniform_index is in range, unbiased and the raw draw when it can be", "[io][unit]") {
  std::mt19937_64 rng(7), raw(7);
  for (int i = 0; i < 100; ++i) CHECK(uniform_index(rng, 1) == 0);
  for (int i = 0; i < 100; ++i) raw();
  // For n = 2^k no draw is rejected: the result is the raw draw mod n.
  for (int i = 0; i < 100; ++i) CHECK(uniform_index(rng, 8) == raw() % 8);
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 30000; ++i) ++counts.at(uniform_index(rng, 3));
  for (int c : counts) CHECK(std::abs(c - 10000) < 400);
  for (int i = 0; i < 1000; ++i) {
    const double u = uniform_unit(rng);
    CHECK(u >= 0);
    CHECK(u < 1);
  }
  CHECK_THROWS_AS(uniform_index(rng, 0), ContractError);
}

TEST_CASE("io/fuzz_sampler: values on the step grid, inside the ranges, options and bools", "[io][unit]") {
  const auto params = parse_parameters(kModel);
  const auto samples = draw_samples(params, {}, 1, 400);
  REQUIRE(samples.size() == 400);
  std::map<std::string, std::set<std::string>> seen;
  for (const auto& s : samples) {
    const auto v = values(s);
    CHECK(v.size() == 7);  // a b c d flag opt size; not free, vec (no range) nor h (Hidden)
    for (const auto& [name, value] : v) seen[name].insert(value);
    const double b = std::stod(v.at("b"));
    CHECK(b >= 0);
    CHECK(b <= 1);
    CHECK(fmt::format("{:.6g}", b) == v.at("b"));  // 6 significant digits: the text is the value
  }
  CHECK(seen["a"] == std::set<std::string>{"2.0", "2.5", "3.0", "3.5", "4.0", "4.5", "5.0", "5.5", "6.0",
                                           "6.5", "7.0", "7.5", "8.0", "8.5", "9.0", "9.5", "10.0"});
  CHECK(seen["c"] == std::set<std::string>{"1", "2", "3", "4", "5"});
  CHECK(seen["d"] == std::set<std::string>{"0.0", "0.3", "0.6", "0.9"});
  CHECK(seen["flag"] == std::set<std::string>{"false", "true"});
  CHECK(seen["opt"] == std::set<std::string>{"\"x\"", "\"y\"", "\"z\""});
  CHECK(seen["size"] == std::set<std::string>{"10", "20"});
  CHECK(seen["b"].size() > 300);  // continuous
  CHECK(seen.count("free") == 0);
  CHECK(seen.count("h") == 0);
}

TEST_CASE("io/fuzz_sampler: a seed gives the same samples, another seed others", "[io][unit]") {
  const auto params = parse_parameters(kModel);
  CHECK(draw_samples(params, {}, 42, 50) == draw_samples(params, {}, 42, 50));
  CHECK(draw_samples(params, {}, 42, 50) != draw_samples(params, {}, 43, 50));
  // The first samples do not depend on how many are drawn.
  const auto ten = draw_samples(params, {}, 42, 10);
  const auto fifty = draw_samples(params, {}, 42, 50);
  CHECK(std::equal(ten.begin(), ten.end(), fifty.begin()));
}

TEST_CASE("io/fuzz_sampler: a pin fixes its parameter and leaves the others as they were", "[io][unit]") {
  const auto params = parse_parameters(kModel);
  const auto free_samples = draw_samples(params, {}, 5, 30);
  const auto pinned = draw_samples(params, {{"c", "4"}, {"free", "9"}}, 5, 30);
  for (std::size_t i = 0; i < pinned.size(); ++i) {
    auto p = values(pinned[i]), f = values(free_samples[i]);
    CHECK(p.at("c") == "4");
    CHECK(p.at("free") == "9");
    p.erase("c"), p.erase("free"), f.erase("c");
    CHECK(p == f);
  }
  std::vector<std::string> names;  // in the model's parameter order
  for (const std::string& d : pinned[0]) names.push_back(d.substr(0, d.find('=')));
  CHECK(names == std::vector<std::string>{"a", "b", "c", "d", "flag", "opt", "size", "free"});
}

TEST_CASE("io/fuzz_sampler: a pin of an unknown name is refused, naming it", "[io][unit]") {
  const auto params = parse_parameters(kModel);
  CHECK_NOTHROW(validate_pins(params, {{"a", "3"}, {"h", "2"}}, "m.scad"));
  CHECK_THROWS_WITH(validate_pins(params, {{"wdith", "3"}}, "m.scad"),
                    Catch::Contains("m.scad") && Catch::Contains("wdith") && Catch::Contains("flag"));
  CHECK_THROWS_AS(validate_pins(params, {{"a", "3"}, {"a", "4"}}, "m.scad"), InputError);
}

}  // namespace vtm::io
