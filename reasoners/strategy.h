// SPDX-License-Identifier: AGPL-3.0-or-later
/// Meshing strategies that the decomposition reasoners attach to analysis cells (paper §3.2:
/// "the output is splitting information ... and a meshing strategy attribute").
#pragma once

#include <string>
#include <vector>

#include "kernel/vec3.h"
#include "vt/analysis_topology.h"
#include "vt/mesh_attributes.h"

namespace vtm::reasoners {

/// One-to-one sweep of a cell (§3.4: source faces are paved or mapped, walls mapped; §3.5).
using SweepPlan = vt::SweepAttributes;

/// What the reasoners leave: a strategy per claimed cell, the residual cells, and notes on
/// what was tried and refused (pairs that were not thin, cuts that are not supported).
struct Decomposition {
  std::vector<SweepPlan> sweeps;
  std::vector<vt::ABodyId> residual;   // alive cells without a strategy, ascending
  std::vector<std::string> notes;
  std::vector<std::string> sequence;   // the reasoners that made it, in order
};

}  // namespace vtm::reasoners
