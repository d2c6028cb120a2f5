// SPDX-License-Identifier: AGPL-3.0-or-later
/// Element sizes a model cannot take, refused with a message a user can act on:
///  - too fine: more than kMaxElements hexes, estimated from the model's volume V and area A
///    as V / h^3 + A / h^2 (the interior, plus the layers every sheet gets at least), before
///    anything is allocated; the message gives the smallest size within the limit;
///  - too coarse for a face: the quad mesher fails on a source face with the boundary nodes
///    the recipe gave it (a hole's ring of 4 nodes, a loop too coarse for the room between
///    two holes). The message names the face by its design name and the largest size, among
///    h / 1.25^k, with which the whole model meshes.
#pragma once

#include <optional>
#include <string>

#include "app/pipeline.h"
#include "hexmesh/cell_mesher.h"

namespace vtm::app {

inline constexpr double kMaxElements = 1e8;

/// The estimate above. Pre: size > 0.
double estimated_hexes(const kernel::Model& m, double size);

/// Throws InputError naming the model, the size, the estimate and the smallest size within
/// the limit if estimated_hexes(m, size) > kMaxElements. size 0 (the default) is always fine.
void check_element_budget(const kernel::Model& m, double size, const std::string& model);

/// recipe + mesh_cells of a decomposed pipeline at another size (the decomposition does not
/// depend on the size). Throws InputError if the recipe cannot be solved.
Expected<hexmesh::CellMeshes> mesh_at(const Pipeline& p, double size, const std::string& model);

/// The InputError message for an "unpaved" face of `p` at the recipe's size: the face's
/// design name, the quad mesher's reason and the largest size h / 1.25^k (k <= 40, while the
/// estimate stays within 8 times that of h, or 1e6 hexes) that meshes; or std::nullopt if no
/// such size meshes (then the failure is vtmesh's, not the size's).
std::optional<std::string> too_coarse_message(const Pipeline& p, const Diagnostic& d, const std::string& model);

}  // namespace vtm::app
