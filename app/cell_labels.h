// SPDX-License-Identifier: AGPL-3.0-or-later
/// Analysis entities as a reader can find them in the model: a face by its design face's name
/// (through the VT relation, paper §3.3) and a cell by its bounding box and faces. Shared by
/// `vtmesh decompose` (its listing) and `vtmesh mesh` (its refusals and self-check messages).
#pragma once

#include <cstddef>
#include <string>

#include "kernel/model.h"
#include "kernel/vec3.h"
#include "vt/analysis_topology.h"

namespace vtm::app {

/// "cube0:zmax#1 [5]": the design face hosting analysis face f and f's id, or
/// "parasite face [5]" for a face no design face hosts (a cut of the decomposition).
std::string face_label(const kernel::Model& m, const vt::AnalysisTopology& t, vt::AFaceId f);

/// A cell's extent: its face count and the bounding box of its edges' polylines.
struct CellExtent {
  std::size_t faces = 0;
  kernel::Vec3 lo, hi;
};
CellExtent cell_extent(const vt::AnalysisTopology& t, vt::ABodyId b);

/// "cell 12 (box (0, 0, 0) .. (5.64, 53.2, 55.6); 6 faces: cube0:xmin [25], parasite face [19], ...)":
/// every face of the cell, in the cell's face order; the box also holds the triangles of its
/// curved design faces (cell_extent sees only edges).
std::string cell_region(const kernel::Model& m, const vt::AnalysisTopology& t, vt::ABodyId b);

}  // namespace vtm::app
