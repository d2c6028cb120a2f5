// SPDX-License-Identifier: AGPL-3.0-or-later
// vtmesh mesh end to end on the corpus: all-hex meshes that `vtmesh check` accepts against the
// model's own surface, over samples of the
// parameter ranges; read back by meshio and Gmsh; bad input leaves the run folder as it was.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "io/bdf.h"
#include "tests/support/corpus.h"
#include "tests/support/external_tools.h"
#include "tests/support/mesh_runs.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

/// Models the decomposition claims completely: all hexes.
const std::set<std::string> kMeshable = {"l_bracket",     "t_section",    "u_channel",     "z_section",
                                         "rib",           "plate_bosses", "box_stiffened", "angle_gusset",
                                         "stepped_shaft", "plate_countersunk"};
/// The general parts with residual cells (paper §3.5), and the share of their volume in hexes
/// at the defaults, at least (measured: 0.888): the cap is pyramids and tets, the rest swept.
const std::map<std::string, double> kHexDominant = {{"dome_plate", 0.88}};
/// The smallest minimum scaled Jacobian a model's mesh may have (0.3 unless listed): a
/// countersink's 45-degree cone slants the columns of its tapered sweep (reasoners/sweepable.h)
/// by 45 degrees next to it, and the columns beside them lean less and less: measured 0.237 at
/// the defaults, 0.173 with the smallest hole under the widest sink (hole_d 4, a cone from
/// radius 2 to 6).
const std::map<std::string, double> kMinJacobian = {{"plate_countersunk", 0.15}};

double jacobian_floor(const std::string& model) {
  const auto it = kMinJacobian.find(model);
  return it == kMinJacobian.end() ? 0.3 : it->second;
}

/// The same, and the minimum scaled Jacobian is at least the model's floor (kMinJacobian).
void require_checked_mesh(const fs::path& scad, const std::string& args = "") {
  test::TempDir dir;
  const test::MeshRun r = test::require_valid_mesh(scad, dir.path() / "run", args);
  CHECK(r.report.at("quality").at("scaled_jacobian_min").get<double>() >= jacobian_floor(scad.stem().string()));
}

}  // namespace

TEST_CASE("app/mesh: the thin-walled models mesh all-hex and pass vtmesh check", "[app][golden]") {
  for (const test::CorpusModel& cm : test::corpus()) {
    if (!kMeshable.count(cm.name)) continue;
    INFO("model " << cm.name);
    test::TempDir dir;
    const test::MeshRun r = test::require_valid_mesh(cm.scad, dir.path() / "run");
    for (const char* f : {"mesh.bdf", "interfaces.bdf", "mesh.vtu", "model.stl", "cds.sqlite", "report.json"})
      CHECK(fs::exists(dir.path() / "run" / f));
    CHECK(r.report.at("elements").at("CHEXA").get<int>() > 0);
    CHECK(r.report.at("elements").at("CTETRA").get<int>() == 0);
    CHECK(r.report.at("quality").at("scaled_jacobian_min").get<double>() >= jacobian_floor(cm.name));
    std::size_t binned = 0;
    for (const auto& n : r.report.at("quality").at("scaled_jacobian_histogram").at("counts")) binned += n.get<std::size_t>();
    CHECK(binned == r.report.at("elements").at("CHEXA").get<std::size_t>());
    std::size_t sum = 0;
    for (const auto& c : r.report.at("cells")) sum += c.at("elements").get<std::size_t>();
    CHECK(sum == r.report.at("elements").at("CHEXA").get<std::size_t>());
  }
}

TEST_CASE("app/mesh: thin-walled parts written here, not in models/, mesh all-hex too", "[app][property]") {
  // Shapes the reasoners were not tuned on: crossing ribs (an egg-crate), an I-beam, a hat
  // section, a plate with a window and a hole, a tray with a hole in its floor, a V-channel
  // (slanted walls), a bolt-circle flange, a rib standing free on a plate, two crossing
  // plates, a channel with holes through both walls.
  const std::map<std::string, std::string> parts = {
      {"egg_crate", "union() { cube([100, 100, 3]); for (i = [0:2]) translate([i * 47, 0, 1.5]) cube([3, 100, 20]);\n"
                    "  for (j = [0:2]) translate([0, j * 47, 1.5]) cube([100, 3, 20]); }\n"},
      {"i_beam", "union() { cube([200, 80, 6]); translate([0, 0, 94]) cube([200, 80, 6]);\n"
                 "  translate([0, 37.5, 3]) cube([200, 5, 94]); }\n"},
      {"hat", "union() { cube([20, 20, 3]); translate([17, 0, 0]) cube([3, 20, 30]); translate([17, 0, 27]) cube([66, 20, 3]);\n"
              "  translate([80, 0, 0]) cube([3, 20, 30]); translate([80, 0, 0]) cube([20, 20, 3]); }\n"},
      {"window", "difference() { cube([120, 80, 4]); translate([30, 20, -1]) cube([60, 40, 6]);\n"
                 "  translate([10, 10, -1]) cylinder(d = 6, h = 6, $fn = 24); }\n"},
      {"tray_hole", "difference() { cube([150, 90, 30]); translate([3, 3, 3]) cube([144, 84, 40]);\n"
                    "  translate([50, 45, -1]) cylinder(d = 20, h = 5, $fn = 32); }\n"},
      {"v_channel", "linear_extrude(height = 100) polygon([[0, 0], [60, 0], [60, 3], [45, 40], [42, 40], [57, 3],\n"
                    "  [3, 3], [18, 40], [15, 40], [0, 3]]);\n"},
      {"bolt_flange", "difference() { cube([120, 120, 6]); for (i = [0:5]) translate([60 + 45 * cos(i * 60),\n"
                      "  60 + 45 * sin(i * 60), -1]) cylinder(d = 8, h = 8, $fn = 24);\n"
                      "  translate([60, 60, -1]) cylinder(d = 40, h = 8, $fn = 48); }\n"},
      {"island_rib", "union() { cube([100, 60, 4]); translate([20, 28, 2]) cube([60, 4, 20]); }\n"},
      {"cross", "union() { translate([0, -2, 0]) cube([100, 4, 50]); translate([48, -30, 0]) cube([4, 60, 50]); }\n"},
      {"channel_holes", "difference() { cube([150, 60, 40]); translate([-1, 4, 4]) cube([152, 52, 40]);\n"
                        "  for (x = [30:30:120]) translate([x, -1, 20]) rotate([-90, 0, 0]) cylinder(d = 10, h = 62, $fn = 24); }\n"},
  };
  test::TempDir models;
  for (const auto& [name, source] : parts) {
    INFO("part " << name << ": " << source);
    const fs::path scad = models.path() / (name + ".scad");
    std::ofstream(scad) << source;
    require_checked_mesh(scad);
  }
}

TEST_CASE("app/mesh: the general models mesh hex-dominant, residual cells filled with pyramids and tets, and pass vtmesh check",
          "[app][golden]") {
  int seen = 0;
  for (const test::CorpusModel& cm : test::corpus()) {
    if (!kHexDominant.count(cm.name)) continue;
    ++seen;
    INFO("model " << cm.name);
    test::TempDir dir;
    const test::MeshRun r = test::require_valid_mesh(cm.scad, dir.path() / "run");
    const nlohmann::json& e = r.report.at("elements");
    CHECK(e.at("CHEXA").get<int>() > 0);
    CHECK(e.at("CPYRAM").get<int>() > 0);  // every hex quad the residual shares has its pyramid
    CHECK(e.at("CTETRA").get<int>() > 0);
    CHECK(r.report.at("hex_share").at("by_volume").get<double>() >= kHexDominant.at(cm.name));
    int residual = 0;
    for (const auto& c : r.report.at("cells")) {
      if (c.at("strategy") != "residual") continue;
      ++residual;
      CHECK(c.at("quality").at("tet_radius_ratio_min").get<double>() > 0);
    }
    CHECK(residual >= 1);
  }
  CHECK(seen == 1);
}

TEST_CASE("app/mesh: meshes stay valid over the parameter ranges", "[app][property]") {
  for (const test::CorpusModel& cm : test::corpus()) {
    if (!kMeshable.count(cm.name) && !kHexDominant.count(cm.name)) continue;
    for (const io::ModelParameter& p : io::read_parameters(cm.scad)) {
      if (p.group == "Hidden") continue;
      // Every number at the ends of its range and in the middle (the middle differs from the
      // default in most models); every feature switched to the other state.
      std::vector<std::string> values = test::range_samples(p);
      if (p.kind == "bool") values = {p.default_value == "true" ? "false" : "true"};
      for (const std::string& value : values) {
        INFO("model " << cm.name << " -D " << p.name << "=" << value);
        require_checked_mesh(cm.scad, "-D " + p.name + "=" + value);
      }
    }
  }
}

TEST_CASE("app/mesh: the deck reads back in meshio with the same counts", "[app][unit]") {
  test::TempDir dir;
  const test::MeshRun r = test::vtmesh_mesh(test::models_dir() / "l_bracket.scad", dir.path() / "run");
  REQUIRE(r.exit_code == 0);
  const auto py = test::run_command(test::python3() + " -c \"import meshio; m = meshio.read('" +
                                    (dir.path() / "run" / "mesh.bdf").string() +
                                    "', file_format='nastran'); print(sum(len(c.data) for c in m.cells if c.type == 'hexahedron'))\"");
  INFO(py.output);
  REQUIRE(py.exit_code == 0);
  CHECK(std::stoi(py.output.substr(py.output.find_last_of('\n', py.output.size() - 2) + 1)) ==
        r.report.at("elements").at("CHEXA").get<int>());
}

TEST_CASE("app/mesh: the decks read back in Gmsh with the same counts", "[app][unit]") {
  REQUIRE(test::has_gmsh());
  for (const char* model : {"l_bracket", "u_channel"}) {
    INFO("model " << model);
    test::TempDir dir;
    const fs::path run = dir.path() / "run";
    const test::MeshRun r = test::vtmesh_mesh(test::models_dir() / (std::string(model) + ".scad"), run);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const io::BdfDeck deck = io::read_bdf(run / "mesh.bdf");
    REQUIRE(!deck.mesh.elements.empty());
    long hexes = 0, elements = 0;
    for (const hexmesh::Element& e : deck.mesh.elements) hexes += e.type == hexmesh::ElementType::Hex8;
    for (const auto& [card, count] : r.report.at("elements").items()) elements += count.get<long>();
    CHECK(hexes == r.report.at("elements").at("CHEXA").get<long>());
    CHECK(static_cast<long>(deck.mesh.elements.size()) == elements);
    CHECK(static_cast<long>(deck.mesh.nodes.size()) == r.report.at("nodes").get<long>());

    auto gmsh = test::gmsh_counts(dir.path(), run / "mesh.bdf");
    CHECK(gmsh["exit_code"] == 0);
    CHECK(gmsh["errors"] == 0);
    CHECK(gmsh["nodes"] == r.report.at("nodes").get<long>());
    CHECK(gmsh["5"] == r.report.at("elements").at("CHEXA").get<long>());
    CHECK(gmsh["elements"] == elements);
    CHECK(gmsh["min_tag"] == static_cast<long>(deck.mesh.elements.front().id));
    CHECK(gmsh["max_tag"] == static_cast<long>(deck.mesh.elements.back().id));

    // interfaces.bdf holds every GRID; Gmsh keeps only the nodes its quads use.
    const io::BdfDeck faces = io::read_bdf(run / "interfaces.bdf");
    long quads = 0;
    std::set<std::uint32_t> used;
    for (const hexmesh::Element& e : faces.mesh.elements) {
      if (e.type != hexmesh::ElementType::Quad4) continue;
      ++quads;
      used.insert(e.nodes.begin(), e.nodes.begin() + 4);
    }
    CHECK(quads > 0);
    auto gface = test::gmsh_counts(dir.path(), run / "interfaces.bdf");
    CHECK(gface["exit_code"] == 0);
    CHECK(gface["errors"] == 0);
    CHECK(gface["3"] == quads);
    CHECK(gface["elements"] == static_cast<long>(faces.mesh.elements.size()));
    CHECK(gface["nodes"] == static_cast<long>(used.size()));
  }
}

TEST_CASE("app/mesh: a model it refuses leaves the run folder alone, and a dome no reasoner claims is filled with tets",
          "[app][unit]") {
  test::TempDir dir;
  const fs::path run = dir.path() / "run";
  // An earlier run in RUN (a user's folder would be refused before meshing: run_folder_test).
  test::TempDir models;
  std::ofstream(models.path() / "plate.scad") << "cube([20, 12, 2]);\n";
  REQUIRE(test::vtmesh_mesh(models.path() / "plate.scad", run).exit_code == 0);
  const std::string previous = test::read_bytes(run / "mesh.bdf");
  // A plate with a dome on it, at a size that would make far too many elements: refused.
  const fs::path dome = models.path() / "dome.scad";
  std::ofstream(dome) << "union() { cube([40, 40, 4]); translate([20, 20, 4]) sphere(r = 8, $fn = 16); }\n";
  const test::MeshRun refused = test::vtmesh_mesh(dome, run, "--size 0.001");
  CHECK(refused.exit_code == 1);
  CHECK_THAT(refused.output, Catch::Contains("dome.scad"));
  CHECK(test::read_bytes(run / "mesh.bdf") == previous);
  CHECK(std::distance(fs::directory_iterator(run), fs::directory_iterator()) == 8);
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);  // no leftovers
  // At its own size the dome, which no reasoner claims, is a residual cell: tets on the
  // sphere's facets, checked valid against the model's surface (§3.5).
  const test::MeshRun r = test::require_valid_mesh(dome, run);
  CHECK(r.report.at("elements").at("CTETRA").get<int>() > 0);
  bool residual = false;
  for (const auto& c : r.report.at("cells")) residual = residual || c.at("strategy") == "residual";
  CHECK(residual);
}

TEST_CASE("app/mesh: a run that passes its self-check records check_s", "[app][unit]") {
  test::TempDir dir;
  const fs::path run = dir.path() / "run";
  REQUIRE(test::vtmesh_mesh(test::models_dir() / "l_bracket.scad", run).exit_code == 0);
  const auto t = nlohmann::json::parse(std::ifstream(run / "timings.json"));
  REQUIRE(t.contains("check_s"));
  CHECK(t.at("check_s").get<double>() > 0);
  CHECK(t.at("total_s").get<double>() >= t.at("mesh_s").get<double>() + t.at("check_s").get<double>());
}


TEST_CASE("app/mesh: a part with a residual cell meshes hex-dominant: pyramids on its hex quads, tets inside (§3.5)",
          "[app][unit]") {
  test::TempDir dir;
  // A square pyramid on a plate: the plate is a thin sheet, the column of the plate under the
  // pyramid is cut off at the plate's top and swept; the pyramid is a residual cell no
  // reasoner claims (a sweep ends on a face, not at an apex).
  const fs::path scad = dir.path() / "plate_pyramid.scad";
  std::ofstream(scad) << "union() { cube([60, 40, 5]); translate([20, 10, 5]) polyhedron(points = [[0, 0, 0], [20, 0, 0], "
                         "[20, 20, 0], [0, 20, 0], [10, 10, 15]], faces = [[0, 4, 1], [1, 4, 2], [2, 4, 3], [3, 4, 0], "
                         "[0, 1, 2, 3]]); }\n";
  const test::MeshRun r = test::require_valid_mesh(scad, dir.path() / "run", "--size 2.5");
  CHECK_THAT(r.output, Catch::Contains("pyramids and tets (residual cells)"));
  const nlohmann::json& e = r.report.at("elements");
  CHECK(e.at("CHEXA").get<int>() > 0);
  CHECK(e.at("CPYRAM").get<int>() > 0);
  CHECK(e.at("CTETRA").get<int>() > 0);
  // The plate is hexes, the pyramid not: 12000 of 14000 mm3.
  CHECK(r.report.at("hex_share").at("by_volume").get<double>() == Approx(12000.0 / 14000).epsilon(1e-9));
  const nlohmann::json& cells = r.report.at("cells");
  REQUIRE(cells.size() == 3);
  CHECK(cells[0].at("strategy") == "sweep");
  CHECK(cells[1].at("strategy") == "sweep");
  CHECK(cells[2].at("strategy") == "residual");
  const nlohmann::json& quality = cells[2].at("quality");
  CHECK(quality.at("pyramids") == e.at("CPYRAM"));
  CHECK(quality.at("tets") == e.at("CTETRA"));
  CHECK(quality.at("pyramid_scaled_jacobian_min").get<double>() > 0);
  CHECK(quality.at("tet_radius_ratio_min").get<double>() > 0);
  // The same input again: the same deck, byte for byte.
  REQUIRE(test::vtmesh_mesh(scad, dir.path() / "again", "--size 2.5").exit_code == 0);
  CHECK(test::read_bytes(dir.path() / "again" / "mesh.bdf") == test::read_bytes(dir.path() / "run" / "mesh.bdf"));
}
