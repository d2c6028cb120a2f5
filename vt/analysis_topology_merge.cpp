// SPDX-License-Identifier: AGPL-3.0-or-later
// The merge operators and the validity check of the analysis topology (paper §3.3); the
// construction, queries and split operators are in analysis_topology.cpp.
#include <algorithm>
#include <map>
#include <set>

#include "kernel/error.h"
#include "vt/analysis_topology.h"

namespace vtm::vt {
namespace {

using kernel::Sense;
using kernel::Vec3;

Sense flip(Sense s) { return s == Sense::Forward ? Sense::Reversed : Sense::Forward; }

}  // namespace

// --- merge operators ------------------------------------------------------------------------

AEdgeId AnalysisTopology::merge_edges(AVertexId v) {
  VTM_REQUIRE(vertex(v).alive, "merge_edges: vertex " + std::to_string(v.value()) + " is not alive");
  const auto es = edges_of(v);
  VTM_REQUIRE(es.size() == 2, "merge_edges: vertex " + std::to_string(v.value()) + " bounds " +
                                  std::to_string(es.size()) + " edges, not 2");
  const AEdge e1 = edge(es[0]), e2 = edge(es[1]);
  VTM_REQUIRE(e1.start != e1.end && e2.start != e2.end, "merge_edges: a closed edge cannot be merged");
  // Orient the superset like e1, running through v.
  const bool e1_ends_at_v = e1.end == v;
  const bool e2_starts_at_v = e2.start == v;
  std::vector<Vec3> p1 = e1.polyline, p2 = e2.polyline;
  if (!e1_ends_at_v) std::reverse(p1.begin(), p1.end());
  if (!e2_starts_at_v) std::reverse(p2.begin(), p2.end());
  p1.insert(p1.end(), p2.begin() + 1, p2.end());
  const AVertexId from = e1_ends_at_v ? e1.start : e1.end;
  const AVertexId to = e2_starts_at_v ? e2.end : e2.start;
  ++operations_;
  AEdge merged{from, to, std::move(p1), Kind::Superset, {1, es[0].value(), false}, true};
  if (!e1_ends_at_v) {  // keep e1's direction: reverse the merged edge back
    std::reverse(merged.polyline.begin(), merged.polyline.end());
    std::swap(merged.start, merged.end);
  }
  const AEdgeId m = add_edge(std::move(merged));
  // In every loop, e1 and e2 are neighbours: the superset, running like e1, replaces both.
  std::vector<AFaceId> around = faces_of(es[0]);
  for (AFaceId f : faces_of(es[1])) around.push_back(f);
  std::sort(around.begin(), around.end());
  around.erase(std::unique(around.begin(), around.end()), around.end());
  for (AFaceId id : around) {
    AFace& f = faces_[id.value()];
    users_[m.value()].push_back(id);
    for (ALoop& l : f.loops) {
      std::vector<AOrientedEdge> out;
      for (const AOrientedEdge& oe : l.edges) {
        if (oe.edge == es[1]) continue;
        out.push_back(oe.edge == es[0] ? AOrientedEdge{m, oe.sense} : oe);
      }
      l.edges = std::move(out);
    }
  }
  edges_[es[0].value()].alive = edges_[es[1].value()].alive = false;
  vertices_[v.value()].alive = false;
  record(VtOperation::MergeEdges, 1, m.value(), {1, es[0].value(), false}, +1);
  record(VtOperation::MergeEdges, 1, m.value(), {1, es[1].value(), false}, e2_starts_at_v == e1_ends_at_v ? +1 : -1);
  after_operation("merge_edges");
  return m;
}

AFaceId AnalysisTopology::merge_faces(AEdgeId e) {
  VTM_REQUIRE(edge(e).alive, "merge_faces: edge " + std::to_string(e.value()) + " is not alive");
  const auto fs = faces_of(e);
  VTM_REQUIRE(fs.size() == 2, "merge_faces: edge " + std::to_string(e.value()) + " bounds " +
                                  std::to_string(fs.size()) + " faces, not 2");
  const AFace a = face(fs[0]), b = face(fs[1]);
  VTM_REQUIRE(a.cells == b.cells, "merge_faces: the faces bound different cells");
  auto locate = [&](const AFace& f) {
    for (std::size_t l = 0; l < f.loops.size(); ++l)
      for (std::size_t k = 0; k < f.loops[l].edges.size(); ++k)
        if (f.loops[l].edges[k].edge == e) return std::pair(l, k);
    throw ContractError("merge_faces: edge not found");
  };
  const auto [la, ka] = locate(a);
  const auto [lb, kb] = locate(b);
  // Splice: a's loop after e, then b's loop after e (see the derivation in the header).
  ALoop merged;
  const auto& A = a.loops[la].edges;
  const auto& B = b.loops[lb].edges;
  for (std::size_t i = 1; i < A.size(); ++i) merged.edges.push_back(A[(ka + i) % A.size()]);
  for (std::size_t i = 1; i < B.size(); ++i) merged.edges.push_back(B[(kb + i) % B.size()]);
  ++operations_;
  AFace f{{}, a.cells, a.surface, a.sense, Kind::Superset, {2, fs[0].value(), false}, true};
  const bool outer = la == 0 && lb == 0;
  if (outer) f.loops.push_back(merged);
  for (std::size_t l = 0; l < a.loops.size(); ++l)
    if (l != la) f.loops.push_back(a.loops[l]);
  for (std::size_t l = 0; l < b.loops.size(); ++l)
    if (l != lb) f.loops.push_back(b.loops[l]);
  if (!outer) f.loops.push_back(merged);
  const AFaceId m = add_face(std::move(f));
  faces_[fs[0].value()].alive = faces_[fs[1].value()].alive = false;
  edges_[e.value()].alive = false;
  // The superset takes the place of both faces in their bodies (once).
  replace_face_in_bodies(fs[0], {m});
  for (ABody& body : bodies_) {
    if (!body.alive) continue;
    std::erase_if(body.faces, [&](const AOrientedFace& of) { return of.face == fs[1]; });
  }
  for (AVertexId v : {edge(e).start, edge(e).end})
    if (edges_of(v).empty()) vertices_[v.value()].alive = false;
  record(VtOperation::MergeFaces, 2, m.value(), {2, fs[0].value(), false}, +1);
  record(VtOperation::MergeFaces, 2, m.value(), {2, fs[1].value(), false}, +1);
  after_operation("merge_faces");
  return m;
}

ABodyId AnalysisTopology::merge_bodies(AFaceId f) {
  VTM_REQUIRE(face(f).alive, "merge_bodies: face " + std::to_string(f.value()) + " is not alive");
  const auto cells = face(f).cells;
  VTM_REQUIRE(cells[0].valid() && cells[1].valid() && cells[0] != cells[1],
              "merge_bodies: face " + std::to_string(f.value()) + " is not between two bodies");
  ++operations_;
  const ABodyId first = std::min(cells[0], cells[1]), second = std::max(cells[0], cells[1]);
  ABody m{{}, Kind::Superset, {3, first.value(), false}, true};
  for (ABodyId c : cells)
    for (const AOrientedFace& of : body(c).faces)
      if (of.face != f) m.faces.push_back(of);
  std::sort(m.faces.begin(), m.faces.end(), [](const AOrientedFace& x, const AOrientedFace& y) { return x.face < y.face; });
  const ABodyId id = add_body(std::move(m));
  for (ABodyId c : cells) bodies_[c.value()].alive = false;
  faces_[f.value()].alive = false;
  for (AFace& fc : faces_)
    for (ABodyId& c : fc.cells)
      if (c == cells[0] || c == cells[1]) c = id;
  for (ABodyId c : {first, second}) record(VtOperation::MergeBodies, 3, id.value(), {3, c.value(), false}, +1);
  after_operation("merge_bodies");
  return id;
}

// --- validity -------------------------------------------------------------------------------

std::vector<std::string> AnalysisTopology::check_valid() const {
  std::vector<std::string> out;
  auto add = [&](std::string s) { out.push_back(std::move(s)); };
  for (AEdgeId e : edges()) {
    const AEdge& ed = edges_[e.value()];
    if (!vertex(ed.start).alive || !vertex(ed.end).alive) add("edge " + std::to_string(e.value()) + ": a dead end vertex");
    if (ed.polyline.size() < 2) add("edge " + std::to_string(e.value()) + ": no geometry");
  }
  for (AFaceId f : faces()) {
    const AFace& fc = faces_[f.value()];
    const std::string who = "face " + std::to_string(f.value());
    if (fc.loops.empty()) add(who + ": no loop");
    for (const ALoop& l : fc.loops)
      for (std::size_t k = 0; k < l.edges.size(); ++k) {
        if (!edge(l.edges[k].edge).alive) add(who + ": uses dead edge " + std::to_string(l.edges[k].edge.value()));
        if (end_of(l.edges[k]) != start_of(l.edges[(k + 1) % l.edges.size()])) add(who + ": open loop");
      }
    if (!fc.cells[0].valid() || !body(fc.cells[0]).alive) add(who + ": no live cell on its outer side");
    for (ABodyId c : fc.cells) {
      if (!c.valid()) continue;
      const auto& bf = body(c).faces;
      if (std::none_of(bf.begin(), bf.end(), [&](const AOrientedFace& of) { return of.face == f; }))
        add(who + ": not listed by body " + std::to_string(c.value()));
    }
  }
  for (ABodyId b : bodies()) {
    const std::string who = "body " + std::to_string(b.value());
    std::map<AEdgeId, std::pair<int, int>> uses;  // forward, reversed, seen from outside the body
    for (const AOrientedFace& of : bodies_[b.value()].faces) {
      const AFace& fc = face(of.face);
      if (!fc.alive) add(who + ": uses dead face " + std::to_string(of.face.value()));
      const Sense expected = fc.cells[0] == b ? Sense::Forward : Sense::Reversed;
      if (of.sense != expected) add(who + ": face " + std::to_string(of.face.value()) + " has the wrong sense");
      for (const ALoop& l : fc.loops)
        for (const AOrientedEdge& oe : l.edges) {
          const Sense s = of.sense == Sense::Forward ? oe.sense : flip(oe.sense);
          ++(s == Sense::Forward ? uses[oe.edge].first : uses[oe.edge].second);
        }
    }
    for (const auto& [e, n] : uses)
      if (n.first != 1 || n.second != 1)
        add(who + ": edge " + std::to_string(e.value()) + " used " + std::to_string(n.first) + " times forward and " +
            std::to_string(n.second) + " times reversed (open or misoriented shell)");
  }
  return out;
}

}  // namespace vtm::vt
