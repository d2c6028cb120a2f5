// SPDX-License-Identifier: AGPL-3.0-or-later
// splice_bdf (paper §5.4): pass 1 reads the old deck's ids and checks the replacement
// against it; pass 2 streams the old deck into the new one, card by card:
//
//   old deck                          new deck
//   header, BEGIN BULK, MAT1          copied
//   PSOLID 1, 2 (2 replaced)          PSOLID 1 copied, PSOLID 2 rewritten, + new PSOLID 7
//   GRID ... (some removed, moved)    kept GRIDs copied, moved ones rewritten, removed
//                                     ones dropped, + new GRIDs after the last old one
//   $ Mesh collector PID 1 ...        copied byte for byte
//   $ Mesh collector PID 2 ...        new header + new elements of PID 2 (old ones dropped)
//   ...                               + collector 7 (a PID without old elements)
//   ENDDATA, trailing lines           copied
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <set>

#include "io/atomic_write.h"
#include "io/bdf.h"
#include "io/bdf_cards.h"
#include "io/bdf_parse.h"
#include "io/bdf_scanner.h"
#include "io/id_index.h"
#include "io/output_file.h"
#include "kernel/error.h"

namespace vtm::io {
namespace {

using detail::BdfItem;
using hexmesh::Element;

// A set of ids in 1..kMaxBdfId as bits (at most 12.5 MB).
class IdBits {
 public:
  void set(std::uint32_t id) {
    if (id >= bits_.size()) bits_.resize(std::max<std::size_t>(id + 1, 2 * bits_.size()));
    bits_[id] = true;
  }
  bool test(std::uint32_t id) const { return id < bits_.size() && bits_[id]; }
  std::uint32_t end() const { return static_cast<std::uint32_t>(bits_.size()); }

 private:
  std::vector<bool> bits_;
};

// The kinds of card whose first run receives the new cards of that kind.
enum class Run { Property, Grid, Element, Other };

Run run_of(const BdfItem& c) {
  if (c.name == "GRID") return Run::Grid;
  if (detail::element_type_of(c.name)) return Run::Element;
  if (c.name == "PSOLID" || c.name == "PSHELL") return Run::Property;
  return Run::Other;
}

// What pass 1 learns of the old deck.
struct OldDeck {
  IdBits grids;
  IdBits used_by_kept;     // nodes of the elements that stay
  IdBits used_by_removed;  // nodes of the elements of replaced PIDs
  std::set<std::uint32_t> property_ids;
  std::set<std::uint32_t> pids_with_elements;  // replaced PIDs with old elements
  std::map<std::uint32_t, std::string> comments;  // "$ PID n: text"
  std::size_t removed_elements = 0;
};

class Splicer {
 public:
  Splicer(const std::filesystem::path& old_deck, const BdfSplice& splice);
  void scan();                          // pass 1
  void plan();                          // what to drop and add; checks references
  void write(detail::OutputFile& out);  // pass 2
  const BdfSpliceStats& stats() const { return stats_; }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("splice_bdf: '{}': {}", old_.string(), what));
  }
  bool replaced(std::uint32_t pid) const { return s_.replaced_pids.count(pid) != 0; }
  void require_small(const BdfItem& c, std::uint32_t id) const;
  void scan_card(const BdfItem& c);
  void scan_element(const BdfItem& c, const Element& e);
  void card(const BdfItem& c);
  void element(const BdfItem& c, const Element& e);
  void end_run();
  void insert(Run run);
  void finish();
  void write_collector(std::uint32_t pid);
  bool is_stale_comment(std::string_view raw) const;
  bool emptied(std::uint32_t pid) const;  // BdfSplice::drop_emptied_properties applies to pid
  void flush_comments();

  std::filesystem::path old_;
  const BdfSplice& s_;
  detail::CardParser parser_;
  detail::IdIndex new_nodes_;
  detail::IdIndex new_elements_;
  std::map<std::uint32_t, std::vector<std::size_t>> new_by_pid_;  // positions, ascending id
  std::map<std::uint32_t, const BdfProperty*> new_properties_;
  OldDeck old_deck_;
  IdBits drop_;                            // GRIDs to drop
  std::set<std::uint32_t> new_collectors_;  // replaced PIDs with new but no old elements
  // Pass 2.
  detail::OutputFile* out_ = nullptr;
  Run run_ = Run::Other;
  std::array<bool, 3> inserted_{};
  std::set<std::uint32_t> written_;
  std::vector<std::string> comments_;  // comment lines waiting for the next card
  BdfSpliceStats stats_;
};

Splicer::Splicer(const std::filesystem::path& old_deck, const BdfSplice& splice)
    : old_(old_deck),
      s_(splice),
      parser_("splice_bdf", old_deck),
      new_nodes_(detail::index_of(splice.replacement.nodes)),
      new_elements_(detail::index_of(splice.replacement.elements)) {
  detail::require_writable(s_.replacement, "splice_bdf", false);
  detail::require_properties(s_.replacement, s_.properties, "splice_bdf", false);
  VTM_REQUIRE(s_.material_id >= 1 && s_.material_id <= detail::kMaxBdfId,
              "splice_bdf: material id outside 1..99999999");
  VTM_REQUIRE(std::isfinite(s_.shell_thickness), "splice_bdf: shell thickness not finite");
  for (std::size_t i = 0; i < s_.replacement.elements.size(); ++i) {
    const Element& e = s_.replacement.elements[i];
    VTM_REQUIRE(replaced(e.property), fmt::format("splice_bdf: replacement element {} is in "
                                                  "PID {}, which is not replaced", e.id, e.property));
    new_by_pid_[e.property].push_back(i);
  }
  for (const BdfProperty& p : s_.properties) {
    VTM_REQUIRE(replaced(p.id), fmt::format("splice_bdf: property {} is not replaced", p.id));
    new_properties_[p.id] = &p;
  }
  for (const hexmesh::Node& n : s_.replacement.nodes)
    VTM_REQUIRE(s_.removed_nodes.count(n.id) == 0,
                fmt::format("splice_bdf: node {} is both removed and a replacement node", n.id));
}

void Splicer::require_small(const BdfItem& c, std::uint32_t id) const {
  if (id > detail::kMaxBdfId)
    parser_.fail(c.line, fmt::format("{}: id {} exceeds 99999999, the largest id splice_bdf "
                                     "handles", c.name, id));
}

void Splicer::scan_element(const BdfItem& c, const Element& e) {
  require_small(c, e.id);
  for (int k = 0; k < hexmesh::node_count(e.type); ++k) require_small(c, e.nodes[k]);
  if (replaced(e.property)) {
    ++old_deck_.removed_elements;
    old_deck_.pids_with_elements.insert(e.property);
    for (int k = 0; k < hexmesh::node_count(e.type); ++k) old_deck_.used_by_removed.set(e.nodes[k]);
    return;
  }
  if (new_elements_.contains(e.id))
    parser_.fail(c.line, fmt::format("{} {} (PID {}, kept) has the id of a replacement element",
                                     c.name, e.id, e.property));
  for (int k = 0; k < hexmesh::node_count(e.type); ++k) {
    if (s_.removed_nodes.count(e.nodes[k]))
      parser_.fail(c.line, fmt::format("{} {} (PID {}, kept) uses GRID {}, which the splice "
                                       "removes", c.name, e.id, e.property, e.nodes[k]));
    old_deck_.used_by_kept.set(e.nodes[k]);
  }
}

void Splicer::scan_card(const BdfItem& c) {
  parser_.require_readable(c);
  if (c.name == "GRID") {
    const std::uint32_t id = parser_.grid(c).id;
    require_small(c, id);
    if (old_deck_.grids.test(id)) parser_.fail(c.line, fmt::format("GRID {} is defined again", id));
    old_deck_.grids.set(id);
  } else if (const auto type = detail::element_type_of(c.name)) {
    scan_element(c, parser_.element(c, *type));
  } else if (c.name == "PSOLID" || c.name == "PSHELL") {
    old_deck_.property_ids.insert(parser_.property(c).id);
  }
}

void Splicer::scan() {
  detail::BdfScanner scanner(old_, "splice_bdf");
  while (const BdfItem* item = scanner.next()) {
    if (item->kind == BdfItem::Kind::Card) scan_card(*item);
    if (item->kind == BdfItem::Kind::Orphan)
      parser_.fail(item->line, "continuation line without a card above it");
    if (item->kind == BdfItem::Kind::Text)
      if (auto pc = detail::property_comment(item->raw)) old_deck_.comments[pc->first] = pc->second;
  }
}

void Splicer::plan() {
  IdBits used_by_new;
  for (const Element& e : s_.replacement.elements)
    for (int k = 0; k < hexmesh::node_count(e.type); ++k) {
      const std::uint32_t n = e.nodes[k];
      used_by_new.set(n);
      VTM_REQUIRE(s_.removed_nodes.count(n) == 0,
                  fmt::format("splice_bdf: replacement element {} uses removed node {}", e.id, n));
      if (!new_nodes_.contains(n) && !old_deck_.grids.test(n))
        fail(fmt::format("replacement element {} uses GRID {}, which neither the deck nor the "
                         "replacement has", e.id, n));
    }
  for (std::uint32_t id : s_.removed_nodes)
    if (old_deck_.grids.test(id)) drop_.set(id);
  const IdBits& removed = old_deck_.used_by_removed;
  if (s_.drop_unused_nodes)
    for (std::uint32_t id = 0; id < removed.end(); ++id)
      if (removed.test(id) && !old_deck_.used_by_kept.test(id) && !used_by_new.test(id) &&
          !new_nodes_.contains(id))
        drop_.set(id);
  for (const auto& [pid, positions] : new_by_pid_)
    if (!old_deck_.pids_with_elements.count(pid)) new_collectors_.insert(pid);
  for (std::uint32_t pid : new_collectors_)
    if (!old_deck_.property_ids.count(pid) && !new_properties_.count(pid))
      fail(fmt::format("new collector PID {} has no property card", pid));
  stats_.removed_elements = old_deck_.removed_elements;
}

bool Splicer::is_stale_comment(std::string_view raw) const {
  if (const auto pid = detail::collector_header_pid(raw)) return replaced(*pid);
  if (const auto pc = detail::property_comment(raw)) return new_properties_.count(pc->first) != 0 || emptied(pc->first);
  return false;
}

bool Splicer::emptied(std::uint32_t pid) const {
  return s_.drop_emptied_properties && replaced(pid) && !new_by_pid_.count(pid) && !new_properties_.count(pid);
}

void Splicer::flush_comments() {
  for (const std::string& c : comments_) out_->write(c);
  comments_.clear();
}

void Splicer::write_collector(std::uint32_t pid) {
  written_.insert(pid);
  const auto it = new_by_pid_.find(pid);
  if (it == new_by_pid_.end()) return;  // the collector is deleted
  std::string comment;
  if (const auto p = new_properties_.find(pid); p != new_properties_.end()) comment = p->second->comment;
  else if (const auto c = old_deck_.comments.find(pid); c != old_deck_.comments.end()) comment = c->second;
  detail::write_collector_header(out_->buffer(), pid, comment);
  for (std::size_t i : it->second) {
    detail::write_element(out_->buffer(), s_.replacement.elements[i]);
    out_->maybe_flush();
  }
  stats_.added_elements += it->second.size();
}

void Splicer::insert(Run run) {
  const auto k = static_cast<std::size_t>(run);
  if (run == Run::Other || inserted_[k]) return;
  inserted_[k] = true;
  std::string& out = out_->buffer();
  if (run == Run::Property) {
    for (const auto& [pid, p] : new_properties_)
      if (!old_deck_.property_ids.count(pid))
        detail::write_property(out, *p, s_.material_id, s_.shell_thickness);
  } else if (run == Run::Grid) {
    for (const hexmesh::Node& n : s_.replacement.nodes)
      if (!old_deck_.grids.test(n.id)) {
        detail::write_grid(out, n);
        ++stats_.added_nodes;
        out_->maybe_flush();
      }
  } else {
    for (std::uint32_t pid : new_collectors_) write_collector(pid);
  }
}

void Splicer::end_run() { insert(run_); }

void Splicer::finish() {
  end_run();
  for (Run r : {Run::Property, Run::Grid, Run::Element}) insert(r);
  flush_comments();
}

void Splicer::element(const BdfItem& c, const Element& e) {
  if (!replaced(e.property)) {
    out_->write(c.raw);
    ++stats_.kept_elements;
  } else if (!written_.count(e.property)) {
    write_collector(e.property);
  }
}

void Splicer::card(const BdfItem& c) {
  const Run run = run_of(c);
  if (run != run_) {
    end_run();
    run_ = run;
  }
  flush_comments();
  if (run == Run::Grid) {
    const std::uint32_t id = parser_.grid(c).id;
    if (drop_.test(id)) {
      ++stats_.removed_nodes;
    } else if (const auto k = new_nodes_.find(id)) {
      detail::write_grid(out_->buffer(), s_.replacement.nodes[*k]);
      ++stats_.updated_nodes;
    } else {
      out_->write(c.raw);
      ++stats_.kept_nodes;
    }
  } else if (run == Run::Element) {
    element(c, parser_.element(c, *detail::element_type_of(c.name)));
  } else if (run == Run::Property) {
    const auto p = new_properties_.find(parser_.property(c).id);
    if (emptied(parser_.property(c).id)) {
      // a deleted collector: its property card goes with it
    } else if (p == new_properties_.end()) out_->write(c.raw);
    else detail::write_property(out_->buffer(), *p->second, s_.material_id, s_.shell_thickness);
  } else {
    out_->write(c.raw);
  }
  out_->maybe_flush();
}

void Splicer::write(detail::OutputFile& out) {
  out_ = &out;
  detail::BdfScanner scanner(old_, "splice_bdf");
  bool ended = false;
  while (const BdfItem* item = scanner.next()) {
    switch (item->kind) {
      case BdfItem::Kind::Text:
        if (ended) out.write(item->raw);
        else if (!is_stale_comment(item->raw)) comments_.push_back(item->raw);
        break;
      case BdfItem::Kind::BeginBulk:
        flush_comments();
        out.write(item->raw);
        break;
      case BdfItem::Kind::Card: card(*item); break;
      case BdfItem::Kind::EndData:
        finish();
        out.write(item->raw);
        ended = true;
        break;
      case BdfItem::Kind::Orphan: break;  // pass 1 has failed on it
    }
  }
  if (!ended) finish();
  out.close();
}

}  // namespace

BdfSpliceStats splice_bdf(const std::filesystem::path& old_deck,
                          const std::filesystem::path& new_deck, const BdfSplice& splice) {
  Splicer splicer(old_deck, splice);
  splicer.scan();
  splicer.plan();
  write_atomically(new_deck, "splice_bdf", [&](const std::filesystem::path& tmp) {
    detail::OutputFile out(tmp, "splice_bdf");
    splicer.write(out);
  });
  return splicer.stats();
}

}  // namespace vtm::io
