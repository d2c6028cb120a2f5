// SPDX-License-Identifier: AGPL-3.0-or-later
/// The sweepable-cell reasoner (paper §3.6, "Other decomposition reasoners have also been
/// developed to identify simple sweepable regions"): a residual cell is claimed for a
/// one-to-one sweep when two of its planar faces are opposite and equal (source and target)
/// and every other face is a wall along the sweep direction: a plane containing it or a
/// cylinder whose axis is parallel to it. Corner and junction blocks left between thin
/// sheets, and boss columns, are such cells. Tapered sweeps too: the two faces opposite but
/// not equal, every wall from one to the other, some of them slanted planes or cones about
/// the direction (a boss with a draft, a frustum, the slab of a countersink's cone).
#pragma once

#include <optional>

#include "kernel/model.h"
#include "reasoners/strategy.h"
#include "vt/analysis_topology.h"

namespace vtm::reasoners {

using kernel::contains_direction;  // the walls of a sweep by translation (kernel/surface.h)

/// The steepest wall a tapered sweep follows: 45 degrees off the sweep direction (a 90-degree
/// countersink's cone), and half a degree more for a cutting tool made a little wider than
/// the hole it cuts (models/README.md: tools reach past the faces they cut). Steeper walls
/// skew the hexes next to them beyond what a sweep should make (paper §4.4: "angles give
/// skewed elements").
inline constexpr double kMaxTaperRadians = 45.5 * 3.14159265358979323846 / 180;

/// Whether the surface is a wall a sweep along d can follow while its section grows or
/// shrinks (a tapered sweep): a cone whose axis is d, or a plane slanted to d, each at most
/// kMaxTaperRadians off d; a wall that contains d is not tapered. Pre: d unit.
bool tapers_along(const kernel::Surface& s, kernel::Vec3 d);

using vt::is_tapered;  // a wall tapers instead of containing the direction (vt/mesh_attributes.h)

/// Whether every wall of the plan is mappable along the sweep: it contains the direction, or
/// tapers along it (then every wall runs from the source's height to the target's); and it has one loop running
/// bottom, climbing, top, climbing (a level edge at the wall's lowest or highest height), or
/// a ring at each end (the walls hexmesh::mesh_cells maps).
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
