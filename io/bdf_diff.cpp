// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/bdf_diff.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "io/bdf.h"
#include "io/bdf_cards.h"
#include "io/bdf_parse.h"
#include "io/bdf_scanner.h"
#include "io/id_index.h"
#include "kernel/error.h"

namespace vtm::io {
namespace {

using detail::BdfItem;
using hexmesh::Element;
using hexmesh::Node;

enum class NodeState : std::uint8_t { Absent, Kept, Moved };
// Pending: same card and node ids; classified once every GRID of the new deck is known.
enum class ElementState : std::uint8_t { Absent, Pending, Reused };

struct IdLine {
  std::uint32_t id = 0;
  std::size_t line = 0;
};

double diagonal(const std::vector<Node>& nodes) {
  if (nodes.empty()) return 0;
  kernel::Vec3 lo = nodes.front().point, hi = lo;
  for (const Node& n : nodes) {
    lo = {std::min(lo.x, n.point.x), std::min(lo.y, n.point.y), std::min(lo.z, n.point.z)};
    hi = {std::max(hi.x, n.point.x), std::max(hi.y, n.point.y), std::max(hi.z, n.point.z)};
  }
  return std::hypot(hi.x - lo.x, hi.y - lo.y, hi.z - lo.z);
}

bool same_connectivity(const Element& a, const Element& b) {
  if (a.type != b.type) return false;
  const int n = hexmesh::node_count(a.type);
  return std::equal(a.nodes.begin(), a.nodes.begin() + n, b.nodes.begin());
}

const BdfDiffOptions& checked(const BdfDiffOptions& options) {
  VTM_REQUIRE(!options.tol || (std::isfinite(*options.tol) && *options.tol >= 0),
              "diff_bdf: the tolerance must be finite and >= 0");
  return options;
}

void add_example(std::vector<std::uint32_t>& examples, std::uint32_t id, std::size_t max) {
  if (examples.size() < max) examples.push_back(id);
}

class DiffBuilder {
 public:
  DiffBuilder(const std::filesystem::path& old_deck, const std::filesystem::path& new_deck,
              const BdfDiffOptions& options);
  BdfDiff run();

 private:
  void grid(const Node& n, std::size_t line);
  void element(const Element& e, std::size_t line);
  PidDiff& pid(std::uint32_t p);
  void sort_unique(std::vector<IdLine>& ids, const char* what) const;
  void finish_nodes();
  void finish_elements();
  void finish_pid_nodes();

  std::filesystem::path new_file_;
  BdfDiffOptions options_;
  detail::CardParser parser_;
  hexmesh::Mesh old_;
  detail::IdIndex node_index_, element_index_;
  double tol_ = 0;
  std::vector<NodeState> node_state_;
  std::vector<ElementState> element_state_;
  std::vector<std::uint32_t> element_new_pid_;  // for Pending elements
  std::vector<IdLine> new_only_nodes_, new_only_elements_;
  std::vector<std::uint64_t> added_node_uses_;  // new PID << 32 | GRID id absent from old
  BdfDiff diff_;
  std::map<std::uint32_t, PidDiff>::iterator last_pid_;
};

DiffBuilder::DiffBuilder(const std::filesystem::path& old_deck, const std::filesystem::path& new_deck,
                         const BdfDiffOptions& options)
    : new_file_(new_deck),
      options_(checked(options)),
      parser_("diff_bdf", new_deck),
      old_(read_bdf(old_deck).mesh),
      node_index_(detail::index_of(old_.nodes)),
      element_index_(detail::index_of(old_.elements)),
      node_state_(old_.nodes.size(), NodeState::Absent),
      element_state_(old_.elements.size(), ElementState::Absent),
      element_new_pid_(old_.elements.size(), 0),
      last_pid_(diff_.pids.end()) {
  tol_ = options.tol ? *options.tol : 1e-6 * diagonal(old_.nodes);
}

PidDiff& DiffBuilder::pid(std::uint32_t p) {
  if (last_pid_ == diff_.pids.end() || last_pid_->first != p) last_pid_ = diff_.pids.try_emplace(p).first;
  return last_pid_->second;
}

void DiffBuilder::grid(const Node& n, std::size_t line) {
  const auto i = node_index_.find(n.id);
  if (!i) return new_only_nodes_.push_back({n.id, line});
  if (node_state_[*i] != NodeState::Absent)
    parser_.fail(line, fmt::format("GRID {} is defined again", n.id));
  const kernel::Vec3& p = old_.nodes[*i].point;
  const double d = std::hypot(n.point.x - p.x, n.point.y - p.y, n.point.z - p.z);
  diff_.nodes.max_move = std::max(diff_.nodes.max_move, d);
  node_state_[*i] = d <= tol_ ? NodeState::Kept : NodeState::Moved;
}

void DiffBuilder::element(const Element& e, std::size_t line) {
  ++pid(e.property).new_count;
  for (int k = 0; k < hexmesh::node_count(e.type); ++k)
    if (!node_index_.contains(e.nodes[k]))
      added_node_uses_.push_back(std::uint64_t{e.property} << 32 | e.nodes[k]);
  const auto i = element_index_.find(e.id);
  if (!i) {
    ++pid(e.property).added;
    return new_only_elements_.push_back({e.id, line});
  }
  if (element_state_[*i] != ElementState::Absent)
    parser_.fail(line, fmt::format("{} id {} is defined again", detail::card_name(e.type), e.id));
  if (same_connectivity(old_.elements[*i], e)) {
    element_state_[*i] = ElementState::Pending;
    element_new_pid_[*i] = e.property;
  } else {
    element_state_[*i] = ElementState::Reused;
  }
}

void DiffBuilder::sort_unique(std::vector<IdLine>& ids, const char* what) const {
  std::stable_sort(ids.begin(), ids.end(), [](const IdLine& a, const IdLine& b) { return a.id < b.id; });
  for (std::size_t k = 1; k < ids.size(); ++k)
    if (ids[k].id == ids[k - 1].id)
      parser_.fail(std::max(ids[k].line, ids[k - 1].line),
                   fmt::format("{} {} is defined again (also on line {})", what, ids[k].id,
                               std::min(ids[k].line, ids[k - 1].line)));
}

void DiffBuilder::finish_nodes() {
  NodeDiff& d = diff_.nodes;
  d.old_count = old_.nodes.size();
  for (std::size_t i = 0; i < old_.nodes.size(); ++i) {
    switch (node_state_[i]) {
      case NodeState::Absent: ++d.removed; break;
      case NodeState::Kept: ++d.kept; break;
      case NodeState::Moved:
        ++d.moved;
        add_example(d.moved_examples, old_.nodes[i].id, options_.max_examples);
        break;
    }
  }
  sort_unique(new_only_nodes_, "GRID");
  d.added = new_only_nodes_.size();
  d.new_count = d.kept + d.moved + d.added;
}

void DiffBuilder::finish_elements() {
  ElementDiff& d = diff_.elements;
  const std::size_t max = options_.max_examples;
  d.old_count = old_.elements.size();
  for (std::size_t i = 0; i < old_.elements.size(); ++i) {
    const Element& e = old_.elements[i];
    PidDiff& p = pid(e.property);
    ++p.old_count;
    if (element_state_[i] == ElementState::Absent) {
      ++d.removed, ++p.removed;
    } else if (element_state_[i] == ElementState::Reused) {
      ++d.reused_id, ++p.reused_id;
      add_example(d.reused_examples, e.id, max);
    } else {
      const bool nodes_kept =
          std::all_of(e.nodes.begin(), e.nodes.begin() + hexmesh::node_count(e.type), [&](std::uint32_t n) {
            return node_state_[*node_index_.find(n)] == NodeState::Kept;
          });
      if (!nodes_kept) {
        ++d.moved, ++p.moved;
        add_example(d.moved_examples, e.id, max);
      } else if (element_new_pid_[i] != e.property) {
        ++d.pid_changed, ++p.pid_changed_out;
        ++pid(element_new_pid_[i]).pid_changed_in;
        add_example(d.pid_changed_examples, e.id, max);
      } else {
        ++d.kept, ++p.kept;
      }
    }
  }
  sort_unique(new_only_elements_, "element id");
  d.added = new_only_elements_.size();
  d.new_count = d.old_count - d.removed + d.added;
}

// Distinct nodes per PID: the old elements in PID order, each node counted at the first
// element of a PID that uses it.
void DiffBuilder::finish_pid_nodes() {
  std::vector<std::uint32_t> order(old_.elements.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return old_.elements[a].property < old_.elements[b].property;
  });
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> last(old_.nodes.size(), kNone);
  for (std::uint32_t i : order) {
    const Element& e = old_.elements[i];
    PidDiff& p = pid(e.property);
    for (int k = 0; k < hexmesh::node_count(e.type); ++k) {
      const std::uint32_t n = *node_index_.find(e.nodes[k]);
      if (last[n] == e.property) continue;
      last[n] = e.property;
      switch (node_state_[n]) {
        case NodeState::Absent: ++p.nodes_removed; break;
        case NodeState::Kept: ++p.nodes_kept; break;
        case NodeState::Moved: ++p.nodes_moved; break;
      }
    }
  }
  std::sort(added_node_uses_.begin(), added_node_uses_.end());
  added_node_uses_.erase(std::unique(added_node_uses_.begin(), added_node_uses_.end()), added_node_uses_.end());
  for (std::uint64_t use : added_node_uses_) {
    const auto id = static_cast<std::uint32_t>(use & 0xFFFFFFFFu);
    const bool is_grid = std::binary_search(new_only_nodes_.begin(), new_only_nodes_.end(), IdLine{id, 0},
                                            [](const IdLine& a, const IdLine& b) { return a.id < b.id; });
    if (is_grid) ++pid(static_cast<std::uint32_t>(use >> 32)).nodes_added;
  }
}

BdfDiff DiffBuilder::run() {
  detail::BdfScanner scanner(new_file_, "diff_bdf");
  while (const BdfItem* item = scanner.next()) {
    if (item->kind == BdfItem::Kind::Orphan)
      parser_.fail(item->line, "continuation line without a card above it");
    if (item->kind != BdfItem::Kind::Card) continue;
    parser_.require_readable(*item);
    if (item->name == "GRID") {
      grid(parser_.grid(*item), item->line);
    } else if (const auto type = detail::element_type_of(item->name)) {
      element(parser_.element(*item, *type), item->line);
    }
  }
  diff_.tol = tol_;
  finish_nodes();
  finish_elements();
  finish_pid_nodes();
  return std::move(diff_);
}

}  // namespace

BdfDiff diff_bdf(const std::filesystem::path& old_deck, const std::filesystem::path& new_deck,
                 const BdfDiffOptions& options) {
  return DiffBuilder(old_deck, new_deck, options).run();
}

}  // namespace vtm::io
