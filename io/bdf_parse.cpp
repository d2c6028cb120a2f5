// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/bdf_parse.h"

#include <fmt/format.h>

#include "io/bdf_cards.h"
#include "io/bdf_fields.h"
#include "kernel/error.h"

namespace vtm::io::detail {
namespace {

std::string_view field(const BdfItem& c, std::size_t i) {
  return i < c.fields.size() ? c.fields[i] : std::string_view{};
}

bool is_blank_field(const BdfItem& c, std::size_t i) { return trim(field(c, i)).empty(); }

}  // namespace

void CardParser::fail(std::size_t line, const std::string& what) const {
  throw InputError(fmt::format("{}: '{}' line {}: {}", operation_, file_.string(), line, what));
}

void CardParser::require_readable(const BdfItem& c) const {
  if (!c.problem.empty()) fail(c.problem_line, fmt::format("{}: {}", label(c), c.problem));
}

std::size_t CardParser::line_of(const BdfItem& c, std::size_t i) const {
  if (i < c.field_lines.size()) return c.field_lines[i];
  return c.field_lines.empty() ? c.line : c.field_lines.back();  // a field the card lacks
}

std::string CardParser::label(const BdfItem& c) const {
  const auto id = parse_int(field(c, 0));
  return id ? fmt::format("{} {}", c.name, *id) : c.name;
}

std::uint32_t CardParser::id_field(const BdfItem& c, std::size_t i, const std::string& what) const {
  const std::string_view text = trim(field(c, i));
  if (text.empty()) fail(line_of(c, i), fmt::format("{}: {} is blank", label(c), what));
  const auto v = parse_int(text);
  if (!v) fail(line_of(c, i), fmt::format("{}: {} '{}' is not an integer", label(c), what, text));
  if (*v < 1 || *v > 0xFFFFFFFFll)
    fail(line_of(c, i), fmt::format("{}: {} {} is outside 1..4294967295", label(c), what, *v));
  return static_cast<std::uint32_t>(*v);
}

double CardParser::real_field(const BdfItem& c, std::size_t i, const std::string& what) const {
  const std::string_view text = trim(field(c, i));
  if (text.empty()) return 0.0;  // Nastran's default for every real read here
  const auto v = parse_real(text);
  if (!v) fail(line_of(c, i), fmt::format("{}: {} '{}' is not a real", label(c), what, text));
  return *v;
}

hexmesh::Node CardParser::grid(const BdfItem& c) const {
  hexmesh::Node n;
  n.id = id_field(c, 0, "ID");
  const std::string_view cp = trim(field(c, 1));
  if (!lenient_ && !cp.empty() && parse_int(cp) != 0)
    fail(line_of(c, 1),
         fmt::format("{}: CP '{}': only the basic system (0) is supported", label(c), cp));
  n.point = {real_field(c, 2, "X1"), real_field(c, 3, "X2"), real_field(c, 4, "X3")};
  return n;
}

hexmesh::Element CardParser::element(const BdfItem& c, hexmesh::ElementType type) const {
  hexmesh::Element e;
  e.type = type;
  e.id = id_field(c, 0, "EID");
  e.property = is_blank_field(c, 1) ? e.id : id_field(c, 1, "PID");
  const int n = hexmesh::node_count(type);
  for (int i = 0; i < n; ++i) e.nodes[i] = id_field(c, 2 + i, fmt::format("G{}", i + 1));
  if (!is_shell(type) && !lenient_)  // shells carry THETA, ZOFFS, T1..T4 after their nodes
    for (std::size_t i = 2 + n; i < c.fields.size(); ++i)
      if (!is_blank_field(c, i))
        fail(line_of(c, i), fmt::format("{}: G{} is given, but only the {}-node {} is supported",
                                        label(c), i - 1, n, c.name));
  return e;
}

BdfProperty CardParser::property(const BdfItem& c) const {
  BdfProperty p;
  p.id = id_field(c, 0, "PID");
  p.kind = c.name;
  return p;
}

BdfMaterial CardParser::material(const BdfItem& c) const {
  BdfMaterial m;
  m.id = id_field(c, 0, "MID");
  m.young = real_field(c, 1, "E");
  m.poisson = real_field(c, 3, "NU");
  return m;
}

}  // namespace vtm::io::detail
