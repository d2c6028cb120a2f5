// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/mesh_verification.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/progress.h"
#include "kernel/error.h"

namespace vtm::app {
namespace {

using hexmesh::CheckResult;
using hexmesh::CheckSite;
using kernel::Vec3;

std::string point_text(Vec3 p) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", p.x + 0.0, p.y + 0.0, p.z + 0.0);  // + 0.0: no "-0"
}

std::string cell_list(const std::vector<std::uint32_t>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i)
    out += fmt::format("{}{}", i == 0 ? "" : (i + 1 == cells.size() ? " and " : ", "), cells[i]);
  return out;
}

/// Names the sites of the check's examples in terms of the analysis cells and faces.
class SiteNamer {
 public:
  SiteNamer(const hexmesh::CellMeshes& cm, const std::vector<hexmesh::Node>& nodes, const FaceLabel& face_label)
      : cm_(cm), nodes_(nodes), face_label_(face_label) {}

  /// The analysis cells of the site's elements (or, with none, of the elements using its
  /// GRIDs), distinct, in order of appearance.
  std::vector<std::uint32_t> cells(const CheckSite& s) const {
    std::vector<std::uint32_t> out;
    const auto add = [&](const hexmesh::Element& e) {
      const std::uint32_t c = cm_.cells[e.property - 1].value();
      if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    };
    for (std::uint32_t eid : s.elements) {
      const auto& es = cm_.volume.elements;
      const auto it = std::lower_bound(es.begin(), es.end(), eid, [](const hexmesh::Element& e, std::uint32_t v) { return e.id < v; });
      if (it != es.end() && it->id == eid) add(*it);
    }
    if (!s.elements.empty() || s.grids.empty()) return out;
    for (const hexmesh::Element& e : cm_.volume.elements)
      for (int k = 0; k < hexmesh::node_count(e.type); ++k)
        if (std::find(s.grids[0].begin(), s.grids[0].end(), e.nodes[k]) != s.grids[0].end()) {
          add(e);
          break;
        }
    return out;
  }

  /// "in the plane x=5.64 at (5.64, 14, 3)" for a face normal to an axis, else "at (...)".
  std::string where(const CheckSite& s) const {
    const std::string at = "at " + point_text(s.point);
    if (s.grids.empty() || (s.grids[0].size() != 3 && s.grids[0].size() != 4)) return at;
    std::vector<Vec3> p;
    for (std::uint32_t id : s.grids[0])
      if (const auto q = node(id)) p.push_back(*q);
    if (p.size() != s.grids[0].size()) return at;
    const Vec3 n = p.size() == 4 ? cross(p[2] - p[0], p[3] - p[1]) : cross(p[1] - p[0], p[2] - p[0]);
    const double len = norm(n);
    for (int a = 0; a < 3; ++a)
      if (len > 0 && std::abs(n[a]) > (1 - 1e-9) * len)
        return fmt::format("in the plane {}={:.6g} {}", "xyz"[a], s.point[a] + 0.0, at);
    return at;
  }

  /// " (faces cube1:ymin [8] and cube2:xmax [23])": the analysis faces whose quads are the
  /// site's faces; "" when none is a face quad.
  std::string faces(const CheckSite& s) const {
    std::vector<std::string> names;
    for (const auto& g : s.grids) {
      if (g.size() != 4) continue;
      std::array<std::uint32_t, 4> key{g[0], g[1], g[2], g[3]};
      std::sort(key.begin(), key.end());
      for (const auto& [face, quads] : cm_.faces) {
        const bool hit = std::any_of(quads.begin(), quads.end(), [&](std::array<std::uint32_t, 4> q) {
          std::sort(q.begin(), q.end());
          return q == key;
        });
        if (!hit) continue;
        names.push_back(face_label_ ? face_label_(face) : fmt::format("face {}", face.value()));
        break;
      }
    }
    if (names.empty()) return "";
    std::string out = names.size() == 1 ? " (face " : " (faces ";
    for (std::size_t i = 0; i < names.size(); ++i) out += (i ? " and " : "") + names[i];
    return out + ")";
  }

 private:
  std::optional<Vec3> node(std::uint32_t id) const {
    const auto& ns = nodes_;
    const auto it = std::lower_bound(ns.begin(), ns.end(), id, [](const hexmesh::Node& n, std::uint32_t v) { return n.id < v; });
    if (it == ns.end() || it->id != id) return std::nullopt;
    return it->point;
  }

  const hexmesh::CellMeshes& cm_;
  const std::vector<hexmesh::Node>& nodes_;
  const FaceLabel& face_label_;
};

/// One example of a failed check in vtmesh's terms.
std::string translate(const SiteNamer& namer, const std::string& check, const CheckSite& s) {
  const std::vector<std::uint32_t> cells = namer.cells(s);
  const std::string where = namer.where(s), c = cell_list(cells);
  const std::string cs = cells.size() == 1 ? "cell " + c : "cells " + c;
  std::string what;
  if (check == "coincident_boundary_faces")
    what = cells.size() == 1 ? fmt::format("cell {} meets itself {} without sharing nodes", c, where)
                             : fmt::format("{} meet {} without sharing nodes", cs, where);
  else if (check == "coincident_nodes")
    what = fmt::format("{}: two distinct nodes {} (a crack)", cs, where);
  else if (check == "ref_distance")
    what = fmt::format("a boundary face of {} off the model's surface, {}", cs, where);
  else if (check == "element_validity")
    what = fmt::format("an inverted or degenerate hex of {} {}", cs, where);
  else if (check == "boundary_manifold")
    what = fmt::format("the boundary is open or not manifold at an edge of {} {}", cs, where);
  else if (check == "face_orientation")
    what = fmt::format("{} overlap across a face {}", cs, where);
  else if (check == "face_multiplicity")
    what = fmt::format("one face of {} in more than two hexes {}", cs, where);
  else
    what = fmt::format("{} {}", cs, where);
  return what + namer.faces(s);
}

std::string failure_message(const hexmesh::MeshCheck& mc, const SiteNamer& namer) {
  std::size_t failed = 0;
  std::string lines;
  for (const CheckResult& r : mc.checks) {
    if (r.ok()) continue;
    ++failed;
    lines += fmt::format("\n  {} ({}): {}", r.name, r.failures, r.summary);
    for (std::size_t i = 0; i < r.examples.size(); ++i)
      lines += i < r.sites.size() ? fmt::format("\n    {} [{}]", translate(namer, r.name, r.sites[i]), r.examples[i])
                                  : fmt::format("\n    {}", r.examples[i]);
  }
  std::string names;
  for (const CheckResult& r : mc.checks)
    if (!r.ok()) names += (names.empty() ? "" : ", ") + r.name;
  return fmt::format("the mesh fails {} of {} checks of vtmesh check ({}):", failed, mc.checks.size(), names) + lines;
}

}  // namespace

MeshVerdict verify_mesh(const hexmesh::CellMeshes& cm, const hexmesh::ReferenceSurface& reference,
                        const FaceLabel& face_label) {
  return verify_mesh(cm, cm.volume.nodes, reference, face_label);
}

MeshVerdict verify_mesh(const hexmesh::CellMeshes& cm, const std::vector<hexmesh::Node>& nodes,
                        const hexmesh::ReferenceSurface& reference, const FaceLabel& face_label) {
  VTM_REQUIRE(nodes.size() == cm.volume.nodes.size(),
              fmt::format("verify_mesh: {} nodes given for a mesh of {}", nodes.size(), cm.volume.nodes.size()));
  for (const hexmesh::Element& e : cm.volume.elements)
    VTM_REQUIRE(e.property >= 1 && e.property <= cm.cells.size(),
                fmt::format("verify_mesh: element {} has property {} outside [1, {}]", e.id, e.property, cm.cells.size()));
  const auto t0 = std::chrono::steady_clock::now();
  MeshVerdict v;
  // The defaults of `vtmesh check --ref` (app/check_command.h): tol 1e-6 x diagonal, 1e-3.
  v.check = hexmesh::check_mesh(nodes, cm.volume.elements, hexmesh::MeshCheckOptions{}, reference);
  if (!v.check.valid()) v.message = failure_message(v.check, SiteNamer(cm, nodes, face_label));
  v.seconds = seconds_since(t0);
  return v;
}

nlohmann::ordered_json verdict_json(const MeshVerdict& v) {
  nlohmann::ordered_json j;
  j["valid"] = v.valid();
  j["message"] = v.message;
  j["tol"] = v.check.tol;
  nlohmann::ordered_json& checks = j["checks"] = nlohmann::ordered_json::object();
  for (const CheckResult& c : v.check.checks)
    checks[c.name] = {{"ok", c.ok()}, {"failures", c.failures}, {"summary", c.summary}, {"examples", c.examples}};
  if (v.check.reference) {
    const hexmesh::ReferenceFigures& r = *v.check.reference;
    j["reference"] = {{"triangles", r.triangles},  {"area", r.area},
                      {"volume", r.volume},        {"closed", r.closed},
                      {"max_distance", r.max_distance}, {"volume_relative_error", r.volume_error},
                      {"area_relative_error", r.area_error}};
  }
  return j;
}

}  // namespace vtm::app
