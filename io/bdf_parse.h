// SPDX-License-Identifier: AGPL-3.0-or-later
/// Values from scanned cards (io/bdf_scanner.h), shared by read_bdf and splice_bdf.
/// Internal to io/. Field meanings follow the Nastran Quick Reference Guide:
///   GRID   ID CP X1 X2 X3 CD PS SEID       (blank X = 0.0; only CP = 0 or blank)
///   Cxxxx  EID PID G1 G2 ...                (blank PID = EID; solids: corner nodes only)
///   PSOLID PID MID ...   PSHELL PID MID1 T ...   MAT1 MID E G NU ...
#pragma once

#include <filesystem>
#include <string>

#include "hexmesh/mesh.h"
#include "io/bdf.h"
#include "io/bdf_scanner.h"

namespace vtm::io::detail {

class CardParser {
 public:
  /// `lenient` (read_bdf_lenient): a GRID's CP is not checked (coordinates are read as in the
  /// basic system) and a higher-order solid gives its corner nodes; the caller notes both.
  CardParser(std::string operation, std::filesystem::path file, bool lenient = false)
      : operation_(std::move(operation)), file_(std::move(file)), lenient_(lenient) {}

  /// Throws InputError "<operation>: '<file>' line <line>: <what>". The card methods name
  /// the line of the field at fault.
  [[noreturn]] void fail(std::size_t line, const std::string& what) const;
  /// Fails if the scanner found the card unreadable.
  void require_readable(const BdfItem& card) const;

  hexmesh::Node grid(const BdfItem& card) const;
  hexmesh::Element element(const BdfItem& card, hexmesh::ElementType type) const;
  BdfProperty property(const BdfItem& card) const;  // without its comment
  BdfMaterial material(const BdfItem& card) const;

 private:
  std::uint32_t id_field(const BdfItem& c, std::size_t i, const std::string& what) const;
  double real_field(const BdfItem& c, std::size_t i, const std::string& what) const;
  std::string label(const BdfItem& c) const;
  std::size_t line_of(const BdfItem& c, std::size_t field) const;

  std::string operation_;
  std::filesystem::path file_;
  bool lenient_ = false;
};

}  // namespace vtm::io::detail
