// SPDX-License-Identifier: AGPL-3.0-or-later
/// The OpenSCAD front end: evaluates a parametric .scad model (with -D overrides) into its
/// CSG tree by running OpenSCAD 2021.01 headless, or reads a .csg file directly.
///
/// What OpenSCAD 2021.01 does, and what we do about it (see README.md, "Toolchain notes": OpenSCAD):
///  - A syntax error exits 1 with "ERROR: Parser error: syntax error in file F, line N".
///    A runtime error (failed assert(), recursion) prints "ERROR: ..." but exits 0 and
///    writes an empty (or partial) tree: we treat every ERROR: line as a failure.
///  - -D NAME=VALUE is appended to the file as source text after its last line, so a bad
///    value is reported as a syntax error at a line past the end of the file (we say so),
///    and an unknown NAME is silently accepted (we reject it before running OpenSCAD).
///    An unquoted string value (-D label=x) reads x as a variable: a WARNING, value undef.
///  - A model with no top-level geometry exits 0 and writes a CSG file holding only "\n"
///    (or bare "group();" nodes for empty modules): we reject a tree without a primitive.
///  - A relative -o path is resolved against the input file's folder for .csg: we always
///    pass an absolute path inside a fresh temporary folder.
///  - Its messages name the model relative to the working directory, whatever path we pass.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vtm::io {

/// One -D NAME=VALUE. VALUE is an OpenSCAD expression, passed through unchanged:
/// a string needs its quotes (-D 'label="x"').
struct Override {
  std::string name;
  std::string value;
  friend bool operator==(const Override&, const Override&) = default;
};

/// Splits "NAME=VALUE" at the first '=' (blanks around both parts are dropped).
/// Throws vtm::InputError unless NAME is an identifier (letters, digits, '_', an optional
/// leading '$') and VALUE is not empty.
Override parse_override(std::string_view text);

struct ModelSource {
  std::filesystem::path path;         // as given
  std::string csg_text;               // the evaluated CSG tree
  std::string source_hash;            // 16 lowercase hex digits, see model_source_hash()
  std::vector<Override> overrides;    // as given
  std::vector<std::string> warnings;  // -D values outside their Customizer range or options,
                                      // then OpenSCAD's "WARNING:" and "DEPRECATED:" lines
};

struct LoadOptions {
  std::string openscad = "openscad";  // the program, looked up on PATH unless it has a '/'
};

/// Loads a model for meshing.
///  .scad: every override must name a top-level assignment of the file (see
///    read_parameters()) or one of OpenSCAD's $fn, $fa, $fs, $t; then runs
///    `openscad -o <tmp>/model.csg -D NAME=VALUE... <model>` without a shell, with stdin
///    from /dev/null and DISPLAY unset; <tmp> is a fresh folder under
///    std::filesystem::temp_directory_path(), removed on every path out.
///  .csg: read as is; overrides are an error.
/// Throws vtm::InputError naming the file when it is missing, a directory, has another
///   extension, has a .csg with overrides, has an override of a name it does not assign
///   (the message lists the names it does assign), a name given twice, a value of another
///   kind than the parameter's default (io::check_value: `-D t=abc` for a number), when OpenSCAD fails
///   ("<file>: OpenSCAD failed: <its ERROR: lines>") or when the tree holds no primitive.
/// Throws vtm::IoError when OpenSCAD cannot be run (not on PATH: the message says to run
///   scripts/setup), or the temporary folder cannot be made.
/// Post: source_hash == model_source_hash(file bytes, overrides).
ModelSource load_model(const std::filesystem::path& model, const std::vector<Override>& overrides,
                       const LoadOptions& options = {});

/// FNV-1a 64 of `file_bytes`, continued over each override sorted by name (stable, so equal
/// names keep their order) as name '=' value; 16 lowercase hex digits.
std::string model_source_hash(std::string_view file_bytes, const std::vector<Override>& overrides);

}  // namespace vtm::io
