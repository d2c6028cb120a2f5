// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/update_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "kernel/error.h"

namespace vtm::app {
namespace {

using vt::AnalysisTopology;

/// An entity's structure: everything but its geometry. A dead entity (a tombstone) is
/// compared by kind and host only: the CDS keeps no boundary of it (load_analysis).
template <class E>
bool same_identity(const E& a, const E& b) {
  return a.kind == b.kind && a.host == b.host && a.alive == b.alive;
}
bool same_structure(const vt::AVertex& a, const vt::AVertex& b) { return same_identity(a, b); }
bool same_structure(const vt::AEdge& a, const vt::AEdge& b) {
  return same_identity(a, b) && (!a.alive || (a.start == b.start && a.end == b.end));
}
bool same_structure(const vt::AFace& a, const vt::AFace& b) {
  return same_identity(a, b) &&
         (!a.alive || (a.loops == b.loops && a.cells == b.cells && a.sense == b.sense && a.surface.index() == b.surface.index()));
}
bool same_structure(const vt::ABody& a, const vt::ABody& b) { return same_identity(a, b) && (!a.alive || a.faces == b.faces); }

template <class T>
std::string first_difference(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  if (a.size() != b.size()) return fmt::format("the stored decomposition has {} {}, the variant's {}", a.size(), what, b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_structure(a[i], b[i])) return fmt::format("analysis {} {} differs in kind, host or boundary", what, i);
  return {};
}

/// The design entities' names per kernel index, as the CDS holds them.
std::string design_names_gap(const vt::Cds& cds, const kernel::Model& design) {
  std::map<std::pair<vt::EntityType, std::uint32_t>, const std::string*> stored;
  for (const vt::Entity& e : cds.entities)
    if (e.origin == vt::Origin::Design) stored[{e.type, e.design_index}] = &e.name;
  auto check = [&](vt::EntityType type, std::size_t count, auto name_of) -> std::string {
    for (std::size_t i = 0; i < count; ++i) {
      const auto it = stored.find({type, static_cast<std::uint32_t>(i)});
      if (it == stored.end()) return fmt::format("the variant has more {}s than the stored design", vt::to_string(type));
      if (*it->second != name_of(i))
        return fmt::format("design {} {} is '{}' in the stored design and '{}' in the variant", vt::to_string(type), i,
                           *it->second, name_of(i));
    }
    const auto n = std::count_if(stored.begin(), stored.end(), [&](const auto& kv) { return kv.first.first == type; });
    if (static_cast<std::size_t>(n) != count)
      return fmt::format("the stored design has {} {}s, the variant {}", n, vt::to_string(type), count);
    return {};
  };
  using kernel::EdgeId, kernel::FaceId, kernel::BodyId;
  for (const std::string& gap :
       {check(vt::EntityType::Vertex, design.num_vertices(), [](std::size_t) { return std::string(); }),
        check(vt::EntityType::Edge, design.num_edges(), [&](std::size_t i) { return design.edge(EdgeId(static_cast<std::uint32_t>(i))).name; }),
        check(vt::EntityType::Face, design.num_faces(), [&](std::size_t i) { return design.face(FaceId(static_cast<std::uint32_t>(i))).name; }),
        check(vt::EntityType::Body, design.num_bodies(), [&](std::size_t i) { return design.body(BodyId(static_cast<std::uint32_t>(i))).name; })})
    if (!gap.empty()) return gap;
  return {};
}

bool close(kernel::Vec3 a, kernel::Vec3 b, double tol) { return kernel::distance(a, b) <= tol; }

bool same_polyline(const std::vector<kernel::Vec3>& a, const std::vector<kernel::Vec3>& b, double tol) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!close(a[i], b[i], tol)) return false;
  return true;
}

/// Why cell s of the variant has another mesh than the stored one ("" if it has the same).
std::string moved(const AnalysisTopology& stored, const AnalysisTopology& fresh, const reasoners::SweepPlan& s,
                  const reasoners::SweepPlan* before, double tol) {
  if (!before) return "it had no sweep";
  if (before->source != s.source || before->target != s.target || before->walls != s.walls || before->reasoner != s.reasoner)
    return "its sweep has other faces";
  if (!close(before->direction, s.direction, 1e-9) || std::abs(before->length - s.length) > tol) return "its sweep moved";
  for (const vt::AOrientedFace& of : fresh.body(s.cell).faces)
    for (const vt::ALoop& l : fresh.face(of.face).loops)
      for (const vt::AOrientedEdge& oe : l.edges) {
        const vt::AEdge &e = fresh.edge(oe.edge), &o = stored.edge(oe.edge);
        if (!close(fresh.vertex(e.start).point, stored.vertex(o.start).point, tol) ||
            !close(fresh.vertex(e.end).point, stored.vertex(o.end).point, tol) || !same_polyline(e.polyline, o.polyline, tol))
          return fmt::format("its edge {} moved", oe.edge.value());
      }
  return {};
}

}  // namespace

std::string continuation_gap(const vt::Cds& cds, const AnalysisTopology& stored, const kernel::Model& design,
                             const AnalysisTopology& fresh) {
  if (std::string gap = design_names_gap(cds, design); !gap.empty()) return gap;
  const AnalysisTopology::Parts a = stored.parts(), b = fresh.parts();
  for (const std::string& gap : {first_difference(a.vertices, b.vertices, "vertices"), first_difference(a.edges, b.edges, "edges"),
                                 first_difference(a.faces, b.faces, "faces"), first_difference(a.bodies, b.bodies, "bodies")})
    if (!gap.empty()) return gap;
  if (a.history != b.history) return "the VT history differs (the reasoners split the variant otherwise)";
  return {};
}

std::vector<CellFate> cell_fates(const AnalysisTopology& stored, const std::vector<reasoners::SweepPlan>& stored_sweeps,
                                 const AnalysisTopology& fresh, const reasoners::Decomposition& decomposition, double tol) {
  std::map<vt::ABodyId, const reasoners::SweepPlan*> before;
  for (const auto& s : stored_sweeps) before[s.cell] = &s;
  std::vector<CellFate> out;
  for (const auto& s : decomposition.sweeps) {
    const auto it = before.find(s.cell);
    out.push_back({s.cell, moved(stored, fresh, s, it == before.end() ? nullptr : it->second, tol)});
  }
  return out;
}

}  // namespace vtm::app
