// SPDX-License-Identifier: AGPL-3.0-or-later
// The repository stands alone: no source, test, script, CMake file or CI file refers to a path
// outside it. Flagged, on any line (comments included, since a reader follows those too):
//  - the folder "shared" beside the checkout (dot-dot-slash shared), and any relative chain of
//    dot-dot-slash that climbs above the repository root from the folder of its file;
//  - an absolute machine path: a path starting with a slash and one of work, root, home, tmp,
//    mnt, opt, srv, Users (a folder of one machine or one user). System paths that every
//    Debian machine has (/usr/bin/python3, /proc/self/exe, /dev/null) are fine;
//  - a note file (*.md) that the repository does not hold (a design note kept elsewhere).
// The strings below that must be flagged are spelt in pieces, so that this file passes too.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <set>

#include "tests/support/test_paths.h"

namespace fs = std::filesystem;

namespace {

/// The files to scan, relative to the repository root, sorted.
std::vector<fs::path> scanned_files(const fs::path& root) {
  std::vector<fs::path> out;
  for (const char* dir : {"tests", "scripts", "cmake", "kernel", "vt", "reasoners", "hexmesh", "io", "app", ".ci"}) {
    if (!fs::exists(root / dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / dir))
      if (e.is_regular_file()) out.push_back(fs::relative(e.path(), root));
  }
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_regular_file() && e.path().filename() == "CMakeLists.txt") out.push_back(e.path().filename());
  std::sort(out.begin(), out.end());
  return out;
}

/// Every *.md file name the repository holds (README.md, models/README.md, ...).
std::set<std::string> notes_in(const fs::path& root) {
  std::set<std::string> names;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == ".git" || name.rfind("build", 0) == 0)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && it->path().extension() == ".md") names.insert(name);
  }
  return names;
}

/// What is wrong with one line of `file` (empty: nothing).
std::vector<std::string> outside_references(const fs::path& file, const std::string& line,
                                            const std::set<std::string>& notes) {
  static const std::regex shared(R"(\.\./+shared\b)");
  static const std::regex climb(R"((^|[^A-Za-z0-9_.}/$])((\.\./)+))");
  static const std::regex machine(R"((^|[^A-Za-z0-9_.~$}-])/(work|root|home|tmp|mnt|opt|srv|Users)/)");
  static const std::regex note(R"(([A-Za-z0-9_-]+)\.md\b)");
  std::vector<std::string> bad;
  if (std::regex_search(line, shared)) bad.push_back("refers to the shared folder beside the checkout");
  const fs::path folder = file.parent_path();
  const auto depth = static_cast<long>(std::distance(folder.begin(), folder.end()));
  for (std::sregex_iterator it(line.begin(), line.end(), climb), end; it != end; ++it) {
    const long ups = static_cast<long>((*it)[2].length() / 3);
    if (ups > depth) bad.push_back("a relative path climbs " + std::to_string(ups) + " folders up, out of the repository");
  }
  std::smatch m;
  if (std::regex_search(line, m, machine)) bad.push_back("an absolute machine path /" + m[2].str() + "/...");
  for (std::sregex_iterator it(line.begin(), line.end(), note), end; it != end; ++it)
    if (!notes.count((*it)[1].str() + ".md")) bad.push_back("cites " + (*it)[0].str() + ", which is not in the repository");
  return bad;
}

}  // namespace

TEST_CASE("app/self_contained: the checker flags what it should, and nothing else", "[app][unit]") {
  const std::set<std::string> notes = {"README.md"};
  const fs::path f = "tests/app/x.cpp";
  const std::string up = "..", md = ".md";
  CHECK(outside_references(f, "// see " + up + "/shared/design/style" + md, notes).size() == 2);
  CHECK(outside_references(f, "geo=" + up + "/" + up + "/" + up + "/baselines/x.geo", notes).size() == 1);  // 3 up
  CHECK(outside_references(f, "#include \"../../kernel/vec3.h\"", notes).empty());  // 2 up: the root
  CHECK(outside_references(f, "const char* p = \"/" + std::string("work") + "/main/models\";", notes).size() == 1);
  CHECK(outside_references(f, "cd /" + std::string("tmp") + "/vtm && ls", notes).size() == 1);
  CHECK(outside_references(f, "std::ofstream(\"/" + std::string("home") + "/me/out.bdf\")", notes).size() == 1);
  CHECK(outside_references(f, "/usr/bin/python3 -c 1 </dev/null; readlink /proc/self/exe", notes).empty());
  CHECK(outside_references(f, "tmp=\"$(mktemp -d)\"; $tmp/run/mesh.bdf; ${dir}/work/x", notes).empty());
  CHECK(outside_references(f, "see README.md, \"Toolchain notes\"", notes).empty());
  CHECK(outside_references(f, "toolchain" + md + " §4", notes).size() == 1);
  CHECK(outside_references("scripts/demo", "cd \"$(dirname \"$0\")/..\"", notes).empty());
}

TEST_CASE("app/self_contained: no file refers to a path outside the repository", "[app][unit]") {
  const fs::path root = vtm::test::source_dir();
  const std::set<std::string> notes = notes_in(root);
  REQUIRE(notes.count("README.md"));
  const auto files = scanned_files(root);
  CHECK(files.size() > 50);
  std::vector<std::string> found;
  for (const fs::path& rel : files) {
    std::ifstream in(root / rel, std::ios::binary);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      for (const std::string& why : outside_references(rel, line, notes))
        found.push_back(rel.string() + ":" + std::to_string(n) + ": " + why);
  }
  for (const std::string& f : found) UNSCOPED_INFO(f);
  CHECK(found.empty());
}

// catch_discover_tests (tests/CMakeLists.txt) registers each test case by name with ctest, and
// CMake splits a list at ';': a name with a semicolon becomes two ctest tests whose filters
// match no test case, and both pass without running anything.
TEST_CASE("app/self_contained: no test case name holds a semicolon (ctest would run nothing)", "[app][unit]") {
  const fs::path root = vtm::test::source_dir();
  const std::regex name(R"re(TEST_CASE\("([^"]*)")re");
  std::size_t cases = 0;
  for (const fs::path& f : scanned_files(root)) {
    if (f.extension() != ".cpp" || f.begin()->string() != "tests") continue;
    std::ifstream in(root / f);
    for (std::string line; std::getline(in, line);)
      for (std::sregex_iterator it(line.begin(), line.end(), name), end; it != end; ++it) {
        ++cases;
        INFO(f.string() << ": " << (*it)[1].str());
        CHECK((*it)[1].str().find(';') == std::string::npos);
      }
  }
  CHECK(cases > 300);  // the scan found the test cases
}
