// SPDX-License-Identifier: AGPL-3.0-or-later
// From the pairings of the matcher to the classes of vt/design_classification.h (§4.1.1–§4.1.4)
// and the reports: splits, merges, open loops, new edges by face, topology-modified bodies.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "kernel/error.h"
#include "vt/design_matching.h"

namespace vtm::vt {
namespace {

using Classes = std::array<std::vector<DesignChange>, 6>;

constexpr std::size_t kVertex = 0, kEdge = 1, kLoop = 2, kFace = 3, kShell = 4, kBody = 5;
constexpr EntityType type_of(std::size_t t) { return static_cast<EntityType>(t); }

bool same_face_geometry(const Matcher& x, std::uint32_t s, std::uint32_t f) {
  const FaceGeometry& ga = x.a.at(EntityType::Face, s).face();
  const FaceGeometry& gb = x.b.at(EntityType::Face, f).face();
  if (std::abs(ga.area - gb.area) > x.tol * x.diagonal || kernel::distance(ga.centroid, gb.centroid) > x.tol) return false;
  const bool free_a = std::holds_alternative<kernel::FreeForm>(ga.surface);
  const bool free_b = std::holds_alternative<kernel::FreeForm>(gb.surface);
  return (free_a && free_b) || kernel::same_surface(ga.surface, gb.surface, 1e-9, x.tol);
}

// Every bounding entity of stored x is `Original` in `below_class` and pairs with one of the
// new entity's bounding entities, and both have as many.
bool boundary_original(const Matcher& x, std::size_t type, std::uint32_t s, const std::vector<DesignChange>& below_class) {
  const std::size_t child = type - 1;
  const auto& bs = x.a.below(type_of(type), s);
  const auto& bf = x.b.below(type_of(type), x.m[type].fresh_of[s]);
  if (bs.size() != bf.size()) return false;
  std::set<std::uint32_t> fresh_children;
  for (const DesignLink& l : bf) fresh_children.insert(l.slot);
  for (const DesignLink& l : bs)
    if (below_class[l.slot] != DesignChange::Original || !fresh_children.count(x.m[child].fresh_of[l.slot])) return false;
  return true;
}

Classes stored_classes(const Matcher& x) {
  Classes c;
  for (std::size_t t = 0; t < 6; ++t) c[t].assign(x.a.count(type_of(t)), DesignChange::Deprecated);
  const auto matched = [&](std::size_t t, std::uint32_t s) { return !x.m[t].is_free_stored(s); };
  for (std::uint32_t v = 0; v < c[kVertex].size(); ++v)
    if (matched(kVertex, v))
      c[kVertex][v] = kernel::distance(x.a.point(v), x.b.point(x.m[kVertex].fresh_of[v])) <= x.tol ? DesignChange::Original
                                                                                                  : DesignChange::Modified;
  for (std::uint32_t e = 0; e < c[kEdge].size(); ++e) {
    if (!matched(kEdge, e)) continue;
    const auto ea = x.a.ends(e);
    auto eb = x.b.ends(x.m[kEdge].fresh_of[e]);
    if (x.flip[e]) std::swap(eb[0], eb[1]);
    const bool ends_follow = x.m[kVertex].fresh_of[ea[0]] == eb[0] && x.m[kVertex].fresh_of[ea[1]] == eb[1] &&
                             c[kVertex][ea[0]] == DesignChange::Original && c[kVertex][ea[1]] == DesignChange::Original;
    c[kEdge][e] = x.by_geometry[e] && ends_follow ? DesignChange::Original : DesignChange::Modified;
  }
  for (std::size_t t : {kLoop, kFace, kShell, kBody})
    for (std::uint32_t s = 0; s < c[t].size(); ++s) {
      if (!matched(t, s)) continue;
      bool original = boundary_original(x, t, s, c[t - 1]);
      if (t == kFace) original = original && same_face_geometry(x, s, x.m[kFace].fresh_of[s]);
      c[t][s] = original ? DesignChange::Original : DesignChange::Modified;
    }
  return c;
}

Classes fresh_classes(const Matcher& x, const Classes& stored) {
  Classes c;
  for (std::size_t t = 0; t < 6; ++t) {
    c[t].assign(x.b.count(type_of(t)), DesignChange::New);
    for (std::uint32_t f = 0; f < c[t].size(); ++f)
      if (!x.m[t].is_free_fresh(f)) c[t][f] = stored[t][x.m[t].stored_of[f]];
  }
  return c;
}

EntityId id_a(const Matcher& x, std::size_t t, std::uint32_t s) { return x.a.at(type_of(t), s).id; }
EntityId id_b(const Matcher& x, std::size_t t, std::uint32_t f) { return x.b.at(type_of(t), f).id; }

void list_entities(const Matcher& x, const Classes& sc, const Classes& fc, DesignClassification& out) {
  for (std::size_t t = 0; t < 6; ++t) {
    for (std::uint32_t s = 0; s < sc[t].size(); ++s) {
      const std::uint32_t f = x.m[t].fresh_of[s];
      out.stored.push_back({id_a(x, t, s), type_of(t), sc[t][s], f == kUnpaired ? EntityId() : id_b(x, t, f)});
      ++(sc[t][s] == DesignChange::Original ? out.counts[t].original
         : sc[t][s] == DesignChange::Modified ? out.counts[t].modified : out.counts[t].deprecated);
    }
    for (std::uint32_t f = 0; f < fc[t].size(); ++f) {
      const std::uint32_t s = x.m[t].stored_of[f];
      out.fresh.push_back({id_b(x, t, f), type_of(t), x.b.at(type_of(t), f).design_index, fc[t][f],
                           s == kUnpaired ? EntityId() : id_a(x, t, s)});
      if (fc[t][f] == DesignChange::New) ++out.counts[t].added;
    }
  }
  std::sort(out.stored.begin(), out.stored.end(), [](const auto& p, const auto& q) { return p.stored < q.stored; });
  std::sort(out.fresh.begin(), out.fresh.end(), [](const auto& p, const auto& q) { return p.fresh < q.fresh; });
}

// §4.1.3, Figure 8: a matched stored face that voted for new faces that are New was split; a
// matched new face voted for by stored faces that are Deprecated absorbed them.
void splits_and_merges(const Matcher& x, DesignClassification& out) {
  std::map<std::uint32_t, std::set<std::uint32_t>> split, merge;  // stored -> new pieces; new -> stored faces
  for (const Candidate& v : x.face_votes) {
    const Pairing& p = x.m[kFace];
    if (!p.is_free_stored(v.stored) && p.is_free_fresh(v.fresh)) split[v.stored].insert(v.fresh);
    if (p.is_free_stored(v.stored) && !p.is_free_fresh(v.fresh)) merge[v.fresh].insert(v.stored);
  }
  for (auto& [s, pieces] : split) {
    FaceSplit fs{id_a(x, kFace, s), {id_b(x, kFace, x.m[kFace].fresh_of[s])}};
    for (std::uint32_t f : pieces) fs.fresh_faces.push_back(id_b(x, kFace, f));
    std::sort(fs.fresh_faces.begin(), fs.fresh_faces.end());
    out.splits.push_back(std::move(fs));
  }
  for (auto& [f, faces] : merge) {
    FaceMerge fm{{id_a(x, kFace, x.m[kFace].stored_of[f])}, id_b(x, kFace, f)};
    for (std::uint32_t s : faces) fm.stored_faces.push_back(id_a(x, kFace, s));
    std::sort(fm.stored_faces.begin(), fm.stored_faces.end());
    out.merges.push_back(std::move(fm));
  }
  std::sort(out.splits.begin(), out.splits.end(), [](const auto& p, const auto& q) { return p.stored_face < q.stored_face; });
  std::sort(out.merges.begin(), out.merges.end(), [](const auto& p, const auto& q) { return p.fresh_face < q.fresh_face; });
}

void open_loops(const Matcher& x, const Classes& sc, DesignClassification& out) {
  for (std::uint32_t face = 0; face < sc[kFace].size(); ++face) {
    if (sc[kFace][face] == DesignChange::Deprecated) continue;
    for (const DesignLink& loop : x.a.below(EntityType::Face, face)) {
      OpenLoop ol{id_a(x, kFace, face), id_a(x, kLoop, loop.slot), {}, {}};
      std::map<std::uint32_t, int> uses;  // vertex slot -> live edge ends on it
      bool open = false;
      for (const DesignLink& e : x.a.below(EntityType::Loop, loop.slot)) {
        if (sc[kEdge][e.slot] == DesignChange::Deprecated) {
          open = true;
          continue;
        }
        ol.live_edges.push_back(id_a(x, kEdge, e.slot));
        for (std::uint32_t v : x.a.ends(e.slot)) ++uses[v];
      }
      if (!open || ol.live_edges.empty()) continue;  // a loop with no live edge is gone, not open
      for (const auto& [v, n] : uses)
        if (n == 1) ol.open_ends.push_back(id_a(x, kVertex, v));
      std::sort(ol.open_ends.begin(), ol.open_ends.end());
      out.open_loops.push_back(std::move(ol));
    }
  }
  std::sort(out.open_loops.begin(), out.open_loops.end(),
            [](const auto& p, const auto& q) { return std::tie(p.face, p.loop) < std::tie(q.face, q.loop); });
}

void new_edges_and_bodies(const Matcher& x, const Classes& sc, const Classes& fc, DesignClassification& out) {
  for (std::uint32_t g = 0; g < fc[kFace].size(); ++g) {
    NewEdgesOfFace ne{id_b(x, kFace, g), {}};
    for (std::uint32_t e : x.b.edges_of_face(g))
      if (fc[kEdge][e] == DesignChange::New) ne.edges.push_back(id_b(x, kEdge, e));
    std::sort(ne.edges.begin(), ne.edges.end());
    if (!ne.edges.empty()) out.new_edges_by_face.push_back(std::move(ne));
  }
  std::sort(out.new_edges_by_face.begin(), out.new_edges_by_face.end(),
            [](const auto& p, const auto& q) { return p.fresh_face < q.fresh_face; });
  const auto faces_of_body = [](const DesignView& v, std::uint32_t body) {
    std::vector<std::uint32_t> faces;
    for (const DesignLink& s : v.below(EntityType::Body, body))
      for (std::uint32_t f : v.faces_of_shell(s.slot)) faces.push_back(f);
    return faces;
  };
  for (std::uint32_t body = 0; body < sc[kBody].size(); ++body) {
    if (sc[kBody][body] == DesignChange::Deprecated) continue;
    // Its faces, through the matching, are not the new body's faces: some deprecated, new, or
    // moved to another body.
    std::vector<std::uint32_t> mapped, faces = faces_of_body(x.b, x.m[kBody].fresh_of[body]);
    for (std::uint32_t f : faces_of_body(x.a, body)) mapped.push_back(x.m[kFace].fresh_of[f]);
    std::sort(mapped.begin(), mapped.end());
    std::sort(faces.begin(), faces.end());
    const bool changed = mapped != faces;
    if (changed) out.topology_modified_bodies.push_back(id_a(x, kBody, body));
  }
  std::sort(out.topology_modified_bodies.begin(), out.topology_modified_bodies.end());
}

}  // namespace

DesignClassification classification_of(const Matcher& x) {
  DesignClassification out;
  out.tolerance = x.tol;
  const Classes sc = stored_classes(x);
  const Classes fc = fresh_classes(x, sc);
  list_entities(x, sc, fc, out);
  splits_and_merges(x, out);
  open_loops(x, sc, out);
  new_edges_and_bodies(x, sc, fc, out);
  return out;
}

std::string_view to_string(DesignChange c) {
  switch (c) {
    case DesignChange::Original: return "original";
    case DesignChange::Modified: return "modified";
    case DesignChange::New: return "new";
    case DesignChange::Deprecated: return "deprecated";
  }
  VTM_REQUIRE(false, "to_string: DesignChange out of range");
  return {};
}

const StoredEntityClass& stored_class(const DesignClassification& c, EntityId id) {
  const auto it = std::lower_bound(c.stored.begin(), c.stored.end(), id, [](const auto& e, EntityId x) { return e.stored < x; });
  VTM_REQUIRE(it != c.stored.end() && it->stored == id, "stored_class: entity " + std::to_string(id.value()) + " is not classified");
  return *it;
}

const FreshEntityClass& fresh_class(const DesignClassification& c, EntityId id) {
  const auto it = std::lower_bound(c.fresh.begin(), c.fresh.end(), id, [](const auto& e, EntityId x) { return e.fresh < x; });
  VTM_REQUIRE(it != c.fresh.end() && it->fresh == id, "fresh_class: entity " + std::to_string(id.value()) + " is not classified");
  return *it;
}

const ChangeCounts& counts_of(const DesignClassification& c, EntityType t) { return c.counts[static_cast<std::size_t>(t)]; }

bool is_unchanged(const DesignClassification& c) {
  for (const ChangeCounts& n : c.counts)
    if (n.modified || n.added || n.deprecated) return false;
  return true;
}

}  // namespace vtm::vt
