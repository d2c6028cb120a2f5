// SPDX-License-Identifier: AGPL-3.0-or-later
#include "tests/support/external_tools.h"

#include <fstream>
#include <sstream>

namespace vtm::test {

std::string shell_quoted(const std::filesystem::path& p) {
  std::string out = "'";
  for (char c : p.string()) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

CheckReport vtmesh_check(const std::filesystem::path& dir, const std::string& args) {
  const std::filesystem::path out = dir / "check.json";
  std::filesystem::remove(out);
  const CommandResult r =
      run_command(shell_quoted(vtmesh_binary()) + " check " + args + " --json " + shell_quoted(out));
  CheckReport report{r.exit_code, r.output, nullptr};
  std::ifstream in(out);
  if (in) report.json = nlohmann::ordered_json::parse(in);
  return report;
}

CommandResult run_python(const std::filesystem::path& dir, const std::string& script) {
  const std::filesystem::path file = dir / "check.py";
  std::ofstream(file) << script;
  return run_command(shell_quoted(python3()) + " " + shell_quoted(file));
}

std::map<std::string, long> meshio_cell_counts(const std::filesystem::path& dir,
                                               const std::filesystem::path& file) {
  const std::string script =
      "import sys, collections, meshio\n"
      "m = meshio.read(sys.argv[1])\n"
      "c = collections.Counter()\n"
      "for b in m.cells: c[b.type] += len(b.data)\n"
      "for k, v in sorted(c.items()): print(k, v)\n"
      "print('points', len(m.points))\n";
  std::ofstream(dir / "meshio_counts.py") << script;
  const CommandResult r = run_command(shell_quoted(python3()) + " " + shell_quoted(dir / "meshio_counts.py") +
                                      " " + shell_quoted(file));
  if (r.exit_code != 0) return {{"error", 1}};
  std::map<std::string, long> counts;
  std::istringstream in(r.output);
  std::string key;
  long n = 0;
  while (in >> key >> n) counts[key] = n;
  return counts;
}

bool has_gmsh() { return run_command("gmsh --version").exit_code == 0; }

std::map<std::string, long> gmsh_counts(const std::filesystem::path& dir,
                                        const std::filesystem::path& deck) {
  const std::filesystem::path msh = dir / (deck.stem().string() + ".msh");
  const CommandResult r = run_command("gmsh -0 " + shell_quoted(deck) + " -o " + shell_quoted(msh));
  std::map<std::string, long> out{{"exit_code", r.exit_code}, {"errors", 0}};
  std::istringstream log(r.output);
  for (std::string line; std::getline(log, line);)
    if (line.rfind("Error", 0) == 0) ++out["errors"];
  std::ifstream in(msh);
  std::string line;
  while (std::getline(in, line) && line != "$Nodes") {}
  long blocks = 0, nodes = 0;
  if (in >> blocks >> nodes) out["nodes"] = nodes;
  while (std::getline(in, line) && line != "$Elements") {}
  long elements = 0, min_tag = 0, max_tag = 0;
  if (!(in >> blocks >> elements >> min_tag >> max_tag)) return out;
  out["elements"] = elements;
  out["min_tag"] = min_tag;
  out["max_tag"] = max_tag;
  for (long b = 0; b < blocks; ++b) {
    long dim = 0, entity = 0, type = 0, count = 0;
    in >> dim >> entity >> type >> count;
    std::getline(in, line);
    for (long i = 0; i < count; ++i) std::getline(in, line);
    out[std::to_string(type)] += count;
  }
  return out;
}

}  // namespace vtm::test
