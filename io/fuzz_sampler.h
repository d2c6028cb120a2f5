// SPDX-License-Identifier: AGPL-3.0-or-later
/// The samples of a perturbation campaign (`vtmesh fuzz`): values drawn inside a model's
/// Customizer ranges (io/scad_params.h), as `-D NAME=VALUE` texts that reproduce them.
///
/// What is drawn, per parameter in file order:
///   number with a range, step > 0   a point of the grid min + k step (k = 0..K, min + K step
///                                   <= max), printed with the decimals of min and step
///   number with a range, step 0     uniform in [min, max], printed with 6 significant
///                                   digits: the printed text is the sample
///   options ([a, b, c])             one of the options, as written (a string parameter's
///                                   in double quotes, as -D needs them)
///   bool                            true or false (a bool's range is {false, true})
///   anything else, the "Hidden" group, and a parameter that is pinned: not drawn from
///   (pinned: the pin's value; others keep their defaults and are not in the list).
/// Random numbers: std::mt19937_64 seeded with the seed, mapped to ranges by our own code
/// (std:: distributions differ between standard libraries), so that a seed gives the same
/// samples on any machine. Every drawable parameter takes its draws whether or not it is
/// pinned, so a pin leaves the other parameters' values as they were.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "io/openscad.h"
#include "io/scad_params.h"

namespace vtm::io {

/// A uniform integer in [0, n) from `rng` by rejection (no modulo bias). Pre: n >= 1.
std::uint64_t uniform_index(std::mt19937_64& rng, std::uint64_t n);
/// A uniform real in [0, 1) with 53 random bits.
double uniform_unit(std::mt19937_64& rng);

/// Whether `p` is drawn from (see above).
bool is_sampled(const ModelParameter& p);

/// The "NAME=VALUE" texts of `n` samples (index 0..n-1), each listing the drawn parameters
/// and the pins in the model's parameter order.
/// Pre: every pin names a parameter of `params` (validate_pins), at most once.
/// Post: same arguments -> same result on any machine.
std::vector<std::vector<std::string>> draw_samples(const std::vector<ModelParameter>& params,
                                                   const std::vector<Override>& pins, std::uint64_t seed,
                                                   std::size_t n);

/// Throws InputError "<model>: -D <name>: ..." if a pin names no parameter of the model (the
/// message lists the names it has) or a name is pinned twice.
void validate_pins(const std::vector<ModelParameter>& params, const std::vector<Override>& pins,
                   const std::string& model);

}  // namespace vtm::io
