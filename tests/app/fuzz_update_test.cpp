// SPDX-License-Identifier: AGPL-3.0-or-later
// app/fuzz_update.h: the figures of an update's report, what makes a local update invalid,
// the median and the summary of `vtmesh fuzz --update`.
#include <catch2/catch.hpp>

#include "app/fuzz_update.h"
#include "kernel/error.h"

using namespace vtm;
using namespace vtm::app;
using Json = nlohmann::ordered_json;

namespace {

// A report of three cells (PIDs 1-3) of which cell 1 was re-meshed: 576 kept, 2400 removed, 2544 added.
Json report(Json fallback = nullptr) {
  return Json::parse(R"({"cells": [{"id": 1, "property_id": 1}, {"id": 3, "property_id": 2}, {"id": 4, "property_id": 3}],
    "update": {"cells_meshed": 1, "remeshed_cells": [1], "elements_kept": 576, "elements_removed": 2400,
               "elements_added": 2544, "fallback": null}})")
      .patch(Json::array({{{"op", "replace"}, {"path", "/update/fallback"}, {"value", fallback}}}));
}

// The diff that agrees with report().
Json diff() {
  return Json::parse(R"({"elements": {"kept": 576, "removed": 2400, "added": 2544, "reused_id": 0, "reused_examples": []},
    "properties": {"1": {"old": 2400, "new": 2544, "kept": 0}, "2": {"old": 528, "new": 528, "kept": 528},
                   "3": {"old": 48, "new": 48, "kept": 48}},
    "untouched_properties": [2, 3]})");
}

}  // namespace

TEST_CASE("app/fuzz_update: the figures of report.json's update", "[app][unit]") {
  const auto f = update_figures(report());
  REQUIRE(f.has_value());
  CHECK_FALSE(f->fallback.has_value());
  CHECK(f->cells_meshed == 1);
  CHECK(f->cells == 3);
  CHECK((f->kept == 576 && f->removed == 2400 && f->added == 2544));
  CHECK(f->kept_share == Approx(576.0 / 3120));
  CHECK(update_figures(report("conflict")).value().fallback == "conflict");
  CHECK_FALSE(update_figures(Json::parse(R"({"cells": []})")).has_value());  // a mesh run's report
  CHECK_FALSE(update_figures(Json()).has_value());                            // unreadable
}

TEST_CASE("app/fuzz_update: an update that left the run as it was", "[app][unit]") {
  const Json mesh_report = Json::parse(R"({"elements": {"CHEXA": 3000, "CPENTA": 4, "CPYRAM": 0, "CTETRA": 0},
    "cells": [{"id": 1, "property_id": 1}, {"id": 2, "property_id": 2}]})");
  const Json r = unchanged_report(mesh_report);
  const auto f = update_figures(r);
  REQUIRE(f.has_value());
  CHECK(f->unchanged);
  CHECK((f->kept == 3004 && f->removed == 0 && f->added == 0 && f->cells_meshed == 0 && f->cells == 2));
  CHECK(f->kept_share == 1);
  // Its diff must find every element kept and both PIDs untouched.
  const Json same = Json::parse(R"({"elements": {"kept": 3004, "removed": 0, "added": 0, "reused_id": 0},
    "untouched_properties": [1, 2]})");
  CHECK(update_problems(r, same).empty());
  Json touched = same;
  touched["untouched_properties"] = {1};
  CHECK(update_problems(r, touched).size() == 1);
  CHECK_FALSE(update_figures(report()).value().unchanged);
}

TEST_CASE("app/fuzz_update: what makes a local update invalid", "[app][unit]") {
  CHECK(update_problems(report(), diff()).empty());
  Json d = diff();
  d["elements"]["reused_id"] = 2;
  d["elements"]["reused_examples"] = {17, 18};
  auto p = update_problems(report(), d);
  REQUIRE(p.size() == 1);
  CHECK(p[0] == "2 element ids reused (e.g. [17,18])");
  d = diff();
  d["untouched_properties"] = {3};
  d["properties"]["2"]["kept"] = 520;
  p = update_problems(report(), d);
  REQUIRE(p.size() == 1);
  CHECK(p[0] == "kept cell 3 (PID 2) is not untouched in the diff: 520 of its 528 old elements kept, 528 in the new deck");
  d = diff();
  d["elements"]["added"] = 2545;
  p = update_problems(report(), d);
  REQUIRE(p.size() == 1);
  CHECK(p[0] == "report.json elements_added 2544 but the diff counts 2545");
  SECTION("a fallback numbers its mesh above the old ids too: a reused id is a problem there as well") {
    d = diff();
    d["untouched_properties"] = Json::array();
    d["elements"]["reused_id"] = 2916;
    const auto q = update_problems(report("--full"), d);
    REQUIRE_FALSE(q.empty());
    CHECK(q[0].find("2916 element ids reused") == 0);
  }
  SECTION("a report without an update is a broken contract") {
    CHECK_THROWS_AS(update_problems(Json::object(), diff()), ContractError);
  }
}

TEST_CASE("app/fuzz_update: median and the summary", "[app][unit]") {
  CHECK_FALSE(median({}).has_value());
  CHECK(median({0.5}) == 0.5);
  CHECK(median({0.9, 0.1, 0.5}) == 0.5);
  CHECK(median({0.4, 0.0, 1.0, 0.2}) == Approx(0.3));
  std::vector<SampleResult> results(5);
  const double shares[] = {0.5, 0.25, 0, 0, 1};
  const char* why[] = {nullptr, nullptr, "conflict", "conflict", nullptr};
  for (int i = 0; i < 5; ++i) {
    UpdateFigures f;
    f.kept_share = shares[i];
    if (why[i]) f.fallback = why[i];
    if (i != 4) results[i].update = f;  // sample 4 was refused: no update figures
  }
  const Json s = update_summary(results);
  CHECK(s.at("updated") == 4);
  CHECK(s.at("local") == 2);
  CHECK(s.at("fell_back") == 2);
  CHECK(s.at("unchanged") == 0);
  CHECK(s.at("fallback_reasons") == Json({{"conflict", 2}}));
  CHECK(s.at("kept_share_median").get<double>() == Approx(0.125));
  CHECK(s.at("kept_share_median_local").get<double>() == Approx(0.375));
  CHECK(update_summary_line(s) == "kept share median 12.5 %, 2 of 4 updated locally, 2 fell back: [2x] conflict");
  CHECK(update_summary_line(update_summary({})) == "kept share median -, 0 of 0 updated locally");
}
