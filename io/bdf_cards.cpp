// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/bdf_cards.h"

#include <array>
#include <charconv>
#include <cmath>
#include <map>

#include "io/bdf.h"
#include "io/bdf_fields.h"
#include "io/id_index.h"
#include "kernel/error.h"

namespace vtm::io::detail {
namespace {

using hexmesh::ElementType;

constexpr std::string_view kCollectorHeader = "$ Mesh collector PID ";
constexpr std::string_view kPropertyComment = "$ PID ";

// At most 6 characters for ids up to 36^6 - 1 = 2,176,782,335.
void append_base36(std::string& out, std::uint32_t v) {
  constexpr std::string_view digits = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZ";
  char buf[8];
  int n = 0;
  do {
    buf[n++] = digits[v % 36];
    v /= 36;
  } while (v != 0);
  while (n > 0) out.push_back(buf[--n]);
}

// Control characters would end the comment line or confuse editors.
void append_comment_text(std::string& out, std::string_view text) {
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    out.push_back(u < 0x20 || u == 0x7F ? ' ' : c);
  }
}

std::optional<std::uint32_t> leading_id(std::string_view s, std::size_t& used) {
  std::uint32_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr == s.data()) return std::nullopt;
  used = static_cast<std::size_t>(r.ptr - s.data());
  return v;
}

std::string_view without_newline(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  return line;
}

// Reals of a card that is small field only if all of them fit 8 characters.
struct RealFields {
  std::array<FieldText, 2> text;
  bool large = false;
};
RealFields real_fields(double a, double b) {
  RealFields r;
  const RealTexts ta = real_texts(a), tb = real_texts(b);
  r.large = !ta.small || !tb.small;
  r.text = r.large ? std::array{ta.large, tb.large} : std::array{*ta.small, *tb.small};
  return r;
}

[[noreturn]] void broken(std::string_view operation, const std::string& what) {
  throw ContractError(std::string(operation) + ": " + what);
}

std::string id_text(std::string_view kind, std::uint32_t id) {
  return std::string(kind) + " " + std::to_string(id);
}

bool is_bdf_id(std::uint32_t id) { return id >= 1 && id <= kMaxBdfId; }

// Callers whose `kind` costs a string test is_bdf_id first.
void require_id(std::string_view operation, std::string_view kind, std::uint32_t id) {
  if (!is_bdf_id(id))
    broken(operation, id_text(kind, id) + ": id outside 1..99999999 (8-character field)");
}

}  // namespace

void require_writable(const hexmesh::Mesh& mesh, std::string_view operation, bool nodes_in_mesh) {
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const hexmesh::Node& n = mesh.nodes[i];
    require_id(operation, "node", n.id);
    if (i > 0 && n.id <= mesh.nodes[i - 1].id)
      broken(operation, id_text("node", n.id) + ": nodes not strictly ascending by id");
    if (!std::isfinite(n.point.x) || !std::isfinite(n.point.y) || !std::isfinite(n.point.z))
      broken(operation, id_text("node", n.id) + ": coordinate not finite");
  }
  const IdIndex nodes = index_of(mesh.nodes);
  std::uint32_t previous = 0;
  for (const hexmesh::Element& e : mesh.elements) {
    require_id(operation, "element", e.id);
    if (!is_bdf_id(e.property)) require_id(operation, id_text("element", e.id) + " property", e.property);
    if (e.id <= previous)
      broken(operation, id_text("element", e.id) + ": elements not strictly ascending by id");
    previous = e.id;
    for (int i = 0; i < hexmesh::node_count(e.type); ++i) {
      if (!is_bdf_id(e.nodes[i])) require_id(operation, id_text("element", e.id) + " node", e.nodes[i]);
      if (nodes_in_mesh && !nodes.contains(e.nodes[i]))
        broken(operation, id_text("element", e.id) + " uses node " +
                              std::to_string(e.nodes[i]) + ", which the mesh lacks");
    }
  }
}

void require_properties(const hexmesh::Mesh& mesh, const std::vector<BdfProperty>& properties,
                        std::string_view operation, bool all_listed) {
  std::map<std::uint32_t, bool> shell;  // PID -> PSHELL?
  for (const BdfProperty& p : properties) {
    require_id(operation, "property", p.id);
    if (p.kind != "PSOLID" && p.kind != "PSHELL")
      broken(operation, id_text("property", p.id) + ": kind '" + p.kind + "' is not PSOLID or PSHELL");
    if (!shell.emplace(p.id, p.kind == "PSHELL").second)
      broken(operation, id_text("property", p.id) + " listed twice");
  }
  for (const hexmesh::Element& e : mesh.elements) {
    const auto it = shell.find(e.property);
    if (it == shell.end()) {
      if (all_listed)
        broken(operation, id_text("element", e.id) + ": no property " + std::to_string(e.property));
      continue;
    }
    if (it->second != is_shell(e.type))
      broken(operation, id_text("element", e.id) + " (" + std::string(card_name(e.type)) +
                            ") is in property " + std::to_string(e.property) + ", a " +
                            (it->second ? "PSHELL" : "PSOLID"));
  }
}


std::optional<ElementType> element_type_of(std::string_view card) {
  if (card == "CHEXA") return ElementType::Hex8;
  if (card == "CPENTA") return ElementType::Wedge6;
  if (card == "CPYRAM" || card == "CPYRA") return ElementType::Pyramid5;
  if (card == "CTETRA") return ElementType::Tet4;
  if (card == "CQUAD4") return ElementType::Quad4;
  if (card == "CTRIA3") return ElementType::Tri3;
  return std::nullopt;
}

bool is_shell(ElementType type) { return type == ElementType::Quad4 || type == ElementType::Tri3; }

void CardWriter::begin(std::string_view name, bool large, std::uint32_t marker_key) {
  VTM_REQUIRE(name.size() <= 7, "CardWriter: card name too long");
  VTM_REQUIRE(marker_key >= 1 && marker_key <= kMaxBdfId, "CardWriter: marker key out of range");
  line_start_ = out_.size();
  out_.append(name);
  if (large) out_.push_back('*');
  out_.append(8 - (out_.size() - line_start_), ' ');
  fields_in_line_ = 0;
  continuations_ = 0;
  large_ = large;
  key_ = marker_key;
}

void CardWriter::continuation() {
  const std::size_t marker_start = out_.size();
  out_.push_back(large_ ? '*' : '+');
  append_base36(out_, key_);
  if (continuations_ > 0) append_base36(out_, static_cast<std::uint32_t>(continuations_ + 1));
  const std::string marker = out_.substr(marker_start);
  VTM_REQUIRE(marker.size() <= 8, "CardWriter: too many continuations");
  out_.push_back('\n');
  line_start_ = out_.size();
  out_.append(marker);
  out_.append(8 - marker.size(), ' ');
  fields_in_line_ = 0;
  ++continuations_;
}

void CardWriter::field(std::string_view text) {
  const std::size_t width = large_ ? 16 : 8;
  VTM_REQUIRE(text.size() <= width, "CardWriter: field text wider than the field");
  if (fields_in_line_ == (large_ ? 4 : 8)) continuation();
  out_.append(width - text.size(), ' ');
  out_.append(text);
  ++fields_in_line_;
}

void CardWriter::integer(std::uint64_t value) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  field({buf, static_cast<std::size_t>(r.ptr - buf)});
}

void CardWriter::end() {
  while (out_.size() > line_start_ && out_.back() == ' ') out_.pop_back();
  out_.push_back('\n');
}

}  // namespace vtm::io::detail

namespace vtm::io {

kernel::Vec3 as_written(kernel::Vec3 p) {
  const std::array<detail::WrittenReal, 3> w{detail::written_real(p.x), detail::written_real(p.y),
                                              detail::written_real(p.z)};
  if (w[0].small && w[1].small && w[2].small) return p;  // exact in 8 characters
  // A large-field card: every coordinate in its 16-character text (write_grid below).
  return {w[0].large, w[1].large, w[2].large};
}

}  // namespace vtm::io

namespace vtm::io::detail {

void write_grid(std::string& out, const hexmesh::Node& node) {
  CardWriter card(out);
  const kernel::Vec3& p = node.point;
  const std::array<RealTexts, 3> t{real_texts(p.x), real_texts(p.y), real_texts(p.z)};
  const bool large = !t[0].small || !t[1].small || !t[2].small;
  card.begin("GRID", large, node.id);
  card.integer(node.id);
  card.blank();  // CP: basic coordinate system
  for (const RealTexts& c : t) card.field(large ? c.large.view() : c.small->view());
  card.end();
}

void write_element(std::string& out, const hexmesh::Element& element) {
  CardWriter card(out);
  card.begin(card_name(element.type), false, element.id);
  card.integer(element.id);
  card.integer(element.property);
  for (int i = 0; i < hexmesh::node_count(element.type); ++i) card.integer(element.nodes[i]);
  card.end();
}

void write_property(std::string& out, const BdfProperty& property, std::uint32_t material,
                    double thickness) {
  if (!property.comment.empty()) {
    out.append(kPropertyComment);
    out.append(std::to_string(property.id));
    out.append(": ");
    append_comment_text(out, property.comment);
    out.push_back('\n');
  }
  CardWriter card(out);
  const bool shell = property.kind == "PSHELL";
  const auto t = exact_real_text(thickness, 8);
  const bool large = shell && !t;
  card.begin(property.kind, large, property.id);
  card.integer(property.id);
  card.integer(material);
  if (shell) card.field(large ? real_text_16(thickness).view() : t->view());
  card.end();
}

void write_material(std::string& out, const BdfMaterial& material) {
  const RealFields r = real_fields(material.young, material.poisson);
  CardWriter card(out);
  card.begin("MAT1", r.large, material.id);
  card.integer(material.id);
  card.field(r.text[0].view());
  card.blank();  // G: derived from E and NU
  card.field(r.text[1].view());
  card.end();
}

void write_comment(std::string& out, std::string_view text) {
  out.append("$ ");
  append_comment_text(out, text);
  out.push_back('\n');
}

void write_collector_header(std::string& out, std::uint32_t pid, std::string_view comment) {
  out.append(kCollectorHeader);
  out.append(std::to_string(pid));
  if (!comment.empty()) {
    out.append(": ");
    append_comment_text(out, comment);
  }
  out.push_back('\n');
}

std::optional<std::uint32_t> collector_header_pid(std::string_view line) {
  if (!line.starts_with(kCollectorHeader)) return std::nullopt;
  std::size_t used = 0;
  const std::string_view rest = without_newline(line.substr(kCollectorHeader.size()));
  const auto pid = leading_id(rest, used);
  if (!pid || (used != rest.size() && rest[used] != ':')) return std::nullopt;
  return pid;
}

std::optional<std::pair<std::uint32_t, std::string>> property_comment(std::string_view line) {
  if (!line.starts_with(kPropertyComment)) return std::nullopt;
  std::size_t used = 0;
  const std::string_view rest = without_newline(line.substr(kPropertyComment.size()));
  const auto pid = leading_id(rest, used);
  if (!pid || rest.substr(used, 2) != ": ") return std::nullopt;
  return std::pair{*pid, std::string(rest.substr(used + 2))};
}

}  // namespace vtm::io::detail
