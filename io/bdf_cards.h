// SPDX-License-Identifier: AGPL-3.0-or-later
/// The card vocabulary of io/bdf.h and the fixed-field card writer shared by write_bdf and
/// splice_bdf. Internal to io/. Layout of each card: see io/bdf.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hexmesh/mesh.h"
#include "io/bdf.h"

namespace vtm::io::detail {

/// Largest id of an 8-character field.
inline constexpr std::uint32_t kMaxBdfId = 99'999'999;

using hexmesh::card_name;  // CHEXA, CPENTA, CPYRAM, CTETRA, CQUAD4, CTRIA3 (hexmesh/mesh.h)
/// The element type of a card name (upper case, CPYRA included), or nullopt.
std::optional<hexmesh::ElementType> element_type_of(std::string_view card);
/// Quad4 and Tri3 (PSHELL collectors).
bool is_shell(hexmesh::ElementType type);

/// Appends fixed-field cards to a string: small field (8 fields of 8 characters per line)
/// or large field (4 fields of 16). A field beyond the last of a line starts a continuation
/// line. Markers: '+' or '*' and the card's key in base 36 (plus the continuation's number
/// from the second on), at most 8 characters. Numbers are right-justified; trailing blanks
/// are cut.
class CardWriter {
 public:
  explicit CardWriter(std::string& out) : out_(out) {}
  /// Pre: name.size() <= 7; 1 <= marker_key <= kMaxBdfId.
  void begin(std::string_view name, bool large, std::uint32_t marker_key);
  /// Pre: text.size() <= the field width.
  void field(std::string_view text);
  void integer(std::uint64_t value);
  void blank() { field({}); }
  void end();

 private:
  void continuation();

  std::string& out_;
  std::size_t line_start_ = 0;
  int fields_in_line_ = 0;
  int continuations_ = 0;
  bool large_ = false;
  std::uint32_t key_ = 0;
};

/// GRID (small field when the coordinates fit) or GRID*.
void write_grid(std::string& out, const hexmesh::Node& node);
/// CHEXA, CPENTA, CPYRAM, CTETRA, CQUAD4 or CTRIA3, small field.
void write_element(std::string& out, const hexmesh::Element& element);
/// The "$ PID" comment line (if any) and the PSOLID (PID MID) or PSHELL (PID MID T) card.
void write_property(std::string& out, const BdfProperty& property, std::uint32_t material,
                    double thickness);
/// MAT1 MID E (blank) NU; large field if E or NU needs more than 8 characters.
void write_material(std::string& out, const BdfMaterial& material);
/// "$ <text>\n", control characters in `text` replaced by blanks.
void write_comment(std::string& out, std::string_view text);
/// "$ Mesh collector PID <pid>[: <comment>]\n".
void write_collector_header(std::string& out, std::uint32_t pid, std::string_view comment);

/// Checks the preconditions that write_bdf and splice_bdf share (ContractError
/// "<operation>: ..." naming the entity): ids in 1..kMaxBdfId, nodes and elements strictly
/// ascending by id, finite coordinates, and, if `nodes_in_mesh`, every element node a node
/// of the mesh.
void require_writable(const hexmesh::Mesh& mesh, std::string_view operation, bool nodes_in_mesh);

/// Checks `properties` (unique ids in range, kind PSOLID or PSHELL) and, for each element
/// whose PID has a property here, that the kind fits its type (PSHELL for Quad4/Tri3).
/// If `all_listed`, every element's PID must have one.
void require_properties(const hexmesh::Mesh& mesh, const std::vector<BdfProperty>& properties,
                        std::string_view operation, bool all_listed);

/// The PID of a "$ Mesh collector PID <pid>..." line (with or without its newline).
std::optional<std::uint32_t> collector_header_pid(std::string_view line);
/// PID and comment of a "$ PID <pid>: <comment>" line.
std::optional<std::pair<std::uint32_t, std::string>> property_comment(std::string_view line);

}  // namespace vtm::io::detail
