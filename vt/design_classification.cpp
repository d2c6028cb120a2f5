// SPDX-License-Identifier: AGPL-3.0-or-later
// classify_design (paper §4.1): matching, lower dimensions first; the classes and the reports
// (splits, merges, open loops) are in design_classification_report.cpp.
#include "vt/design_classification.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <tuple>

#include "kernel/error.h"
#include "vt/design_matching.h"

namespace vtm::vt {
namespace {

using kernel::Vec3;

constexpr std::size_t kVertex = 0, kEdge = 1, kLoop = 2, kFace = 3, kShell = 4, kBody = 5;

// Do the sorted provenance lists share a primitive face?
bool share(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i == *j) return true;
    if (*i < *j) ++i;
    else ++j;
  }
  return false;
}

std::vector<std::uint32_t> distinct_faces(const DesignView& v, std::uint32_t e) {
  std::vector<std::uint32_t> out;
  for (const DesignLink& l : v.faces_of_edge(e)) out.push_back(l.slot);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

// --- the matcher's pieces ------------------------------------------------------------------

Pairing::Pairing(std::size_t stored, std::size_t fresh) : fresh_of(stored, kUnpaired), stored_of(fresh, kUnpaired) {}

void Pairing::pair(std::uint32_t s, std::uint32_t f) {
  VTM_REQUIRE(is_free_stored(s) && is_free_fresh(f), "classify_design: entity paired twice");
  fresh_of[s] = f;
  stored_of[f] = s;
}

void pair_greedily(std::vector<Candidate> candidates, Pairing& p) {
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(y.votes, x.rank, x.distance, x.stored, x.fresh) < std::tie(x.votes, y.rank, y.distance, y.stored, y.fresh);
  });
  for (const Candidate& c : candidates)
    if (p.is_free_stored(c.stored) && p.is_free_fresh(c.fresh)) p.pair(c.stored, c.fresh);
}

std::vector<Candidate> count_votes(std::vector<std::pair<std::uint32_t, std::uint32_t>> votes) {
  std::sort(votes.begin(), votes.end());
  std::vector<Candidate> out;
  for (std::size_t i = 0; i < votes.size();) {
    std::size_t j = i;
    while (j < votes.size() && votes[j] == votes[i]) ++j;
    out.push_back({votes[i].first, votes[i].second, static_cast<int>(j - i), 0, 0.0});
    i = j;
  }
  return out;
}

SpatialHash::SpatialHash(double cell) : cell_(cell > 0 ? cell : 1.0) {}

SpatialHash::Key SpatialHash::key(const Vec3& p) const {
  return {static_cast<std::int64_t>(std::floor(p.x / cell_)), static_cast<std::int64_t>(std::floor(p.y / cell_)),
          static_cast<std::int64_t>(std::floor(p.z / cell_))};
}

void SpatialHash::insert(const Vec3& p, std::uint32_t item) { cells_[key(p)].push_back(item); }

std::vector<std::uint32_t> SpatialHash::near(const Vec3& p) const {
  const Key k = key(p);
  std::vector<std::uint32_t> out;
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz)
        if (const auto it = cells_.find({k[0] + dx, k[1] + dy, k[2] + dz}); it != cells_.end())
          out.insert(out.end(), it->second.begin(), it->second.end());
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t SpatialHash::KeyHash::operator()(const Key& k) const {
  std::size_t h = 1469598103934665603ull;
  for (std::int64_t v : k) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
  return h;
}

Matcher::Matcher(const DesignView& stored, const DesignView& fresh) : a(stored), b(fresh) {
  const auto box_a = a.bounding_box(), box_b = b.bounding_box();
  const bool ea = a.count(EntityType::Vertex) == 0 && a.count(EntityType::Edge) == 0;
  const bool eb = b.count(EntityType::Vertex) == 0 && b.count(EntityType::Edge) == 0;
  Vec3 lo = ea ? box_b[0] : box_a[0], hi = ea ? box_b[1] : box_a[1];
  if (!ea && !eb) {
    lo = {std::min(box_a[0].x, box_b[0].x), std::min(box_a[0].y, box_b[0].y), std::min(box_a[0].z, box_b[0].z)};
    hi = {std::max(box_a[1].x, box_b[1].x), std::max(box_a[1].y, box_b[1].y), std::max(box_a[1].z, box_b[1].z)};
  }
  diagonal = kernel::distance(lo, hi);
  tol = 1e-9 * diagonal;
  for (std::size_t t = 0; t < 6; ++t) m[t] = Pairing(a.count(static_cast<EntityType>(t)), b.count(static_cast<EntityType>(t)));
  provisional = Pairing(a.count(EntityType::Face), b.count(EntityType::Face));
  flip.assign(a.count(EntityType::Edge), 0);
  by_geometry.assign(a.count(EntityType::Edge), 0);
  for (std::uint32_t f = 0; f < a.count(EntityType::Face); ++f) prov_a.push_back(a.provenance(f));
  for (std::uint32_t f = 0; f < b.count(EntityType::Face); ++f) prov_b.push_back(b.provenance(f));
}

bool Matcher::runs_reversed(std::uint32_t s, std::uint32_t f) const {
  const auto ea = a.ends(s), eb = b.ends(f);
  const Vec3 sa = a.point(ea[0]), ta = a.point(ea[1]), sb = b.point(eb[0]), tb = b.point(eb[1]);
  if (kernel::distance(sa, ta) > tol && kernel::distance(sb, tb) > tol)
    return kernel::distance(sa, tb) + kernel::distance(ta, sb) < kernel::distance(sa, sb) + kernel::distance(ta, tb);
  // A closed edge: compare the directions in which the polylines leave their start.
  const auto& pa = a.at(EntityType::Edge, s).edge().polyline;
  const auto& pb = b.at(EntityType::Edge, f).edge().polyline;
  if (pa.size() < 2 || pb.size() < 2) return false;
  const Vec3 da = pa[1] - pa[0];
  return dot(da, pb[pb.size() - 2] - pb.back()) > dot(da, pb[1] - pb[0]);
}

bool Matcher::same_edge_geometry(std::uint32_t s, std::uint32_t f) const {
  const EdgeGeometry& ga = a.at(EntityType::Edge, s).edge();
  const EdgeGeometry& gb = b.at(EntityType::Edge, f).edge();
  if (kernel::distance(ga.midpoint, gb.midpoint) > tol || std::abs(ga.length - gb.length) > tol) return false;
  const auto ea = a.ends(s), eb = b.ends(f);
  const auto near = [&](std::uint32_t va, std::uint32_t vb) { return kernel::distance(a.point(va), b.point(vb)) <= tol; };
  return (near(ea[0], eb[0]) && near(ea[1], eb[1])) || (near(ea[0], eb[1]) && near(ea[1], eb[0]));
}

bool Matcher::sides_alike(std::uint32_t s, std::uint32_t f) const {
  const auto fa = distinct_faces(a, s), fb = distinct_faces(b, f);
  if (fa.size() != fb.size() || fa.empty() || fa.size() > 2) return false;
  // A face already matched on the geometry of its edges is alike only its match; otherwise
  // faces are alike when they share a primitive face.
  const auto alike = [&](std::uint32_t x, std::uint32_t y) {
    if (!provisional.is_free_stored(x)) return provisional.fresh_of[x] == y;
    return provisional.is_free_fresh(y) && share(prov_a[x], prov_b[y]);
  };
  if (fa.size() == 1) return alike(fa[0], fb[0]);
  return (alike(fa[0], fb[0]) && alike(fa[1], fb[1])) || (alike(fa[0], fb[1]) && alike(fa[1], fb[0]));
}

void Matcher::pair_edge(std::uint32_t s, std::uint32_t f, bool geometric) {
  m[kEdge].pair(s, f);
  flip[s] = runs_reversed(s, f) ? 1 : 0;
  by_geometry[s] = geometric ? 1 : 0;
}

// --- S1 edges -------------------------------------------------------------------------------

void Matcher::match_edges() {
  const std::uint32_t ne = static_cast<std::uint32_t>(b.count(EntityType::Edge));
  SpatialHash hash(4 * tol);
  for (std::uint32_t f = 0; f < ne; ++f) hash.insert(b.at(EntityType::Edge, f).edge().midpoint, f);
  for (std::uint32_t s = 0; s < a.count(EntityType::Edge); ++s) {  // (a) geometry
    const Entity& es = a.at(EntityType::Edge, s);
    std::uint32_t best = kUnpaired;
    for (std::uint32_t f : hash.near(es.edge().midpoint)) {
      if (!m[kEdge].is_free_fresh(f) || !same_edge_geometry(s, f)) continue;
      if (best == kUnpaired || (b.at(EntityType::Edge, f).name == es.name && b.at(EntityType::Edge, best).name != es.name))
        best = f;
    }
    if (best != kUnpaired) pair_edge(s, best, true);
  }
  // The faces these edges vouch for, to judge the sides of the edges matched next.
  std::vector<char> unused;
  provisional = Pairing(a.count(EntityType::Face), b.count(EntityType::Face));
  pair_greedily(face_candidates(unused), provisional);
  std::map<std::string, std::uint32_t> by_name;  // (b) name, the faces on both sides alike
  for (std::uint32_t f = 0; f < ne; ++f)
    if (m[kEdge].is_free_fresh(f) && !b.at(EntityType::Edge, f).name.empty()) by_name[b.at(EntityType::Edge, f).name] = f;
  for (std::uint32_t s = 0; s < a.count(EntityType::Edge); ++s) {
    if (!m[kEdge].is_free_stored(s)) continue;
    const auto it = by_name.find(a.at(EntityType::Edge, s).name);
    if (it != by_name.end() && m[kEdge].is_free_fresh(it->second) && sides_alike(s, it->second)) pair_edge(s, it->second, false);
  }
  match_edges_by_provenance();  // (c)
}

void Matcher::match_edges_by_provenance() {
  std::map<std::string, std::vector<std::uint32_t>> by_primitive;  // primitive face -> free new edges
  for (std::uint32_t f = 0; f < b.count(EntityType::Edge); ++f)
    if (m[kEdge].is_free_fresh(f))
      for (std::uint32_t face : distinct_faces(b, f))
        for (const std::string& p : prov_b[face]) by_primitive[p].push_back(f);
  std::vector<Candidate> candidates;
  for (std::uint32_t s = 0; s < a.count(EntityType::Edge); ++s) {
    if (!m[kEdge].is_free_stored(s)) continue;
    const auto faces = distinct_faces(a, s);
    if (faces.empty()) continue;
    // A candidate lies on the match of each of its faces, or on a face sharing its primitive
    // faces: the shortest such list of free edges is enough to look through.
    std::vector<std::uint32_t> near;
    for (std::size_t k = 0; k < faces.size(); ++k) {
      std::vector<std::uint32_t> list;
      if (!provisional.is_free_stored(faces[k])) {
        for (std::uint32_t f : b.edges_of_face(provisional.fresh_of[faces[k]]))
          if (m[kEdge].is_free_fresh(f)) list.push_back(f);
      } else {
        for (const std::string& p : prov_a[faces[k]])
          if (const auto it = by_primitive.find(p); it != by_primitive.end()) list.insert(list.end(), it->second.begin(), it->second.end());
      }
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      if (k == 0 || list.size() < near.size()) near = std::move(list);
    }
    const Vec3 mid = a.at(EntityType::Edge, s).edge().midpoint;
    for (std::uint32_t f : near)
      if (sides_alike(s, f)) candidates.push_back({s, f, 0, 0, kernel::distance(mid, b.at(EntityType::Edge, f).edge().midpoint)});
  }
  Pairing chosen(a.count(EntityType::Edge), b.count(EntityType::Edge));
  chosen.fresh_of = m[kEdge].fresh_of;
  chosen.stored_of = m[kEdge].stored_of;
  pair_greedily(candidates, chosen);
  for (std::uint32_t s = 0; s < chosen.fresh_of.size(); ++s)
    if (m[kEdge].is_free_stored(s) && !chosen.is_free_stored(s)) pair_edge(s, chosen.fresh_of[s], false);
}

// --- S2 vertices ----------------------------------------------------------------------------

void Matcher::match_vertices() {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> votes;
  for (std::uint32_t s = 0; s < a.count(EntityType::Edge); ++s) {
    if (m[kEdge].is_free_stored(s)) continue;
    const auto ea = a.ends(s);
    auto eb = b.ends(m[kEdge].fresh_of[s]);
    if (flip[s]) std::swap(eb[0], eb[1]);
    votes.push_back({ea[0], eb[0]});
    votes.push_back({ea[1], eb[1]});
  }
  std::vector<Candidate> candidates = count_votes(std::move(votes));
  for (Candidate& c : candidates) c.distance = kernel::distance(a.point(c.stored), b.point(c.fresh));
  pair_greedily(std::move(candidates), m[kVertex]);
  // A vertex no matched edge speaks for keeps a new vertex at exactly its point.
  SpatialHash hash(4 * tol);
  for (std::uint32_t f = 0; f < b.count(EntityType::Vertex); ++f)
    if (m[kVertex].is_free_fresh(f)) hash.insert(b.point(f), f);
  for (std::uint32_t s = 0; s < a.count(EntityType::Vertex); ++s) {
    if (!m[kVertex].is_free_stored(s)) continue;
    for (std::uint32_t f : hash.near(a.point(s)))
      if (m[kVertex].is_free_fresh(f) && kernel::distance(a.point(s), b.point(f)) <= tol) {
        m[kVertex].pair(s, f);
        break;
      }
  }
}

// --- S3 faces, loops and shells; S4 bodies --------------------------------------------------

std::vector<Candidate> Matcher::face_candidates(std::vector<char>& too_few) const {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> votes;
  too_few.assign(a.count(EntityType::Face), 0);  // §4.1.3: fewer than two live edges
  for (std::uint32_t face = 0; face < a.count(EntityType::Face); ++face) {
    const auto edges = a.edges_of_face(face);
    std::size_t live = 0;
    bool closed = false;  // a live closed edge (a circle) bounds a face by itself
    for (std::uint32_t e : edges)
      if (!m[kEdge].is_free_stored(e)) {
        ++live;
        closed = closed || a.ends(e)[0] == a.ends(e)[1];
      }
    too_few[face] = !edges.empty() && live < 2 && !closed;
    for (const DesignLink& loop : a.below(EntityType::Face, face))
      for (const DesignLink& e : a.below(EntityType::Loop, loop.slot)) {
        if (m[kEdge].is_free_stored(e.slot)) continue;
        const int want = flip[e.slot] ? -e.orientation : e.orientation;
        for (const DesignLink& g : b.faces_of_edge(m[kEdge].fresh_of[e.slot]))
          if (g.orientation == want) votes.push_back({face, g.slot});
      }
  }
  std::vector<Candidate> out = count_votes(std::move(votes));
  for (Candidate& c : out) {
    c.rank = a.at(EntityType::Face, c.stored).name == b.at(EntityType::Face, c.fresh).name ? 0 : 1;
    c.distance = kernel::distance(a.at(EntityType::Face, c.stored).face().centroid, b.at(EntityType::Face, c.fresh).face().centroid);
  }
  return out;
}

void Matcher::match_faces() {
  std::vector<char> too_few;
  face_votes = face_candidates(too_few);
  // Such a face is Deprecated, but its votes still tell which face absorbed it (a merge).
  std::vector<Candidate> eligible;
  std::copy_if(face_votes.begin(), face_votes.end(), std::back_inserter(eligible), [&](const Candidate& c) { return !too_few[c.stored]; });
  pair_greedily(std::move(eligible), m[kFace]);
  // A face without edges (a whole sphere or torus) by name and surface kind.
  std::map<std::string, std::uint32_t> by_name;
  for (std::uint32_t g = 0; g < b.count(EntityType::Face); ++g)
    if (m[kFace].is_free_fresh(g) && b.edges_of_face(g).empty()) by_name[b.at(EntityType::Face, g).name] = g;
  for (std::uint32_t face = 0; face < a.count(EntityType::Face); ++face) {
    if (!m[kFace].is_free_stored(face) || !a.edges_of_face(face).empty()) continue;
    const auto it = by_name.find(a.at(EntityType::Face, face).name);
    if (it != by_name.end() && m[kFace].is_free_fresh(it->second) &&
        kernel::surface_kind(a.at(EntityType::Face, face).face().surface) ==
            kernel::surface_kind(b.at(EntityType::Face, it->second).face().surface))
      m[kFace].pair(face, it->second);
  }
}

void Matcher::match_loops() {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> votes;
  for (std::uint32_t face = 0; face < a.count(EntityType::Face); ++face) {
    if (m[kFace].is_free_stored(face)) continue;
    const std::uint32_t g = m[kFace].fresh_of[face];
    for (const DesignLink& loop : a.below(EntityType::Face, face))
      for (const DesignLink& e : a.below(EntityType::Loop, loop.slot)) {
        if (m[kEdge].is_free_stored(e.slot)) continue;
        const int want = flip[e.slot] ? -e.orientation : e.orientation;
        for (const DesignLink& l : b.above(EntityType::Edge, m[kEdge].fresh_of[e.slot]))
          if (l.orientation == want && b.above(EntityType::Loop, l.slot).front().slot == g) votes.push_back({loop.slot, l.slot});
      }
  }
  pair_greedily(count_votes(std::move(votes)), m[kLoop]);
}

void Matcher::match_upward(std::size_t type, std::size_t child) {
  const auto bounded = static_cast<EntityType>(type), bounding = static_cast<EntityType>(child);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> votes;
  for (std::uint32_t x = 0; x < a.count(bounded); ++x)
    for (const DesignLink& c : a.below(bounded, x)) {
      if (m[child].is_free_stored(c.slot)) continue;
      for (const DesignLink& y : b.above(bounding, m[child].fresh_of[c.slot])) votes.push_back({x, y.slot});
    }
  pair_greedily(count_votes(std::move(votes)), m[type]);
}

void Matcher::run() {
  match_edges();
  match_vertices();
  match_faces();
  match_loops();
  match_upward(kShell, kFace);
  match_upward(kBody, kShell);
}

DesignClassification classify_design(const Cds& stored, const Cds& fresh) {
  const DesignView a(stored), b(fresh);
  Matcher matcher(a, b);
  matcher.run();
  return classification_of(matcher);
}

}  // namespace vtm::vt
