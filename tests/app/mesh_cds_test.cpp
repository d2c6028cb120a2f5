// SPDX-License-Identifier: AGPL-3.0-or-later
// The mesh in RUN/cds.sqlite (app/mesh_cds.h): its collectors say exactly which elements and
// nodes of mesh.bdf and interfaces.bdf belong to which cell and face, and it keeps the bands,
// paved faces and size that made them.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "io/bdf.h"
#include "io/cds_store.h"
#include "tests/support/test_paths.h"
#include "vt/analysis_cds.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

/// Per property id of the deck: its element ids and the node ids they use.
struct Collected {
  std::set<std::uint32_t> elements, nodes;
};
std::map<std::uint32_t, Collected> by_property(const io::BdfDeck& deck) {
  std::map<std::uint32_t, Collected> out;
  for (const auto& e : deck.mesh.elements) {
    out[e.property].elements.insert(e.id);
    for (int k = 0; k < hexmesh::node_count(e.type); ++k) out[e.property].nodes.insert(e.nodes[k]);
  }
  return out;
}

/// The collectors of `cds` whose entity has type `type`, checked against the deck's properties.
void require_collectors_match(const vt::Cds& cds, vt::EntityType type, const io::BdfDeck& deck) {
  const auto deck_props = by_property(deck);
  std::size_t rows = 0;
  for (const vt::CollectorRow& r : cds.collectors) {
    if (vt::entity(cds, r.cell).type != type) continue;
    ++rows;
    INFO(vt::to_string(type) << " " << r.cell.value() << " property " << r.property_id);
    REQUIRE(deck_props.count(r.property_id));
    const Collected& c = deck_props.at(r.property_id);
    CHECK(r.element_count == c.elements.size());
    CHECK(r.first_element == *c.elements.begin());
    CHECK(r.last_element == *c.elements.rbegin());
    CHECK(std::set<std::uint32_t>(r.nodes.begin(), r.nodes.end()) == c.nodes);
    CHECK(r.nodes.size() == c.nodes.size());
  }
  CHECK(rows == deck_props.size());  // every property of the deck has its collector
}

}  // namespace

TEST_CASE("app/mesh_cds: the CDS records which elements and nodes belong to each cell and face", "[app][unit]") {
  test::TempDir dir;
  const fs::path run = dir.path() / "run";
  const auto r = test::run_command("'" + test::vtmesh_binary().string() + "' mesh '" +
                                   (test::models_dir() / "l_bracket.scad").string() + "' -o '" + run.string() + "' 2>&1");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const vt::Cds cds = io::read_cds(run / "cds.sqlite");
  require_collectors_match(cds, vt::EntityType::Body, io::read_bdf(run / "mesh.bdf"));
  require_collectors_match(cds, vt::EntityType::Face, io::read_bdf(run / "interfaces.bdf"));

  // Every swept cell has its bands.
  std::set<vt::EntityId> swept, banded;
  for (const vt::RecipeRow& row : cds.recipe)
    if (row.key == "strategy" && std::get<std::string>(row.value) == "sweep") swept.insert(row.entity);
  for (const vt::BandRow& b : cds.bands) banded.insert(b.cell);
  CHECK_FALSE(swept.empty());
  CHECK(banded == swept);

  std::ifstream report(run / "report.json");
  const nlohmann::json j = nlohmann::json::parse(report);
  CHECK(cds.size == j["size"]["used"].get<double>());
  CHECK(cds.size > 0);
}
