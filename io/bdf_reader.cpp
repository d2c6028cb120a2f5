// SPDX-License-Identifier: AGPL-3.0-or-later
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "io/bdf.h"
#include "io/bdf_cards.h"
#include "io/bdf_parse.h"
#include "io/bdf_fields.h"
#include "io/bdf_scanner.h"
#include "io/id_index.h"
#include "kernel/error.h"

namespace vtm::io {
namespace {

using detail::BdfItem;
using hexmesh::Element;
using hexmesh::Node;

// Items with the line each was defined on.
template <class T>
struct Defined {
  std::vector<T> items;
  std::vector<std::size_t> lines;
  void add(T item, std::size_t line) {
    items.push_back(std::move(item));
    lines.push_back(line);
  }
  // Stable, so that of two definitions of an id the first stays first.
  void sort_by_id() {
    const auto less = [](const T& a, const T& b) { return a.id < b.id; };
    if (std::is_sorted(items.begin(), items.end(), less)) return;
    std::vector<std::size_t> order(items.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return items[a].id < items[b].id; });
    Defined sorted;
    for (std::size_t i : order) sorted.add(std::move(items[i]), lines[i]);
    *this = std::move(sorted);
  }
};

std::string what_of(const Node&) { return "GRID"; }
std::string what_of(const Element& e) { return std::string(detail::card_name(e.type)) + " id"; }
std::string what_of(const BdfProperty& p) { return p.kind + " id"; }
std::string what_of(const BdfMaterial&) { return "MAT1"; }

class DeckReader {
 public:
  DeckReader(const std::filesystem::path& file, bool lenient)
      : file_(file), parser_("read_bdf", file, lenient), lenient_(lenient) {}
  BdfDeck read();
  std::vector<BdfIssue> errors, notes;  // lenient mode only

 private:
  void card(const BdfItem& c);
  void lenient_card(const BdfItem& c);
  BdfIssue issue_of(const BdfItem& c, const std::string& message) const;
  template <class T>
  void sort_unique(Defined<T>& d) const;
  void check_references() const;

  std::filesystem::path file_;
  detail::CardParser parser_;
  Defined<Node> nodes_;
  Defined<Element> elements_;
  Defined<BdfProperty> properties_;
  Defined<BdfMaterial> materials_;
  std::map<std::string, std::size_t> skipped_;
  std::map<std::uint32_t, std::string> comments_;
  bool lenient_ = false;
};

// The card's name and id, the line and the cause of a CardParser message
// "read_bdf: '<file>' line <n>: <cause>" (the card's own line for other messages).
BdfIssue DeckReader::issue_of(const BdfItem& c, const std::string& message) const {
  BdfIssue issue{c.line, c.name, 0, message};
  if (!c.fields.empty())
    if (const auto id = detail::parse_int(detail::trim(c.fields[0])); id && *id > 0 && *id <= 0xFFFFFFFFll)
      issue.id = static_cast<std::uint32_t>(*id);
  const std::string prefix = fmt::format("read_bdf: '{}' line ", file_.string());
  if (message.rfind(prefix, 0) == 0) {
    const std::size_t colon = message.find(": ", prefix.size());
    if (colon != std::string::npos) {
      issue.line = std::stoul(message.substr(prefix.size(), colon - prefix.size()));
      issue.cause = message.substr(colon + 2);
    }
  }
  return issue;
}

bool has_nonblank_from(const BdfItem& c, std::size_t first) {
  for (std::size_t i = first; i < c.fields.size(); ++i)
    if (!detail::trim(c.fields[i]).empty()) return true;
  return false;
}

void DeckReader::lenient_card(const BdfItem& c) {
  if (c.name == "INCLUDE") {
    errors.push_back({c.line, c.name, 0, "INCLUDE: the included file is not read"});
    return;
  }
  try {
    card(c);
  } catch (const InputError& e) {
    errors.push_back(issue_of(c, e.what()));
    return;
  }
  if (c.name == "GRID" && c.fields.size() > 1) {
    const std::string_view cp = detail::trim(c.fields[1]);
    if (!cp.empty() && detail::parse_int(cp) != 0)
      notes.push_back(issue_of(c, fmt::format("CP '{}' is not applied: coordinates read as basic", cp)));
  }
  if (const auto type = detail::element_type_of(c.name); type && !detail::is_shell(*type))
    if (has_nonblank_from(c, 2 + static_cast<std::size_t>(hexmesh::node_count(*type))))
      notes.push_back(issue_of(c, "higher-order element: only its corner nodes are used"));
}

void DeckReader::card(const BdfItem& c) {
  parser_.require_readable(c);
  if (c.name == "GRID") return nodes_.add(parser_.grid(c), c.line);
  if (const auto type = detail::element_type_of(c.name))
    return elements_.add(parser_.element(c, *type), c.line);
  if (c.name == "PSOLID" || c.name == "PSHELL") return properties_.add(parser_.property(c), c.line);
  if (c.name == "MAT1") return materials_.add(parser_.material(c), c.line);
  ++skipped_[c.name];
}

template <class T>
void DeckReader::sort_unique(Defined<T>& d) const {
  d.sort_by_id();
  if (lenient_) return;  // vtmesh check reports duplicates itself
  for (std::size_t i = 1; i < d.items.size(); ++i)
    if (d.items[i].id == d.items[i - 1].id)
      parser_.fail(d.lines[i], fmt::format("{} {} is defined again (first on line {})",
                                           what_of(d.items[i]), d.items[i].id, d.lines[i - 1]));
}

void DeckReader::check_references() const {
  const detail::IdIndex grids = detail::index_of(nodes_.items);
  for (std::size_t i = 0; i < elements_.items.size(); ++i) {
    const Element& e = elements_.items[i];
    for (int k = 0; k < hexmesh::node_count(e.type); ++k)
      if (!grids.contains(e.nodes[k]))
        parser_.fail(elements_.lines[i],
                     fmt::format("{} {}: G{} is GRID {}, which the deck lacks",
                                 detail::card_name(e.type), e.id, k + 1, e.nodes[k]));
  }
}

BdfDeck DeckReader::read() {
  detail::BdfScanner scanner(file_, "read_bdf");
  bool bulk_ended = false;
  while (const BdfItem* item = scanner.next()) {
    switch (item->kind) {
      case BdfItem::Kind::Card:
        if (lenient_)
          lenient_card(*item);
        else
          card(*item);
        break;
      case BdfItem::Kind::Orphan:
        if (lenient_) {
          errors.push_back({item->line, "", 0, "continuation line without a card above it"});
          break;
        }
        parser_.fail(item->line, "continuation line without a card above it");
      case BdfItem::Kind::Text:
        if (auto pc = detail::property_comment(item->raw); pc && !bulk_ended)
          comments_[pc->first] = pc->second;
        break;
      case BdfItem::Kind::EndData: bulk_ended = true; break;
      case BdfItem::Kind::BeginBulk: break;
    }
  }
  sort_unique(nodes_);
  sort_unique(elements_);
  sort_unique(properties_);
  sort_unique(materials_);
  if (!lenient_) check_references();
  BdfDeck deck;
  deck.mesh.nodes = std::move(nodes_.items);
  deck.mesh.elements = std::move(elements_.items);
  deck.properties = std::move(properties_.items);
  deck.materials = std::move(materials_.items);
  deck.skipped_cards = std::move(skipped_);
  for (BdfProperty& p : deck.properties)
    if (const auto it = comments_.find(p.id); it != comments_.end()) p.comment = it->second;
  return deck;
}

}  // namespace

BdfDeck read_bdf(const std::filesystem::path& file) { return DeckReader(file, false).read(); }

BdfLenientDeck read_bdf_lenient(const std::filesystem::path& file) {
  DeckReader reader(file, true);
  BdfLenientDeck out;
  out.deck = reader.read();
  out.errors = std::move(reader.errors);
  out.notes = std::move(reader.notes);
  return out;
}

}  // namespace vtm::io
