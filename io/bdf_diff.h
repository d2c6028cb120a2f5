// SPDX-License-Identifier: AGPL-3.0-or-later
/// What of an old bulk-data deck survives in a new one, by GRID and element id: the measure
/// of a design-change update, whose untouched mesh collectors must keep their nodes and
/// elements (paper §5.3: ids of untouched cells never change; §5.4 the spliced deck).
///
/// Nodes (GRID) are compared by id:
///   kept     same id, coordinates within `tol` (Euclidean distance)
///   moved    same id, farther than `tol`
///   removed  id only in the old deck;  added: id only in the new deck
/// Elements (the six cards of io/bdf.h) are compared by id, in disjoint classes:
///   kept         same card, PID and node ids in order, and every node kept
///   moved        same card and node ids, but a node moved or vanished (any PID)
///   pid_changed  same card and node ids, every node kept, another PID
///   reused_id    the id now names another card or other node ids
///   removed / added   the id is in one deck only
///   changed = moved + pid_changed + reused_id
/// Per property id (PID): element figures of the old elements under their old PID, `added`
/// and `pid_changed_in` under the new PID, `new` the new deck's count; node figures of the
/// distinct nodes the PID's old elements use (kept, moved, removed) and the added nodes its
/// new elements use. A PID is `untouched` when every old element of it is kept (so every
/// node of them is kept) and the new deck has no other element in it: kept == old == new.
///
/// Names follow the diff of the mesh checker used before vtmesh had its own (nodes kept,
/// moved, removed, added; elements kept, moved, reused_id, removed, added, pid_changed;
/// per PID untouched); deviation: there an element that changed PID still counts as kept,
/// here it does not.
///
/// Streaming: the old deck is read whole (GRIDs and element records in flat arrays sorted
/// by id, read_bdf), the new deck is streamed card by card through the same scanner and card
/// parser; of the new deck only a status per old entity and the ids absent from the old
/// deck are held. Memory: O(old deck + added entities).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

namespace vtm::io {

struct BdfDiffOptions {
  /// Absolute coordinate tolerance; default 1e-6 x the bounding-box diagonal of the old
  /// deck's GRIDs.
  std::optional<double> tol;
  std::size_t max_examples = 10;  // ids listed per kind of change
};

struct NodeDiff {
  std::size_t old_count = 0, new_count = 0;
  std::size_t kept = 0, moved = 0, removed = 0, added = 0;
  double max_move = 0;                       // over the ids in both decks
  std::vector<std::uint32_t> moved_examples;  // smallest ids first
  friend bool operator==(const NodeDiff&, const NodeDiff&) = default;
};

struct ElementDiff {
  std::size_t old_count = 0, new_count = 0;
  std::size_t kept = 0, moved = 0, pid_changed = 0, reused_id = 0, removed = 0, added = 0;
  std::size_t changed() const { return moved + pid_changed + reused_id; }
  std::vector<std::uint32_t> moved_examples, pid_changed_examples, reused_examples;
  friend bool operator==(const ElementDiff&, const ElementDiff&) = default;
};

struct PidDiff {
  std::size_t old_count = 0, new_count = 0;
  std::size_t kept = 0, moved = 0, pid_changed_out = 0, reused_id = 0, removed = 0;
  std::size_t added = 0, pid_changed_in = 0;  // by new PID
  // Distinct nodes of the old elements (kept, moved, removed) and added nodes of the new ones.
  std::size_t nodes_kept = 0, nodes_moved = 0, nodes_removed = 0, nodes_added = 0;
  bool untouched() const { return kept == old_count && new_count == old_count; }
  friend bool operator==(const PidDiff&, const PidDiff&) = default;
};

struct BdfDiff {
  double tol = 0;  // the tolerance used
  NodeDiff nodes;
  ElementDiff elements;
  std::map<std::uint32_t, PidDiff> pids;  // every PID of either deck, ascending
  friend bool operator==(const BdfDiff&, const BdfDiff&) = default;
};

/// Compares `old_deck` with `new_deck` (layout above).
/// Pre: options.tol, if given, finite and >= 0 (ContractError).
/// Throws InputError naming the file (and line) if a deck is unreadable as for read_bdf, or
/// has a GRID or element id twice; IoError if a file cannot be opened or read.
/// Post: deterministic; diff of a deck with itself: everything kept, every PID untouched.
/// Complexity: O(n log n) in the size of both decks.
BdfDiff diff_bdf(const std::filesystem::path& old_deck, const std::filesystem::path& new_deck,
                 const BdfDiffOptions& options = {});

}  // namespace vtm::io
