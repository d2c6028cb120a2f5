// SPDX-License-Identifier: AGPL-3.0-or-later
/// The matcher behind classify_design (vt/design_classification.h, paper §4.1): one-to-one
/// pairings per entity type between a stored design and a new one, by slot of vt::DesignView.
/// Internal to vt: design_classification.cpp matches, design_classification_report.cpp turns the
/// pairings into classes and reports.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "vt/design_classification.h"
#include "vt/design_view.h"

namespace vtm::vt {

inline constexpr std::uint32_t kUnpaired = 0xFFFFFFFF;

/// A one-to-one pairing of stored slots with new-design slots of one type.
struct Pairing {
  Pairing() = default;
  Pairing(std::size_t stored, std::size_t fresh);
  bool is_free_stored(std::uint32_t s) const { return fresh_of[s] == kUnpaired; }
  bool is_free_fresh(std::uint32_t f) const { return stored_of[f] == kUnpaired; }
  /// Pre: both free (else ContractError).
  void pair(std::uint32_t s, std::uint32_t f);
  std::vector<std::uint32_t> fresh_of;  // by stored slot; kUnpaired
  std::vector<std::uint32_t> stored_of; // by new slot
};

/// A possible pair: more votes first, then lower rank, then smaller distance, then slots.
struct Candidate {
  std::uint32_t stored = 0, fresh = 0;
  int votes = 0;
  int rank = 0;
  double distance = 0;
};

/// Pairs candidates best first while both ends are free.
void pair_greedily(std::vector<Candidate> candidates, Pairing& p);
/// (stored, fresh) votes -> one candidate per distinct pair with its vote count, ascending pair.
std::vector<Candidate> count_votes(std::vector<std::pair<std::uint32_t, std::uint32_t>> votes);

/// Points hashed into cubes of side `cell`; near(p) lists the items of the 27 cubes around p,
/// ascending (every item within `cell` of p is among them).
class SpatialHash {
 public:
  explicit SpatialHash(double cell);
  void insert(const kernel::Vec3& p, std::uint32_t item);
  std::vector<std::uint32_t> near(const kernel::Vec3& p) const;

 private:
  using Key = std::array<std::int64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  Key key(const kernel::Vec3& p) const;
  double cell_;
  std::unordered_map<Key, std::vector<std::uint32_t>, KeyHash> cells_;
};

/// The state of one classification: the pairings of every type, built by run() in the order
/// S1 edges, S2 vertices, S3 faces, loops, shells, S4 bodies.
struct Matcher {
  Matcher(const DesignView& stored, const DesignView& fresh);
  void run();

  const DesignView& a;  // stored
  const DesignView& b;  // new design
  double diagonal = 0, tol = 0;
  std::array<Pairing, 6> m;             // by EntityType
  std::vector<char> flip;               // by stored edge: its match runs the other way
  std::vector<char> by_geometry;        // by stored edge: matched on its geometry (S1 a)
  std::vector<std::vector<std::string>> prov_a, prov_b;  // sorted provenance by face slot
  std::vector<Candidate> face_votes;    // every (stored face, new face) that shares an edge side
  Pairing provisional;                  // faces as the edges matched on geometry pair them (S1 b, c)

  bool runs_reversed(std::uint32_t s, std::uint32_t f) const;
  bool same_edge_geometry(std::uint32_t s, std::uint32_t f) const;
  bool sides_alike(std::uint32_t s, std::uint32_t f) const;

 private:
  void pair_edge(std::uint32_t s, std::uint32_t f, bool geometric);
  void match_edges();
  void match_edges_by_provenance();
  void match_vertices();
  /// (stored face, new face) voted for by the edges matched so far; too_few[face]: its matched
  /// edges cannot bound it any more (§4.1.3, see the header).
  std::vector<Candidate> face_candidates(std::vector<char>& too_few) const;
  void match_faces();
  void match_loops();
  void match_upward(std::size_t type, std::size_t child);
};

/// The classes and reports of a finished matcher.
DesignClassification classification_of(const Matcher& matcher);

}  // namespace vtm::vt
