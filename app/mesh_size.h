// SPDX-License-Identifier: AGPL-3.0-or-later
/// Element sizes a model cannot take, refused with a message a user can act on:
///  - too fine: more than kMaxElements hexes, estimated from the model's volume V and area A
///    as V / h^3 + A / h^2 (the interior, plus the layers every sheet gets at least), before
///    anything is allocated; the message gives the smallest size within the limit;
///  - too coarse for a face: the quad mesher fails on a source face with the boundary nodes
///    the recipe gave it (a hole's ring of 4 nodes, a loop too coarse for the room between
///    two holes). The message names the face by its design name and the largest size, among
///    h / 1.25^k, with which the whole model meshes. At the DEFAULT size this is no refusal:
///    `vtmesh mesh` meshes at that largest size instead (app/mesh_command.h).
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

/// A pipeline meshed at a size of its own: the recipe solved at that size and its meshes.
struct SizedMeshes {
  reasoners::Recipe recipe;
  hexmesh::CellMeshes meshes;
};

/// recipe + mesh_cells of a decomposed pipeline at another size (the decomposition does not
/// depend on the size; recipe.size is `size`). Throws InputError if the recipe cannot be solved.
Expected<SizedMeshes> mesh_with_recipe(const Pipeline& p, double size, const std::string& model);

/// The largest size h / 1.25^k (h: the recipe's size, at most the bounding-box diagonal;
/// 1 <= k <= 40, while the estimate stays within 8 times that of h, or 1e6 hexes) with which
/// the whole model meshes, with its recipe and meshes; std::nullopt if none does (then the
/// failure is vtmesh's, not the size's). Cost: one recipe and mesh per size tried.
std::optional<SizedMeshes> largest_meshing_size(const Pipeline& p, const std::string& model);

/// "face difference0/base/cube0:zmax (analysis face 5)" (or "analysis face 5 (a cut inside
/// the part)") for an "unpaved" diagnostic of hexmesh::mesh_cells. Pre: d.code == "unpaved".
std::string unpaved_face_name(const Pipeline& p, const Diagnostic& d);

/// The InputError message for an "unpaved" face of `p` at the recipe's size, refused when the
/// user gave that size: the face's design name, the quad mesher's reason and `meshes_with`
/// (the size largest_meshing_size found). Pre: d.code == "unpaved".
std::string too_coarse_message(const Pipeline& p, const Diagnostic& d, const std::string& model, double meshes_with);

}  // namespace vtm::app
