// SPDX-License-Identifier: AGPL-3.0-or-later
/// The self-check of `vtmesh mesh`: the mesh it is about to write is verified with the code of
/// `vtmesh check` (hexmesh/mesh_check.h, every hard check, the model's own surface as the
/// reference, the defaults of `vtmesh check --ref`), and a failure is described in vtmesh's
/// terms: each failed check with its count and its examples translated to analysis cells (a
/// hex of PID p belongs to cells[p - 1]), the plane or point where they are, and the design
/// faces their mesh faces lie on.
///
/// An invalid mesh is vtmesh's bug, not the user's: the caller refuses to write it and exits
/// as for an internal error (app/mesh_command.cpp).
#pragma once

#include <functional>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

#include "hexmesh/cell_mesher.h"
#include "hexmesh/mesh_check.h"

namespace vtm::app {

struct MeshVerdict {
  hexmesh::MeshCheck check;
  /// Empty when valid, else: "the mesh fails N of M checks of vtmesh check:" and one line per
  /// failed check ("  NAME (COUNT): summary") with up to kMaxExamples lines below it, e.g.
  /// "    cells 4 and 6 meet in the plane x=5.64 at (5.64, 14, 3) without sharing nodes
  ///      (faces cube1:ymin [8] and cube2:xmax [23]) [CHEXA 1007 (PID 2) face ... on ...]".
  std::string message;
  double seconds = 0;  // wall time of the check
  bool valid() const { return check.valid(); }
};

/// Names an analysis face for the messages ("cube0:zmax#1 [5]", app/cell_labels.h).
using FaceLabel = std::function<std::string(vt::AFaceId)>;

/// Checks cm.volume against `reference`. `face_label` may be empty (faces are then "face N").
/// Pre: cm.volume's nodes and elements sorted by id, every element's property in
/// [1, cm.cells.size()] (as hexmesh::mesh_cells makes them), else ContractError.
/// Post: same input -> same verdict (seconds apart). Complexity: that of check_mesh, plus
/// O(quads) per example for the face names.
MeshVerdict verify_mesh(const hexmesh::CellMeshes& cm, const hexmesh::ReferenceSurface& reference,
                        const FaceLabel& face_label = {});
/// The same with `nodes` (cm.volume's nodes, same ids in the same order, other coordinates:
/// e.g. as mesh.bdf will hold them) checked in place of cm.volume.nodes, without a copy of
/// the elements. Pre: also nodes.size() == cm.volume.nodes.size(), else ContractError.
MeshVerdict verify_mesh(const hexmesh::CellMeshes& cm, const std::vector<hexmesh::Node>& nodes,
                        const hexmesh::ReferenceSurface& reference, const FaceLabel& face_label = {});

/// The verdict as JSON (the "check" of an invalid run's report.json): valid, message, tol,
/// checks {NAME: {ok, failures, summary, examples}} in check order (the keys and values of
/// `vtmesh check --json`), reference {triangles, area, volume, closed, max_distance,
/// volume_relative_error, area_relative_error}.
nlohmann::ordered_json verdict_json(const MeshVerdict& v);

}  // namespace vtm::app
