// SPDX-License-Identifier: AGPL-3.0-or-later
// The module arrows (README.md, "How it works"), checked on the #include lines of every source file:
// kernel <- vt <- {reasoners, hexmesh} <- io <- app, reasoners and hexmesh never include each
// other, and each third-party library with its own wall stays behind it.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "tests/support/test_paths.h"

namespace fs = std::filesystem;

TEST_CASE("app/layering: includes follow the module arrows", "[app][unit]") {
  const std::map<std::string, std::set<std::string>> allowed = {
      {"kernel", {"kernel"}},
      {"vt", {"kernel", "vt"}},
      {"reasoners", {"kernel", "vt", "reasoners"}},
      {"hexmesh", {"kernel", "vt", "hexmesh"}},
      {"io", {"kernel", "vt", "reasoners", "hexmesh", "io"}},
      {"app", {"kernel", "vt", "reasoners", "hexmesh", "io", "app"}},
  };
  // Library headers and the files allowed to include them (CGAL: one TU per kernel operation
  // set, README "Toolchain notes": CGAL wall).
  const std::map<std::string, std::set<std::string>> walls = {
      {"CGAL/", {"kernel/boolean_eval.cpp", "kernel/cgal_2d.cpp", "kernel/cgal_boolean_2d.cpp", "kernel/surface_distance.cpp"}},
      {"sqlite3.h", {"io/sqlite_store.cpp"}},
      {"lp_lib.h", {"reasoners/lp_solve_backend.cpp"}},
      {"tetgen.h", {"hexmesh/tetgen_backend.cpp"}},
  };
  const std::regex include_re(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  int files = 0;
  for (const auto& [module, ok] : allowed) {
    const fs::path dir = vtm::test::source_dir() / module;
    if (!fs::exists(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const auto ext = entry.path().extension();
      if (ext != ".h" && ext != ".cpp") continue;
      ++files;
      const std::string rel = module + "/" + entry.path().filename().string();
      std::ifstream in(entry.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        std::smatch m;
        if (!std::regex_search(line, m, include_re)) continue;
        const std::string inc = m[1];
        INFO(rel << ":" << n << ": #include " << inc);
        const auto slash = inc.find('/');
        if (slash != std::string::npos && allowed.count(inc.substr(0, slash)))
          CHECK(ok.count(inc.substr(0, slash)) == 1);
        for (const auto& [header, owner] : walls)
          if (inc.rfind(header, 0) == 0 || inc.find("/" + header) != std::string::npos) CHECK(owner.count(rel) == 1);
      }
    }
  }
  CHECK(files > 10);
}
