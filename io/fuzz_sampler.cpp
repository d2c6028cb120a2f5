// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/fuzz_sampler.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "kernel/error.h"

namespace vtm::io {
namespace {

// The fewest decimals (<= 9) that write x to within 1e-6 of its last digit.
int decimals_of(double x) {
  for (int d = 0; d < 9; ++d) {
    const double scaled = x * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6) return d;
  }
  return 9;
}

std::string grid_value(const Range& r, std::mt19937_64& rng) {
  const auto steps = static_cast<std::uint64_t>(std::floor((r.max - r.min) / r.step + 1e-9));
  const std::uint64_t k = uniform_index(rng, steps + 1);
  const int d = std::max(decimals_of(r.min), decimals_of(r.step));
  double v = r.min + static_cast<double>(k) * r.step;
  if (std::abs(v) < 0.5 * std::pow(10.0, -d)) v = 0;  // never "-0.0"
  return fmt::format("{:.{}f}", v, d);
}

std::string continuous_value(const Range& r, std::mt19937_64& rng) {
  const double v = r.min + uniform_unit(rng) * (r.max - r.min);
  return fmt::format("{:.6g}", std::clamp(v, r.min, r.max));
}

std::string draw(const ModelParameter& p, std::mt19937_64& rng) {
  if (p.kind == "bool") return uniform_index(rng, 2) ? "true" : "false";
  if (!p.options.empty()) {
    const std::string& o = p.options[uniform_index(rng, p.options.size())];
    // A string's options are written bare ([S, M, L]); -D needs the literal ("S").
    return p.kind == "string" && (o.empty() || o.front() != '"') ? "\"" + o + "\"" : o;
  }
  return p.range->step > 0 ? grid_value(*p.range, rng) : continuous_value(*p.range, rng);
}

}  // namespace

std::uint64_t uniform_index(std::mt19937_64& rng, std::uint64_t n) {
  VTM_REQUIRE(n >= 1, "uniform_index: n must be >= 1");
  // Draws below 2^64 mod n are rejected: the rest are a whole number of runs of n.
  const std::uint64_t threshold = (std::uint64_t{0} - n) % n;
  for (;;) {
    const std::uint64_t x = rng();
    if (x >= threshold) return x % n;
  }
}

double uniform_unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

bool is_sampled(const ModelParameter& p) {
  if (p.group == "Hidden") return false;
  if (p.kind == "bool") return true;
  if (!p.options.empty()) return true;
  return p.kind == "number" && p.range && p.range->max >= p.range->min && std::isfinite(p.range->min) &&
         std::isfinite(p.range->max) && std::isfinite(p.range->step) && p.range->step >= 0;
}

void validate_pins(const std::vector<ModelParameter>& params, const std::vector<Override>& pins,
                   const std::string& model) {
  std::set<std::string> seen;
  for (const Override& pin : pins) {
    const bool known = std::any_of(params.begin(), params.end(), [&](const auto& p) { return p.name == pin.name; });
    if (!known) {
      std::string names;
      for (const ModelParameter& p : params) names += (names.empty() ? "" : ", ") + p.name;
      throw InputError(fmt::format("{}: -D {}: the model has no parameter '{}' (it has: {})", model, pin.name,
                                   pin.name, names));
    }
    if (!seen.insert(pin.name).second)
      throw InputError(fmt::format("{}: -D {}: the parameter is pinned twice", model, pin.name));
  }
}

std::vector<std::vector<std::string>> draw_samples(const std::vector<ModelParameter>& params,
                                                   const std::vector<Override>& pins, std::uint64_t seed,
                                                   std::size_t n) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<std::string>> samples(n);
  for (auto& sample : samples) {
    for (const ModelParameter& p : params) {
      const auto pin = std::find_if(pins.begin(), pins.end(), [&](const Override& o) { return o.name == p.name; });
      std::string value;
      if (is_sampled(p)) value = draw(p, rng);
      if (pin != pins.end()) value = pin->value;
      if (!value.empty()) sample.push_back(p.name + "=" + value);
    }
  }
  return samples;
}

}  // namespace vtm::io
