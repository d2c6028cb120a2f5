// SPDX-License-Identifier: AGPL-3.0-or-later
/// The fourth kind of failure, beside kernel/error.h's three: a command line that cannot be
/// carried out as given — an option value out of its domain, an output folder that is not
/// vtmesh's. The CLI exits 2 (bad command line) and nothing on disk is changed.
#pragma once

#include <stdexcept>

namespace vtm {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace vtm
