// SPDX-License-Identifier: AGPL-3.0-or-later
// vtmesh update (app/update_command.h) as a user runs it: a design change re-meshes only the
// cells it touched, every other cell keeps its nodes, elements and cards byte for byte, the
// result is a valid mesh of the variant, and a run that cannot be updated is left as it was.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/bdf.h"
#include "io/bdf_diff.h"
#include "io/cds_store.h"
#include "io/scad_params.h"
#include "tests/support/corpus.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }
std::string vtmesh(const std::string& args) { return quoted(test::vtmesh_binary()) + " " + args + " 2>&1"; }
std::string model(const std::string& name) { return quoted(test::models_dir() / (name + ".scad")); }

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

/// Every file under `dir` (recursively) -> its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = test::read_bytes(e.path());
  return out;
}

/// The card lines of each mesh collector of a deck: "$ Mesh collector PID p" to the next one.
std::map<std::uint32_t, std::string> collector_lines(const fs::path& deck) {
  std::map<std::uint32_t, std::string> out;
  std::ifstream in(deck);
  std::uint32_t pid = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("$ Mesh collector PID ", 0) == 0) {
      pid = static_cast<std::uint32_t>(std::stoul(line.substr(21)));
      continue;
    }
    if (line.rfind("ENDDATA", 0) == 0 || line.rfind("GRID", 0) == 0) pid = 0;
    if (pid) out[pid] += line + "\n";
  }
  return out;
}

std::uint32_t max_id(const std::vector<hexmesh::Element>& es) {
  std::uint32_t m = 0;
  for (const auto& e : es) m = std::max(m, e.id);
  return m;
}

/// What every update must show, local or not: a valid deck of the variant, no id reused, and
/// every cell outside remeshed_cells untouched. Returns the diff of the decks.
io::BdfDiff require_valid_update(const fs::path& run) {
  const nlohmann::json report = read_json(run / "report.json");
  const auto& u = report["update"];
  INFO(u.dump());
  const auto check = test::run_command(vtmesh("check " + quoted(run / "mesh.bdf") + " --ref " + quoted(run / "model.stl")));
  INFO(check.output);
  CHECK(check.exit_code == 0);
  const io::BdfDiff d = io::diff_bdf(run / "previous" / "mesh.bdf", run / "mesh.bdf");
  CHECK(d.elements.reused_id == 0);
  std::set<std::int64_t> remeshed(u["remeshed_cells"].begin(), u["remeshed_cells"].end());
  CHECK(u["cells_meshed"].get<std::size_t>() == remeshed.size());
  for (const auto& c : report["cells"])
    if (!remeshed.count(c["id"].get<std::int64_t>())) {
      const auto pid = c["property_id"].get<std::uint32_t>();
      INFO("kept PID " << pid);
      REQUIRE(d.pids.count(pid));
      CHECK(d.pids.at(pid).untouched());
    }
  return d;
}

/// What every successful local update must show (the acceptance): what every update
/// must show (require_valid_update), and: the mesher meshed exactly remeshed_cells, some but
/// not all cells; the kept collectors' card lines byte for byte; new ids above the old
/// maxima; the counts of report.json are those of the diff.
void require_local_update(const fs::path& run, std::size_t expected_remeshed_at_most) {
  const nlohmann::json report = read_json(run / "report.json");
  INFO(report.dump(2));
  const auto& u = report["update"];
  REQUIRE(u["fallback"].is_null());
  const std::size_t meshed = u["cells_meshed"].get<std::size_t>();
  CHECK(meshed >= 1);
  CHECK(meshed <= expected_remeshed_at_most);
  CHECK(meshed < report["cells"].size());
  const io::BdfDiff d = require_valid_update(run);
  CHECK(d.elements.kept == u["elements_kept"].get<std::size_t>());
  CHECK(d.elements.removed == u["elements_removed"].get<std::size_t>());
  CHECK(d.elements.added == u["elements_added"].get<std::size_t>());
  // Kept cells: their card lines byte-identical.
  std::set<std::int64_t> remeshed(u["remeshed_cells"].begin(), u["remeshed_cells"].end());
  std::set<std::uint32_t> remeshed_pids;
  for (const auto& c : report["cells"])
    if (remeshed.count(c["id"].get<std::int64_t>())) remeshed_pids.insert(c["property_id"].get<std::uint32_t>());
  REQUIRE(remeshed_pids.size() == meshed);
  const auto before = collector_lines(run / "previous" / "mesh.bdf"), after = collector_lines(run / "mesh.bdf");
  std::size_t kept_pids = 0;
  for (const auto& c : report["cells"]) {
    if (remeshed.count(c["id"].get<std::int64_t>())) continue;
    const auto pid = c["property_id"].get<std::uint32_t>();
    INFO("PID " << pid);
    ++kept_pids;
    REQUIRE(before.count(pid));
    CHECK(before.at(pid) == after.at(pid));
  }
  CHECK(kept_pids + meshed == report["cells"].size());
  // New ids above the old maxima.
  const io::BdfDeck old_deck = io::read_bdf(run / "previous" / "mesh.bdf"), new_deck = io::read_bdf(run / "mesh.bdf");
  std::set<std::uint32_t> old_ids;
  for (const auto& e : old_deck.mesh.elements) old_ids.insert(e.id);
  const std::uint32_t old_max = max_id(old_deck.mesh.elements);
  for (const auto& e : new_deck.mesh.elements)
    if (!old_ids.count(e.id)) CHECK(e.id > old_max);
}

}  // namespace

namespace {

/// `vtmesh mesh` of the model's defaults into dir/run, then `vtmesh update` of that run to
/// the variant `defines` gives; both must succeed. Returns the run folder.
fs::path mesh_then_update(const test::TempDir& dir, const std::string& name, const std::string& defines) {
  const fs::path run = dir.path() / "run";
  REQUIRE(test::run_command(vtmesh("mesh " + model(name) + " -o " + quoted(run))).exit_code == 0);
  const auto r = test::run_command(vtmesh("update " + quoted(run) + " " + model(name) + " " + defines));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return run;
}

/// The updated run's element count and mean quality within 10 % of a fresh `vtmesh mesh` of
/// the variant (written beside it), and its quality positive.
void require_near_fresh(const test::TempDir& dir, const fs::path& run, const std::string& name, const std::string& defines) {
  const fs::path fresh = dir.path() / "fresh";
  REQUIRE(test::run_command(vtmesh("mesh " + model(name) + " " + defines + " -o " + quoted(fresh))).exit_code == 0);
  const auto a = read_json(run / "report.json"), b = read_json(fresh / "report.json");
  const double na = a["elements"]["CHEXA"].get<double>(), nb = b["elements"]["CHEXA"].get<double>();
  CHECK(std::abs(na - nb) <= 0.1 * nb);
  CHECK(a["quality"]["scaled_jacobian_mean"].get<double>() >= 0.9 * b["quality"]["scaled_jacobian_mean"].get<double>());
  CHECK(a["quality"]["scaled_jacobian_min"].get<double>() > 0);
}

}  // namespace

TEST_CASE("app/update: every feature toggled and every range's end, on every model, updates to a valid mesh",
          "[app][update][property]") {
  for (const test::CorpusModel& cm : test::corpus()) {
    test::TempDir dir;
    const fs::path base = dir.path() / "base";
    REQUIRE(test::run_command(vtmesh("mesh " + quoted(cm.scad) + " -o " + quoted(base))).exit_code == 0);
    std::vector<std::string> changes;
    for (const io::ModelParameter& p : io::read_parameters(cm.scad)) {
      if (p.group == "Hidden") continue;
      if (p.kind == "bool") changes.push_back(p.name + "=" + (p.default_value == "true" ? "false" : "true"));
      else if (p.kind == "number" && p.range) changes.push_back(p.name + "=" + test::range_samples(p).back());
    }
    for (const std::string& change : changes) {
      INFO(cm.name << " -D " << change);
      const fs::path run = dir.path() / "run";
      fs::remove_all(run);
      fs::copy(base, run, fs::copy_options::recursive);
      const auto r = test::run_command(vtmesh("update " + quoted(run) + " " + quoted(cm.scad) + " -D " + change));
      INFO(r.output);
      REQUIRE(r.exit_code == 0);
      if (r.output.find("no change") != std::string::npos) continue;  // a range ending at the default
      require_valid_update(run);
    }
  }
}

TEST_CASE("app/update: a hole's diameter changed re-meshes the cells round the hole only", "[app][update]") {
  test::TempDir dir;
  const fs::path run = mesh_then_update(dir, "l_bracket", "-D hole_d=8");
  require_local_update(run, 8);
  require_near_fresh(dir, run, "l_bracket", "-D hole_d=8");
  const auto a = read_json(run / "report.json");
  // §4.2-§4.4: the stored decomposition carried onto the variant, not decomposed afresh.
  CHECK(a["update"]["decomposition"] == "carried forward");

  // The classification: the hole's two vertices, edges and three faces modified, nothing else.
  const auto& cl = a["update"]["classification"];
  CHECK(cl["vertices"]["modified"] == 2);
  CHECK(cl["edges"]["modified"] == 2);
  CHECK(cl["faces"]["modified"] == 3);
  for (const char* k : {"vertices", "edges", "faces", "bodies"}) {
    CHECK(cl[k]["new"] == 0);
    CHECK(cl[k]["deprecated"] == 0);
  }
  CHECK(cl["cells"]["original"] == 2);
  CHECK(cl["cells"]["modified"] == 1);
  // Ids persist: every entity of the run before is in the CDS after, as the same kind of entity.
  const vt::Cds before = io::read_cds(run / "previous" / "cds.sqlite"), after = io::read_cds(run / "cds.sqlite");
  for (const vt::Entity& e : before.entities) {
    REQUIRE(vt::has_entity(after, e.id));
    CHECK(vt::entity(after, e.id).type == e.type);
    CHECK(vt::entity(after, e.id).analysis_index == e.analysis_index);
  }

  SECTION("and back: A -> B -> A gives A's classification back, every cell of it local again") {
    const auto back = test::run_command(vtmesh("update " + quoted(run) + " " + model("l_bracket")));
    INFO(back.output);
    REQUIRE(back.exit_code == 0);
    require_local_update(run, 8);
    CHECK(read_json(run / "report.json")["update"]["classification"] == cl);
  }
}

TEST_CASE("app/update: a hole removed and added again keeps the cells away from it", "[app][update]") {
  test::TempDir dir;
  const fs::path run = mesh_then_update(dir, "l_bracket", "-D hole=false");
  require_local_update(run, 1);
  const nlohmann::json a = read_json(run / "report.json");
  CHECK(a["update"]["correspondence"] == "by geometry");
  // Other design entities: the decomposition is replayed through the design classification,
  // and the cell that had the hole (its plan names the hole's face) is decomposed again.
  CHECK_THAT(a["update"]["decomposition"].get<std::string>(),
             Catch::StartsWith("carried forward") && Catch::Contains("1 stored cells decomposed again"));
  const auto& cl = a["update"]["classification"];
  CHECK(cl["faces"]["deprecated"] == 1);  // the hole's side
  CHECK(cl["edges"]["deprecated"] == 2);  // its two rims
  CHECK(cl["faces"]["new"] == 0);
  CHECK(cl["cells"]["original"] == 2);
  CHECK(cl["cells"]["new"] == 1);
  CHECK(cl["cells"]["deprecated"] == 1);
  const auto on = test::run_command(vtmesh("update " + quoted(run) + " " + model("l_bracket")));
  INFO(on.output);
  REQUIRE(on.exit_code == 0);
  require_local_update(run, 1);
  const nlohmann::json b = read_json(run / "report.json");
  const auto& back = b["update"]["classification"];
  CHECK(back["faces"]["new"] == 1);
  CHECK(back["edges"]["new"] == 2);
  CHECK(back["faces"]["deprecated"] == 0);
}

TEST_CASE("app/update: the legs' lengths swapped keep the cell structure and every property id", "[app][update]") {
  // A fresh decomposition of the variant gives the corner block to the other leg's sheet; the
  // update carries the stored decomposition forward and matches by index.
  test::TempDir dir;
  const fs::path run = dir.path() / "run";
  REQUIRE(test::run_command(vtmesh("mesh " + model("l_bracket") + " -D hole=false -o " + quoted(run))).exit_code == 0);
  const nlohmann::json before = read_json(run / "report.json");
  const auto r = test::run_command(vtmesh("update " + quoted(run) + " " + model("l_bracket") + " -D hole=false -D leg1=80 -D leg2=100"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  require_local_update(run, 2);
  const nlohmann::json after = read_json(run / "report.json");
  CHECK(after["update"]["correspondence"] == "by index");
  // The stored cells carried onto the variant: the corner block stays with the first leg.
  CHECK(after["update"]["decomposition"] == "carried forward");
  CHECK(after["update"]["classification"]["cells"]["original"] == 1);  // the corner block
  CHECK(after["update"]["classification"]["cells"]["modified"] == 2);  // the two legs
  REQUIRE(after["cells"].size() == before["cells"].size());
  for (std::size_t i = 0; i < before["cells"].size(); ++i) {
    CHECK(after["cells"][i]["id"] == before["cells"][i]["id"]);
    CHECK(after["cells"][i]["property_id"] == before["cells"][i]["property_id"]);
    CHECK(after["cells"][i]["reasoner"] == before["cells"][i]["reasoner"]);
  }
}

TEST_CASE("app/update: an update with no change changes nothing, byte for byte", "[app][update]") {
  test::TempDir dir;
  const fs::path run = dir.path() / "run";
  REQUIRE(test::run_command(vtmesh("mesh " + model("rib") + " -D hole_d=20 -o " + quoted(run))).exit_code == 0);
  const auto before = snapshot(run);
  const auto r = test::run_command(vtmesh("update " + quoted(run) + " " + model("rib") + " -D hole_d=20"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("no change") != std::string::npos);
  CHECK(snapshot(run) == before);
}

TEST_CASE("app/update: a deck edited since vtmesh wrote it is not spliced, and --full meshes afresh", "[app][update]") {
  test::TempDir dir;
  const fs::path run = dir.path() / "run";
  REQUIRE(test::run_command(vtmesh("mesh " + model("l_bracket") + " -o " + quoted(run))).exit_code == 0);
  { std::ofstream(run / "mesh.bdf", std::ios::app) << "$ a note of the user's\n"; }
  const auto before = snapshot(run);
  const auto r = test::run_command(vtmesh("update " + quoted(run) + " " + model("l_bracket") + " -D hole_d=8"));
  INFO(r.output);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("mesh.bdf was changed since vtmesh wrote it") != std::string::npos);
  CHECK(r.output.find("--full") != std::string::npos);
  CHECK(snapshot(run) == before);
  const auto full = test::run_command(vtmesh("update --full " + quoted(run) + " " + model("l_bracket") + " -D hole_d=8"));
  INFO(full.output);
  REQUIRE(full.exit_code == 0);
  const nlohmann::json report = read_json(run / "report.json");
  CHECK(report["update"]["fallback"] == "--full");
  CHECK(test::read_bytes(run / "previous" / "mesh.bdf") == before.at("mesh.bdf"));  // the user's deck, kept
  CHECK(test::run_command(vtmesh("check " + quoted(run / "mesh.bdf") + " --ref " + quoted(run / "model.stl"))).exit_code == 0);
}

TEST_CASE("app/update: no run folder, or a folder that is not a run, is refused naming it", "[app][update]") {
  test::TempDir dir;
  const auto missing = test::run_command(vtmesh("update " + quoted(dir.path() / "nope") + " " + model("l_bracket")));
  CHECK(missing.exit_code == 1);
  CHECK(missing.output.find("nope") != std::string::npos);
  fs::create_directories(dir.path() / "mine");
  { std::ofstream(dir.path() / "mine" / "notes.txt") << "mine\n"; }
  const auto foreign = test::run_command(vtmesh("update " + quoted(dir.path() / "mine") + " " + model("l_bracket")));
  CHECK(foreign.exit_code != 0);
  CHECK(foreign.output.find("mine") != std::string::npos);
  CHECK(test::read_bytes(dir.path() / "mine" / "notes.txt") == "mine\n");
}

TEST_CASE("app/update: a corrupt CDS or a bad -D is refused naming it, and RUN is left as it was", "[app][update]") {
  test::TempDir dir;
  const fs::path run = dir.path() / "run";
  REQUIRE(test::run_command(vtmesh("mesh " + model("l_bracket") + " -o " + quoted(run))).exit_code == 0);
  const auto bad_define = test::run_command(vtmesh("update " + quoted(run) + " " + model("l_bracket") + " -D hole_d=wide"));
  CHECK(bad_define.exit_code == 1);
  CHECK(bad_define.output.find("hole_d") != std::string::npos);
  const auto unknown = test::run_command(vtmesh("update " + quoted(run) + " " + model("l_bracket") + " -D nope=1"));
  CHECK(unknown.exit_code == 1);
  CHECK(unknown.output.find("nope") != std::string::npos);
  { std::ofstream(run / "cds.sqlite", std::ios::binary) << "not a database at all"; }
  const auto before = snapshot(run);
  const auto corrupt = test::run_command(vtmesh("update " + quoted(run) + " " + model("l_bracket") + " -D hole_d=8"));
  INFO(corrupt.output);
  CHECK(corrupt.exit_code == 1);
  CHECK(corrupt.output.find("cds.sqlite") != std::string::npos);
  CHECK(snapshot(run) == before);
}

TEST_CASE("app/update: a hole fewer on the rib: the cells its removal spoils are merged and decomposed again, the rest kept (Figures 11-12)",
          "[app][update]") {
  // The rib's holes are spread along it, so the variant's holes are not the stored ones: the
  // cells round the old holes lose the faces their plans were made on (§4.4: invalid). They
  // are merged into a superset with their invalid neighbours and the reasoner sequence (the
  // stored thin-sheet pairs first) decomposes it again; the cells away from the holes keep
  // their plans and their mesh.
  test::TempDir dir;
  const fs::path run = mesh_then_update(dir, "rib", "-D hole_count=1");
  const nlohmann::json a = read_json(run / "report.json");
  const auto& u = a["update"];
  INFO(u.dump(2));
  CHECK_THAT(u["decomposition"].get<std::string>(), Catch::StartsWith("carried forward (") && Catch::Contains("decomposed again"));
  CHECK(u["correspondence"] == "by geometry");
  require_local_update(run, a["cells"].size() - 1);
  CHECK(u["elements_kept"].get<std::size_t>() > 0);
  require_near_fresh(dir, run, "rib", "-D hole_count=1");
  const auto& cl = u["classification"];
  CHECK(cl["faces"]["deprecated"].get<int>() >= 1);  // the removed holes' sides
  CHECK(cl["cells"]["original"].get<int>() >= 1);
}

TEST_CASE("app/update: an analysis-only change (Figure 5(e)): the gusset's size moves a cut off its face, and only that part is decomposed again",
          "[app][update]") {
  // No design entity is added or removed (every one is original or modified), yet the stored
  // cut along the gusset no longer lies on its plane on the variant: the replay skips it and
  // what depends on it, the cells it spoils are decomposed again, the others are kept.
  test::TempDir dir;
  const fs::path run = mesh_then_update(dir, "angle_gusset", "-D gusset_size=31");
  const nlohmann::json a = read_json(run / "report.json");
  const auto& u = a["update"];
  INFO(u.dump(2));
  for (const char* k : {"vertices", "edges", "faces", "bodies"}) {
    CHECK(u["classification"][k]["new"] == 0);
    CHECK(u["classification"][k]["deprecated"] == 0);
  }
  CHECK_THAT(u["decomposition"].get<std::string>(),
             Catch::StartsWith("carried forward (") && Catch::Contains("operations not replayed") && Catch::Contains("off its plane"));
  require_local_update(run, a["cells"].size() - 1);
  CHECK(u["elements_kept"].get<std::size_t>() > 0);
  CHECK(u["classification"]["cells"]["original"].get<int>() >= 1);
  require_near_fresh(dir, run, "angle_gusset", "-D gusset_size=31");
}

TEST_CASE("app/update: a part with a residual cell: no change changes nothing, and a change re-meshes the residual cell locally",
          "[app][update]") {
  test::TempDir dir;
  const fs::path run = dir.path() / "run", scad = dir.path() / "plate_pyramid.scad";
  std::ofstream(scad) << "apex = 15;\nunion() { cube([60, 40, 5]); translate([20, 10, 5]) polyhedron(points = [[0, 0, 0], "
                         "[20, 0, 0], [20, 20, 0], [0, 20, 0], [10, 10, apex]], faces = [[0, 4, 1], [1, 4, 2], [2, 4, 3], "
                         "[3, 4, 0], [0, 1, 2, 3]]); }\n";
  REQUIRE(test::run_command(vtmesh("mesh " + quoted(scad) + " --size 2.5 -o " + quoted(run))).exit_code == 0);
  const auto before = snapshot(run);
  const auto same = test::run_command(vtmesh("update " + quoted(run) + " " + quoted(scad)));
  INFO(same.output);
  REQUIRE(same.exit_code == 0);
  CHECK(same.output.find("no change") != std::string::npos);
  CHECK(snapshot(run) == before);
  // A taller pyramid: the residual cell is re-meshed on the plate's frozen quads (its pyramids
  // stand on them), the plate's cells keep their hexes card for card.
  const auto taller = test::run_command(vtmesh("update " + quoted(run) + " " + quoted(scad) + " -D apex=18"));
  INFO(taller.output);
  REQUIRE(taller.exit_code == 0);
  const nlohmann::json report = read_json(run / "report.json");
  const nlohmann::json& u = report.at("update");
  INFO(u.dump(2));
  CHECK(u.at("fallback").is_null());
  require_local_update(run, report["cells"].size() - 1);
  std::set<std::int64_t> remeshed(u["remeshed_cells"].begin(), u["remeshed_cells"].end());
  std::size_t residual = 0;
  for (const auto& c : report["cells"])
    if (c["strategy"] == "residual") {
      ++residual;
      CHECK(remeshed.count(c["id"].get<std::int64_t>()));
    }
  CHECK(residual == 1);
  CHECK(u.at("elements_kept").get<std::size_t>() > 0);
  CHECK(report.at("elements").at("CTETRA").get<int>() > 0);
  CHECK(report.at("elements").at("CPYRAM").get<int>() > 0);
}

namespace {

/// The ids of report.json's residual cells, and of the cells the update re-meshed.
std::set<std::int64_t> residual_cells(const nlohmann::json& report) {
  std::set<std::int64_t> out;
  for (const auto& c : report["cells"])
    if (c["strategy"] == "residual") out.insert(c["id"].get<std::int64_t>());
  return out;
}
std::set<std::int64_t> remeshed_cells(const nlohmann::json& report) {
  const auto& r = report["update"]["remeshed_cells"];
  return {r.begin(), r.end()};
}

}  // namespace

TEST_CASE("app/update: dome_plate's length or dome radius changed: updated in place, every cell re-meshed because every cell moved",
          "[app][update]") {
  // The dome stands centred on the plate: a longer plate moves it (and the column under it),
  // a larger radius moves its foot on the plate. Every cell of the variant moved, so the rule
  // re-meshes all three, the dome's residual cell included, in place (no fallback), with every
  // new id above the stored ones.
  for (const char* defines : {"-D length=90", "-D dome_r=20"}) {
    INFO(defines);
    test::TempDir dir;
    const fs::path run = mesh_then_update(dir, "dome_plate", defines);
    const nlohmann::json report = read_json(run / "report.json");
    const auto& u = report["update"];
    INFO(u.dump(2));
    CHECK(u["fallback"].is_null());
    require_valid_update(run);
    const auto residual = residual_cells(report), remeshed = remeshed_cells(report);
    REQUIRE(residual.size() == 1);
    CHECK(remeshed.count(*residual.begin()));
    CHECK(remeshed.size() == report["cells"].size());
    CHECK(u["classification"]["cells"]["original"] == 0);
    CHECK(u["elements_kept"] == 0);
    CHECK(report["elements"]["CTETRA"].get<int>() > 0);
    CHECK(report["elements"]["CPYRAM"].get<int>() > 0);
  }
}

namespace {

/// A part written by the test, meshed at --size 2.5 into DIR/run: the run, the model and the
/// run's report.json as stored.
struct PartRun {
  fs::path run, scad;
  nlohmann::json stored;
};
PartRun mesh_part(const test::TempDir& dir, const std::string& name, const std::string& source) {
  PartRun p{dir.path() / "run", dir.path() / (name + ".scad"), {}};
  std::ofstream(p.scad) << source;
  REQUIRE(test::run_command(vtmesh("mesh " + quoted(p.scad) + " --size 2.5 -o " + quoted(p.run))).exit_code == 0);
  p.stored = read_json(p.run / "report.json");
  return p;
}

/// `vtmesh update RUN MODEL <defines>` succeeds; the updated report.json.
nlohmann::json update_part(const PartRun& p, const std::string& defines) {
  const auto r = test::run_command(vtmesh("update " + quoted(p.run) + " " + quoted(p.scad) + " " + defines));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return read_json(p.run / "report.json");
}

/// The elements of the stored run's thin-sheet cells (the plate beside a boss).
std::size_t thin_sheet_elements(const nlohmann::json& stored) {
  std::size_t n = 0;
  for (const auto& c : stored["cells"])
    if (c["reasoner"] == "thin-sheet") n += c["elements"].get<std::size_t>();
  return n;
}

/// A box boss 20 x 20 at its foot, 5 high, its top `top` across (an OpenSCAD variable).
constexpr const char* kBoxBoss =
    "polyhedron(points = [[-10, -10, 0], [10, -10, 0], [10, 10, 0], [-10, 10, 0], [-top, -top, 5], [top, -top, 5], "
    "[top, top, 5], [-top, top, 5]], faces = [[0, 1, 2, 3], [4, 7, 6, 5], [0, 4, 5, 1], [1, 5, 6, 2], [2, 6, 7, 3], "
    "[3, 7, 4, 0]]);";

}  // namespace

TEST_CASE("app/update: Figure 11, a swept boss made unsweepable turns residual, the plate beside it kept card for card",
          "[app][update]") {
  // A box boss on a plate (one sweep through the boss and the plate's column under it). Its top
  // shrunk to 3 of 10 (walls 54 degrees off the sweep, steeper than a tapered sweep takes) the
  // cell is invalid: decomposed again, its column is cut off at the plate's top and swept, the
  // boss is one residual cell, meshed with pyramids on the column's quads; the plate's cell
  // keeps every card.
  test::TempDir dir;
  const PartRun p = mesh_part(dir, "boss", std::string("top = 10;\nunion() { cube([60, 40, 5]); translate([30, 20, 5]) ") +
                                               kBoxBoss + " }\n");
  REQUIRE(residual_cells(p.stored).empty());
  const nlohmann::json report = update_part(p, "-D top=3");
  const auto& u = report["update"];
  INFO(u.dump(2));
  require_local_update(p.run, 2);
  const auto residual = residual_cells(report), remeshed = remeshed_cells(report);
  REQUIRE(residual.size() == 1);
  CHECK(remeshed.size() == 2);  // the residual boss and the column under it, nothing else
  CHECK(remeshed.count(*residual.begin()));
  // The kept cells' elements: every element of the stored plate cell (thin-sheet), kept.
  const std::size_t plate = thin_sheet_elements(p.stored);
  CHECK(plate > 0);
  CHECK(u["elements_kept"].get<std::size_t>() == plate);
  CHECK(u["classification"]["cells"]["original"] == 1);
  CHECK(report["elements"]["CPYRAM"].get<int>() > 0);  // on the plate's frozen quads
  CHECK(report["elements"]["CTETRA"].get<int>() > 0);
}

TEST_CASE("app/update: Figure 11 with two opposite bosses: both made unsweepable, the plate beside them kept card for card",
          "[app][update]") {
  // The paper's Figure 11: a box boss on each face of a plate, one above the other, are one
  // sweep with the plate's column between them. Both tops shrunk to 3 of 10 (walls 54 degrees
  // off the sweep) the cell is invalid: decomposed again, the column is swept and each boss is
  // a residual cell on it; the plate's cell keeps every card.
  test::TempDir dir;
  const PartRun p = mesh_part(dir, "two_bosses", std::string("top = 10;\nunion() { cube([60, 40, 5]); translate([30, 20, 5]) ") +
                                                     kBoxBoss + " translate([30, 20, 0]) mirror([0, 0, 1]) " + kBoxBoss + " }\n");
  REQUIRE(residual_cells(p.stored).empty());
  REQUIRE(p.stored["cells"].size() == 2);  // the plate, and the column through both bosses
  const nlohmann::json report = update_part(p, "-D top=3");
  const auto& u = report["update"];
  INFO(u.dump(2));
  require_local_update(p.run, 3);
  const auto residual = residual_cells(report), remeshed = remeshed_cells(report);
  CHECK(residual.size() == 2);
  CHECK(remeshed.size() == 3);  // the two bosses and the column between them
  for (auto c : residual) CHECK(remeshed.count(c));
  const std::size_t plate = thin_sheet_elements(p.stored);
  CHECK(plate > 0);
  CHECK(u["elements_kept"].get<std::size_t>() == plate);
  CHECK(u["classification"]["cells"]["original"] == 1);
  CHECK(u["classification"]["cells"]["deprecated"] == 1);  // the invalid column through both
  CHECK(report["elements"]["CPYRAM"].get<int>() > 0);
}

TEST_CASE("app/update: a residual cell away from the change keeps its pyramids and tets card for card", "[app][update]") {
  // A stepped plate: a pyramid (a residual cell on the thin section's column, swept) on the
  // thin section, a hole through the thick one. The hole's diameter re-meshes the thick
  // section's cell; the thin section and the column are kept, and the residual cell, which
  // touches no re-meshed cell, keeps its elements like any kept cell.
  test::TempDir dir;
  const PartRun p =
      mesh_part(dir, "stepped_pyramid",
                "hole_d = 8;\ndifference() { union() { cube([50, 40, 5]); translate([50, 0, 0]) cube([50, 40, 10]); "
                "translate([10, 10, 5]) polyhedron(points = [[0, 0, 0], [20, 0, 0], [20, 20, 0], [0, 20, 0], [10, 10, 15]], "
                "faces = [[0, 4, 1], [1, 4, 2], [2, 4, 3], [3, 4, 0], [0, 1, 2, 3]]); }\n"
                "translate([80, 20, -1]) cylinder(d = hole_d, h = 12, $fn = 24); }\n");
  const nlohmann::json& stored = p.stored;
  REQUIRE(residual_cells(stored).size() == 1);
  const nlohmann::json report = update_part(p, "-D hole_d=10");
  INFO(report["update"].dump(2));
  require_local_update(p.run, 1);  // the kept collectors, the residual one included, byte for byte
  const auto residual = residual_cells(report), remeshed = remeshed_cells(report);
  REQUIRE(residual.size() == 1);
  CHECK(!remeshed.count(*residual.begin()));
  CHECK(report["elements"]["CTETRA"] == stored["elements"]["CTETRA"]);
  CHECK(report["elements"]["CPYRAM"] == stored["elements"]["CPYRAM"]);
  CHECK(report["update"]["classification"]["cells"]["original"] == 3);
}
