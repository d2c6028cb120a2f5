// SPDX-License-Identifier: AGPL-3.0-or-later
/// The parameters of an OpenSCAD model: its top-level assignments with the Customizer
/// annotations OpenSCAD 2021.01 understands.
///
///   /* [Leg sizes] */            <- group marker: a block comment "[Name]" at brace depth 0
///   // Length of the base leg    <- description: a line comment alone on the line above
///   leg1 = 100; // [50:1:200]    <- range (min:step:max or min:max); "[a, b]" / "[10:S, 20:L]"
///                                   are options (values kept, labels dropped)
///
/// Only brace depth 0 counts: bodies of module and function definitions are skipped, and
/// `function f(x) = x*2;` is a definition, not an assignment. `include <...>` and `use <...>`
/// are ignored (their files are not read). Comments and string literals (with backslash
/// escapes) never start or end anything.
///
/// Limitations: the scanner is lenient. It never rejects a file for bad syntax (OpenSCAD
/// reports that, with a better message); on such files the list is a best effort. A name
/// assigned twice appears once, at its first position, with the last assignment's value,
/// line and annotations (OpenSCAD evaluates the last one and warns about the overwrite).
/// Source: OpenSCAD User Manual, "Customizer" (2021.01). A bare number "[50]" is a slider
/// 0..50, as there; deviation: any other single item is read as a one-entry option list.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vtm::io {

/// A Customizer slider. step 0: a slider without a step.
struct Range {
  double min = 0, step = 0, max = 0;
  friend bool operator==(const Range&, const Range&) = default;
};

struct ModelParameter {
  std::string name;
  std::string default_value;         // the expression as written, comments removed, and
                                     // line breaks inside it folded to one space
  std::optional<Range> range;        // from `// [2:0.5:10]` or `// [2:10]`
  std::vector<std::string> options;  // from `// [a, b, c]` or `// [10:Small, 20:Large]`
  std::string kind;                  // "number", "bool", "string", "vector" or "expression"
  std::string group;                 // from /* [Group name] */; "" before any group marker
  std::string description;           // a `// text` comment alone on the line above
  int line = 0;                      // 1-based line of the name
  friend bool operator==(const ModelParameter&, const ModelParameter&) = default;
};

/// Top-level assignments of OpenSCAD source text, in order of first appearance.
/// Post: names are unique; the [Hidden] group is included, with group "Hidden".
/// Complexity: linear in the text length.
std::vector<ModelParameter> parse_parameters(std::string_view scad_source);

/// The kind of an OpenSCAD expression as parse_parameters() gives it for a default:
/// "number" (a literal, optionally signed), "bool", "string", "vector" or "expression".
std::string value_kind(std::string_view expression);

/// Whether a -D value fits parameter `p`: its kind must be p.kind (a number for a number,
/// true/false for a bool, a quoted string for a string, a vector for a vector), unless
/// p.kind is "expression" (any value). A fitting value outside p.range, or not among
/// p.options, is allowed with a warning that names the range or the options.
struct ValueCheck {
  std::string error;    // "" if the value fits; else why, naming p.name and the kind expected
  std::string warning;  // "" or the range / options note
};
ValueCheck check_value(const ModelParameter& p, std::string_view value);

/// parse_parameters() of a .scad file.
/// Throws vtm::InputError naming the file if it is missing, a directory or unreadable.
std::vector<ModelParameter> read_parameters(const std::filesystem::path& scad);

}  // namespace vtm::io
