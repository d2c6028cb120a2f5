// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/openscad.h"
#include "io/file_hash.h"

#include <stdlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <system_error>

#include "io/read_input_file.h"
#include "io/run_program.h"
#include "io/scad_params.h"
#include "kernel/error.h"

namespace vtm::io {
namespace {

// Special variables OpenSCAD always defines; -D may set them without the model assigning them.
constexpr std::array<std::string_view, 4> kSpecialVariables = {"$fn", "$fa", "$fs", "$t"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_identifier(std::string_view s) {
  if (!s.empty() && s.front() == '$') s.remove_prefix(1);
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s.front()))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// A fresh folder under temp_directory_path(), removed with everything in it on scope exit.
class TempFolder {
 public:
  TempFolder() {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    if (ec) throw IoError("load_model: no temporary directory: " + ec.message());
    std::string tmpl = (base / "vtm-openscad-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) {
      throw IoError("load_model: cannot create a temporary folder in " + base.string());
    }
    path_ = tmpl;
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    lines.push_back(trim(text.substr(0, nl)));
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return lines;
}

int line_count(std::string_view text) {
  const auto n = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  return text.empty() || text.back() == '\n' ? n : n + 1;
}

std::string join(const std::vector<std::string>& items, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? std::string(sep) : "") + items[i];
  return out;
}

// "…, line N" in an OpenSCAD message, or 0.
int reported_line(std::string_view message) {
  const std::size_t at = message.rfind(", line ");
  if (at == std::string_view::npos) return 0;
  int n = 0;
  for (std::size_t i = at + 7;
       i < message.size() && std::isdigit(static_cast<unsigned char>(message[i])); ++i) {
    n = n * 10 + (message[i] - '0');
  }
  return n;
}

/// Throws InputError for an override of an unknown name, a name given twice or a value of
/// the wrong kind; returns the warnings (values outside the Customizer range or options).
std::vector<std::string> check_overrides(const std::string& file, std::string_view source,
                                         const std::vector<Override>& overrides) {
  std::vector<std::string> warnings;
  if (overrides.empty()) return warnings;
  const std::vector<ModelParameter> params = parse_parameters(source);
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    const Override& o = overrides[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (overrides[j].name == o.name)
        throw InputError(file + ": -D " + o.name + " is given twice");
    }
    const auto param = std::find_if(params.begin(), params.end(),
                                    [&](const ModelParameter& p) { return p.name == o.name; });
    const bool special = std::find(kSpecialVariables.begin(), kSpecialVariables.end(), o.name) !=
                         kSpecialVariables.end();
    if (param != params.end()) {
      const ValueCheck c = check_value(*param, o.value);
      if (!c.error.empty()) throw InputError(file + ": " + c.error);
      if (!c.warning.empty()) warnings.push_back(c.warning);
      continue;
    }
    if (special) continue;
    std::vector<std::string> names;
    for (const ModelParameter& p : params) names.push_back(p.name);
    throw InputError(file + ": -D " + o.name + "=" + o.value +
                     ": the model has no top-level assignment to '" + o.name + "'; " +
                     (names.empty() ? "it assigns none" : "it assigns: " + join(names, ", ")));
  }
  return warnings;
}

// The InputError message for a failed run, or "" if OpenSCAD succeeded.
std::string failure_message(const std::string& file, std::string_view source, bool has_overrides,
                            const ProgramResult& run) {
  std::vector<std::string> errors;
  int past_end_line = 0;
  for (std::string_view line : split_lines(run.output)) {
    if (line.substr(0, 6) != "ERROR:") continue;
    errors.emplace_back(trim(line.substr(6)));
    const int n = reported_line(line);
    if (has_overrides && n > line_count(source)) past_end_line = n;
  }
  if (errors.empty() && run.exit_code == 0) return "";
  std::string msg = file + ": OpenSCAD failed: ";
  if (!errors.empty()) {
    msg += join(errors, "; ");
  } else {
    std::vector<std::string> lines;
    for (std::string_view line : split_lines(run.output)) {
      if (!line.empty()) lines.emplace_back(line);
    }
    msg += lines.empty() ? std::string("no message") : join(lines, "; ");
  }
  if (run.signal != 0) msg += " (killed by signal " + std::to_string(run.signal) + ")";
  if (run.signal == 0 && run.exit_code != 0 && errors.empty()) {
    msg += " (exit code " + std::to_string(run.exit_code) + ")";
  }
  if (past_end_line > 0) {
    msg +=
        " (line " + std::to_string(past_end_line) +
        " is past the end of the file, where OpenSCAD puts the -D overrides: check their values)";
  }
  return msg;
}

// Whether a CSG tree holds a primitive: an empty top level gives "" (2021.01), and empty
// modules or transforms give bare "group();" or "multmatrix(...);" nodes.
bool has_geometry(std::string_view csg) {
  constexpr std::array<std::string_view, 10> kPrimitives = {
      "cube",   "cylinder", "sphere", "polyhedron", "square",
      "circle", "polygon",  "import", "surface",    "text"};
  for (std::size_t i = 0; i < csg.size();) {
    if (!std::isalpha(static_cast<unsigned char>(csg[i]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < csg.size() && (std::isalnum(static_cast<unsigned char>(csg[j])) || csg[j] == '_'))
      ++j;
    const std::string_view word = csg.substr(i, j - i);
    while (j < csg.size() && csg[j] == ' ') ++j;
    const bool call = j < csg.size() && csg[j] == '(';
    if (call && std::find(kPrimitives.begin(), kPrimitives.end(), word) != kPrimitives.end())
      return true;
    i = j;
  }
  return false;
}

std::vector<std::string> warnings_of(std::string_view output) {
  std::vector<std::string> warnings;
  for (std::string_view line : split_lines(output)) {
    if (line.substr(0, 8) == "WARNING:" || line.substr(0, 11) == "DEPRECATED:") {
      warnings.emplace_back(line);
    }
  }
  return warnings;
}

ModelSource evaluate_scad(const std::filesystem::path& model, const std::string& source,
                          const std::vector<Override>& overrides, const LoadOptions& options) {
  const std::string file = model.string();
  std::vector<std::string> value_warnings = check_overrides(file, source, overrides);
  const TempFolder tmp;
  const std::filesystem::path out = tmp.path() / "model.csg";
  std::vector<std::string> argv = {options.openscad, "-o", out.string()};
  for (const Override& o : overrides) {
    argv.push_back("-D");
    argv.push_back(o.name + "=" + o.value);
  }
  // A relative path starting with '-' would be read as an option.
  argv.push_back(model.is_relative() && file.starts_with("-") ? "./" + file : file);

  ProgramResult run;
  try {
    run = run_program(argv, RunOptions{.unset_env = {"DISPLAY"}});
  } catch (const IoError& e) {
    throw IoError(std::string(e.what()) + " (run scripts/setup to install OpenSCAD)");
  }
  if (std::string msg = failure_message(file, source, !overrides.empty(), run); !msg.empty()) {
    throw InputError(msg);
  }
  if (!std::filesystem::exists(out)) {
    throw IoError(file + ": OpenSCAD reported success but wrote no " + out.string());
  }
  ModelSource result;
  result.csg_text = read_input_file(out);
  result.warnings = std::move(value_warnings);
  for (std::string& w : warnings_of(run.output)) result.warnings.push_back(std::move(w));
  return result;
}

}  // namespace

Override parse_override(std::string_view text) {
  const std::size_t eq = text.find('=');
  const std::string_view name = trim(text.substr(0, eq));
  const std::string_view value = eq == std::string_view::npos ? "" : trim(text.substr(eq + 1));
  if (eq == std::string_view::npos || !is_identifier(name) || value.empty() ||
      value.front() == '=') {
    throw InputError("-D '" + std::string(text) +
                     "': expected NAME=VALUE with an OpenSCAD identifier and a value");
  }
  return Override{std::string(name), std::string(value)};
}

std::string model_source_hash(std::string_view file_bytes, const std::vector<Override>& overrides) {
  Fnv1a64 h;
  h.feed(file_bytes);
  std::vector<Override> sorted = overrides;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Override& a, const Override& b) { return a.name < b.name; });
  for (const Override& o : sorted) {
    h.feed(o.name);
    h.feed("=");
    h.feed(o.value);
  }
  return h.hex();
}

ModelSource load_model(const std::filesystem::path& model, const std::vector<Override>& overrides,
                       const LoadOptions& options) {
  const std::string file = model.string();
  std::string ext = model.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::string source = read_input_file(model);  // missing file or directory: InputError
  if (ext != ".scad" && ext != ".csg") {
    const std::string type = ext.empty() ? std::string("(no extension)") : "'" + ext + "'";
    throw InputError(file + ": unsupported model type " + type + " (expected .scad or .csg)");
  }
  if (ext == ".csg" && !overrides.empty()) {
    throw InputError(file + ": -D overrides need a .scad model; a .csg file is already evaluated");
  }
  ModelSource result =
      ext == ".csg" ? ModelSource{} : evaluate_scad(model, source, overrides, options);
  if (ext == ".csg") result.csg_text = source;
  if (!has_geometry(result.csg_text)) {
    throw InputError(file +
                     ": the model has no top-level geometry (its CSG tree holds no primitive)");
  }
  result.path = model;
  result.overrides = overrides;
  result.source_hash = model_source_hash(source, overrides);
  return result;
}

}  // namespace vtm::io
