// SPDX-License-Identifier: AGPL-3.0-or-later
// The status line of long commands: rewritten in place on a terminal, silent elsewhere.
#include <catch2/catch.hpp>
#include <sstream>

#include "app/progress.h"

using vtm::app::Progress;

TEST_CASE("app/progress: one status line per stage on a terminal, cleared at the end", "[app][unit]") {
  std::ostringstream out;
  {
    Progress p(out, true, 2);
    p.stage("decomposing");
    CHECK_THAT(out.str(), Catch::StartsWith("\r\x1b[Kvtmesh: [1/2] decomposing ... "));
    p.stage("meshing 3 cells");
    CHECK_THAT(out.str(), Catch::Contains("\r\x1b[Kvtmesh: [2/2] meshing 3 cells ... "));
  }
  CHECK_THAT(out.str(), Catch::EndsWith(" s\r\x1b[K"));  // the destructor cleared the line
}

TEST_CASE("app/progress: nothing at all when not on a terminal", "[app][unit]") {
  std::ostringstream out;
  {
    Progress p(out, false, 2);
    p.stage("decomposing");
    p.finish();
  }
  CHECK(out.str().empty());
}
