// SPDX-License-Identifier: AGPL-3.0-or-later
/// The sweepable-cell reasoner (paper §3.6, "Other decomposition reasoners have also been
/// developed to identify simple sweepable regions"): a residual cell is claimed for a
/// one-to-one sweep when two of its planar faces are opposite and equal (source and target)
/// and every other face is a wall along the sweep direction: a plane containing it or a
/// cylinder whose axis is parallel to it. Corner and junction blocks left between thin
/// sheets, and boss columns, are such cells.
#pragma once

#include <optional>

#include "kernel/model.h"
#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"

namespace vtm::reasoners {

/// Whether the surface contains every line along d: a plane parallel to d, a cylinder whose
/// axis is d. Pre: d unit.
bool contains_direction(const kernel::Surface& s, kernel::Vec3 d);

/// Whether every wall of the plan contains the sweep direction and is mappable along it: one
/// loop running bottom, climbing, top, climbing (a level edge at the wall's lowest or highest
/// height), or a ring at each end (the walls hexmesh::mesh_cells maps).
bool walls_contain(const vt::AnalysisTopology& t, const SweepPlan& plan);

/// Claims every alive cell of t that has no strategy yet and is sweepable (appends to
/// out.sweeps). Among the valid choices, source and target on the model's boundary win (an
/// interface face is a mapped wall of its neighbour), then the first source in id order.
void run_sweepable(const kernel::Model& design, const vt::AnalysisTopology& t, Decomposition& out);

/// The plan with its faces read from its cell again (after later operators split faces of
/// it): faces facing against the direction are the source side, along it the target side;
/// nullopt unless there is exactly one of each and every wall maps along the sweep.
std::optional<SweepPlan> refresh_plan(const vt::AnalysisTopology& t, SweepPlan plan);

}  // namespace vtm::reasoners
