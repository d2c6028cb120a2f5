// SPDX-License-Identifier: AGPL-3.0-or-later
// Regressions of issue 8's random parts (tests/support/shape_generator.h) that `vtmesh mesh`
// used to end with an internal error (exit 4: its own mesh failed the self-check), one part
// per cause, as the generator printed it (`build/tests/vtmesh_shapes SEED`). Each must now
// mesh all-hex and pass `vtmesh check` against its own surface.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/external_tools.h"
#include "tests/support/mesh_runs.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

/// `vtmesh mesh` exits 0 and `vtmesh check --ref` passes on its deck with every GRID used
/// (tests/support/mesh_runs.h).
void require_valid(const std::string& name, const std::string& source) {
  INFO("part " << name << ":\n" << source);
  test::TempDir dir;
  const fs::path scad = dir.path() / (name + ".scad");
  std::ofstream(scad) << source;
  test::require_valid_mesh(scad, dir.path() / "run");
}

}  // namespace

TEST_CASE("app/conformity: cells swept along one axis past a cell swept across them get the same layers",
          "[app][property]") {
  // Seed 12000295: the plate's floor cell under the bottom pocket has its layers split at the
  // pocket's depth; the plate cells beside it (under the wall) do not touch it, but the rib
  // swept along the plate's length crosses all of them and carries its source's nodes on
  // unchanged: before, its walls over the plain cells met their evenly spaced layers without
  // sharing nodes (boundary_manifold, coincident_boundary_faces).
  require_valid("s12000295", R"(rotate([0, 90, 0])
difference() {
  union() {
    cube([77.48, 170.00, 4.47]);
    translate([71.19, 0.00, 4.47]) cube([6.29, 170.00, 43.79]);
    translate([0.00, 0.00, 4.47]) cube([77.48, 7.38, 10.68]);
    translate([62.37, 0.00, 4.47]) cube([2.59, 170.00, 23.61]);
  }
  translate([18.56, 82.06, -1.00]) cube([23.51, 55.52, 2.71]);
  translate([6.40, 58.22, -1.00]) cube([22.29, 47.69, 6.47]);
}
)");
  // Seed 11000165: the same across a rib under the plate and a wall on it.
  require_valid("s11000165", R"(rotate([-90, 0, 0])
difference() {
  union() {
    difference() {
      cube([184.74, 115.89, 6.17]);
      translate([162.83, 100.41, -1.00]) cylinder(r = 11.52, h = 8.17, $fn = 29);
    }
    translate([0.00, 24.34, 6.17]) cube([184.74, 2.53, 48.38]);
    translate([125.79, 18.89, -20.08]) cube([6.96, 97.00, 20.08]);
    translate([52.16, 99.28, 6.17]) cylinder(r = 5.50, h = 4.36, $fn = 17);
  }
  translate([52.16, 99.28, -1.00]) cylinder(r = 2.87, h = 12.53, $fn = 30);
  translate([29.76, 74.11, -1.00]) cylinder(r = 9.62, h = 8.17, $fn = 30);
  translate([58.10, 76.39, -1.00]) cube([55.71, 16.28, 3.21]);
}
)");
}

TEST_CASE("app/conformity: a paved source has no flat quad corner on a straight boundary", "[app][property]") {
  // Seed 12000197: the notch cuts the boss's floor; the paver left a quad with a corner of
  // 180 degrees at a lone coarse vertex on a facet of the hole (its sine +1e-16 in the plane,
  // accepted as positive), and the four hexes swept from it had two zero corner Jacobians.
  require_valid("s12000197", R"(rotate([0, 90, 0])
difference() {
  union() {
    cube([57.71, 155.10, 2.09]);
    translate([4.21, 0.00, 0.00]) cube([49.10, 7.00, 72.32]);
    translate([12.99, 139.18, 2.09]) cylinder(r = 9.24, h = 4.24, $fn = 25);
  }
  translate([12.99, 139.18, -1.00]) cylinder(r = 6.36, h = 8.33, $fn = 25);
  translate([15.28, 138.72, -1.00]) cube([11.08, 17.38, 4.09]);
}
)");
}

TEST_CASE("app/conformity: a concave source with four corners is paved, not mapped", "[app][property]") {
  // Seed 21000456: the boss's top is a disk notched by the rib's end, its loop turns at the
  // notch's four corners only (the facets turn less); the mesher mapped it by TFI, which
  // folded over the notch, and the sweep down through the plate had 32 of 56 hexes with a
  // non-positive corner (exit 4). A TFI with a non-positive quad is now paved instead.
  require_valid("s21000456", R"(rotate([-90, 0, 0])
union() {
  cube([158.91, 34.54, 2.59]);
  translate([0.00, 0.00, 2.59]) cube([5.61, 34.54, 9.00]);
  translate([0.00, 5.85, 2.59]) cube([116.81, 3.64, 18.66]);
  translate([116.81, 7.67, 2.59]) cylinder(r = 3.47, h = 8.99, $fn = 16);
}
)");
}

TEST_CASE("app/conformity: a face whose edges got other nodes than its twin's gets its own boundary nodes", "[app][property]") {
  // Seed 21000537: the plate's strips under the wall are swept along y; their edges across
  // the plate climb the cells swept along x beside them, whose layers differ (one steps at
  // the bottom pocket's depth 0.98, the other is divided evenly), so a strip's source edge
  // and its twin on the target carry other nodes. The mesher copied the target's mesh onto
  // the source (or swept the source onto an unmeshed target) as if they matched: the strip's
  // hexes and the next strip's met on a wall without sharing nodes (exit 4). Such a face now
  // gets the other end's quads with its own edges' nodes (cell_mesher's morph_across; paved
  // on its own only when an edge has no twin), and the sweep blends between the two ends.
  // (Paved on its own, the two ends' meshes differed once the decomposition changed.)
  require_valid("s21000537", R"(rotate([0, 90, 0])
difference() {
  union() {
    cube([167.56, 82.82, 3.10]);
    translate([0.00, 30.24, 2.60]) cube([167.56, 2.60, 76.58]);
    translate([0.00, 74.95, 3.10]) cube([167.56, 7.87, 61.52]);
    translate([90.37, 0.00, 3.10]) cube([7.41, 82.82, 24.22]);
  }
  translate([16.77, 7.46, -1.00]) cube([21.70, 16.99, 5.10]);
  translate([85.50, 60.87, -1.00]) cube([9.74, 16.77, 1.98]);
  translate([73.32, 31.44, -1.00]) cube([19.80, 23.53, 5.10]);
}
)");
}

TEST_CASE("app/conformity: a face with a vertex its twin across the sweep lacks is not a copy", "[app][property]") {
  // Seed 21000591: the wall's strip beside the end rib is a chain of three cells swept along
  // -x; the first one's source has vertices on its edge along the wall's face (where the rib
  // and a plate cell meet it) that the faces down the chain lack. Each face was meshed as a
  // copy of the next one's mesh, which has no node at those vertices, and the rib's hexes met
  // the wall's without sharing nodes (exit 4). A copy must now meet every node of the face's
  // edges, else the face is meshed on its own.
  require_valid("s21000591", R"(rotate([-90, 0, 0])
union() {
  cube([119.89, 37.22, 5.93]);
  translate([0.00, 29.06, 5.93]) cube([119.89, 4.41, 76.04]);
  translate([117.23, 0.00, 5.93]) cube([2.66, 31.27, 18.05]);
  translate([0.00, 5.90, 5.93]) cube([119.89, 6.25, 22.68]);
  translate([97.99, 0.00, 5.93]) cube([7.87, 37.22, 18.64]);
  translate([12.71, 10.54, 5.93]) cube([5.88, 18.52, 66.12]);
  translate([110.85, 29.06, 5.93]) rotate([90, 0, 90]) linear_extrude(height = 5.35) polygon([[2.21, 17.35], [0.00, 17.35], [-21.70, 0.00], [-21.70, -2.21], [2.21, -2.21]]);
}
)");
}

TEST_CASE("app/conformity: no cut leaves a face whose loop runs along a line and back", "[app][property]") {
  // Seed 21000863: the cross rib sinks 0.05 into the plate and ends 0.41 over the rib below
  // it; the cut left the plate cell between them a top face whose loop runs out along the
  // rib's foot and back (its edges were not split where the foot's piece was split off), and
  // its sweep met the rib's hexes without sharing nodes (exit 4). reasoners/plan_check.h
  // left that cell residual in the sheets' sequence, and the layers-first fallback meshed the
  // part. Such a face comes from a cut through a corner of the face that runs on along the
  // edge there (here the prism reasoner's, seed 101000517 a thin sheet's lateral edge):
  // split_or_refuse now refuses a cut through a vertex of the face, and the sheets' sequence
  // makes no such face.
  test::TempDir dir;
  const fs::path scad = dir.path() / "s21000863.scad";
  const std::string source = R"(union() {
  difference() {
    cube([140.98, 120.97, 5.63]);
    translate([92.30, -1.00, -1.00]) cube([26.51, 8.66, 7.63]);
  }
  translate([123.57, 0.00, 5.63]) cube([3.52, 120.97, 22.66]);
  translate([37.98, 32.93, 5.58]) cube([41.76, 4.21, 17.41]);
  translate([31.32, 0.00, -20.04]) cube([7.07, 120.97, 20.04]);
}
)";
  std::ofstream(scad) << source;
  const auto sheets = test::run_command(q(test::vtmesh_binary()) + " decompose " + q(scad) +
                                        " --reasoners thin-sheet,sweepable,prism,layers");
  INFO(sheets.output);
  CHECK(sheets.exit_code == 0);
  CHECK(sheets.output.find("its loop runs along a line and back") == std::string::npos);
  CHECK(sheets.output.find("passes through its vertex") != std::string::npos);
  require_valid("s21000863", source);
}

TEST_CASE("app/conformity: a lateral edge through a corner of its side face is refused", "[app][property]") {
  // Seed 101000517: the rib sinks 0.1 into the plate beside the wall's foot, so the plate's top
  // beside the wall is an L. The thin sheet cutting the plate under the wall off made its
  // lateral edge on that top as one cut through the L's inner corner and on along the edge
  // from it: the piece cut off had a loop that runs out along that edge and back, and its
  // cell was left residual. split_or_refuse now refuses that cut, and the other pairs and
  // reasoners decompose the part.
  require_valid("s101000517", R"(rotate([-90, 0, 0])
union() {
  cube([73.92, 33.68, 7.36]);
  translate([0.00, 1.62, -22.94]) cube([2.48, 32.06, 53.62]);
  translate([0.00, 2.19, 7.26]) cube([73.92, 5.88, 20.81]);
  translate([2.48, 16.67, 7.36]) cube([6.07, 4.58, 7.40]);
}
)");
}

TEST_CASE("app/conformity: a small triangular source gets six nodes, not four", "[app][property]") {
  // Seed 21001007: the top pocket's corner, the bottom pocket and the rectangular hole leave
  // a triangle 0.6 wide on the plate's underside, the source of a prism cell. The recipe gave
  // its loop 2 + 1 + 1 nodes, which are no convex quad, at every size (exit 4); a paved loop
  // that does not turn at four corners now gets at least six.
  require_valid("s21001007", R"(difference() {
  union() {
    cube([139.55, 74.61, 7.10]);
    translate([0.00, 0.00, -15.37]) cube([139.55, 3.45, 76.21]);
    translate([-3.33, -3.33, -10.72]) cube([3.33, 81.27, 72.26]);
    translate([89.63, 26.58, -9.78]) cylinder(r = 9.88, h = 9.78, $fn = 25);
  }
  translate([89.63, 26.58, -10.78]) cylinder(r = 7.53, h = 18.88, $fn = 25);
  translate([86.72, 23.78, -1.00]) cube([25.57, 5.60, 9.10]);
  translate([82.50, 19.20, 4.52]) cube([23.56, 9.16, 3.58]);
  translate([73.71, 26.77, -1.00]) cube([31.84, 19.38, 4.13]);
}
)");
}

TEST_CASE("app/conformity: overlapping cells are refused with their region, not meshed", "[app][property]") {
  // Seed 11000974: the rib under the plate ends 0.19 inside the wall's foot; the prism
  // reasoner's cuts left a strip held by two cells at once (a face shared by them with both on
  // one side). Meshed, its faces were in four hexes (face_multiplicity, exit 4); now the
  // overlapping cells are residual and the part is refused (exit 1) naming them. The sheets'
  // sequence alone (no fallback) shows it; by default the columns-first decomposition that
  // follows meshes the part, checked valid.
  test::TempDir dir;
  const fs::path scad = dir.path() / "s11000974.scad", run = dir.path() / "run";
  std::ofstream(scad) << R"(rotate([-90, 0, 0])
union() {
  cube([59.99, 50.43, 5.78]);
  translate([54.46, 0.66, 5.78]) cube([5.53, 42.62, 72.79]);
  translate([0.00, 27.98, -6.39]) cube([54.65, 7.28, 6.39]);
}
)";
  const auto mesh = test::run_command(q(test::vtmesh_binary()) + " mesh " + q(scad) + " -o " + q(run) +
                                      " --reasoners thin-sheet,sweepable,prism,layers");
  INFO(mesh.output);
  CHECK(mesh.exit_code == 1);
  CHECK(mesh.output.find("residual cell") != std::string::npos);
  CHECK(mesh.output.find("box (54.46, 0, -35.26) .. (54.65, 5.78, -27.98)") != std::string::npos);
  CHECK(!fs::exists(run));
  const auto fallback = test::run_command(q(test::vtmesh_binary()) + " mesh " + q(scad) + " -o " + q(run));
  INFO(fallback.output);
  REQUIRE(fallback.exit_code == 0);
  const auto report = nlohmann::json::parse(test::read_bytes(run / "report.json"));
  CHECK(report["reasoners"] == nlohmann::json({"columns", "thin-sheet", "sweepable", "prism", "long-slender"}));
  const auto check = test::run_command(q(test::vtmesh_binary()) + " check " + q(run / "mesh.bdf") + " --ref " + q(run / "model.stl"));
  INFO(check.output);
  CHECK(check.exit_code == 0);
}

TEST_CASE("app/conformity: a boss's narrow top around its hole is meshed as rows", "[app][property]") {
  // Seed 11000952: the boss top, an annulus 1.66 wide of 16 facets around a hole of 16, is
  // the source of the cell swept down through the plate; the paver folded a quad at every
  // size (exit 4); ring_quad meshes it.
  require_valid("s11000952", R"(rotate([-90, 0, 0])
difference() {
  union() {
    cube([49.95, 39.68, 7.65]);
    translate([16.47, 19.98, 7.65]) cylinder(r = 7.62, h = 14.88, $fn = 16);
  }
  translate([16.47, 19.98, -1.00]) cylinder(r = 5.96, h = 24.53, $fn = 16);
}
)");
}

TEST_CASE("app/conformity: a gusset against a wall a rounding away is glued in the model too", "[app][property]") {
  // Seed 12000133: the second gusset starts at y = 41.45, the wall it leans on ends at
  // 34.55 + 6.90, an ulp short. The mesh glued them; the model's surface (the self-check's
  // reference) held the contact twice, 1.7 % more area than the mesh's boundary (exit 4).
  require_valid("s12000133", R"(rotate([-90, 0, 0])
union() {
  cube([62.22, 72.69, 6.74]);
  translate([0.00, 0.00, 0.00]) cube([6.69, 72.69, 35.88]);
  translate([0.00, 34.55, 6.74]) cube([62.22, 6.90, 56.28]);
  translate([36.08, 34.55, 6.74]) rotate([90, 0, 90]) linear_extrude(height = 3.74) polygon([[3.37, 36.86], [0.00, 36.86], [-29.40, 0.00], [-29.40, -3.37], [3.37, -3.37]]);
  translate([17.59, 41.45, 6.74]) rotate([90, 0, 90]) linear_extrude(height = 7.17) polygon([[0.00, 0.00], [14.43, 0.00], [0.00, 28.30]]);
}
)");
}
TEST_CASE("app/conformity: the three parts of issue 8 mesh all-hex and pass check against their surface", "[app][property]") {
  // 1: a rib running into an end wall; 2: a rib and a blind pocket apart from it; 3: a through
  // hole that cuts the edge of a blind pocket (the top face's cut runs from the hole's ring
  // back to it, closing off the piece beside the hole).
  const std::vector<std::string> parts = {
      "union() { cube([185.82,53.21,5.64]); translate([0,13.53,5.63]) cube([185.82,3.94,32.87]); cube([5.64,53.21,55.61]); }",
      "difference() { union() { cube([99,77,5]); translate([48,0,4.99]) cube([4,77,10]); } translate([70,24,-1]) cube([12,23,3.5]); }",
      "difference() { cube([190.66,57,4.52]); translate([28.63,13.59,-1]) cube([12.59,23.28,3.26]); "
      "translate([43.77,29.67,-1]) cylinder(r=4.49,h=6.52,$fn=24); }"};
  for (std::size_t i = 0; i < parts.size(); ++i) {
    test::TempDir dir;
    const fs::path scad = dir.path() / ("part" + std::to_string(i + 1) + ".scad"), run = dir.path() / "run";
    std::ofstream(scad) << parts[i] << "\n";
    const auto mesh = test::run_command(q(test::vtmesh_binary()) + " mesh " + q(scad) + " -o " + q(run));
    INFO("part " << i + 1 << ": " << mesh.output);
    REQUIRE(mesh.exit_code == 0);
    const auto check = test::run_command(q(test::vtmesh_binary()) + " check " + q(run / "mesh.bdf") + " --ref " +
                                         q(run / "model.stl") + " --json " + q(dir.path() / "check.json"));
    INFO(check.output);
    CHECK(check.exit_code == 0);
    const auto j = nlohmann::json::parse(test::read_bytes(dir.path() / "check.json"));
    CHECK(j["elements"]["CHEXA"].get<int>() > 0);
    int all = 0;
    for (const auto& [kind, n] : j["elements"].items()) all += n.get<int>();
    CHECK(all == j["elements"]["CHEXA"].get<int>());
  }
}

TEST_CASE("app/conformity: an edge of a wall across a sweep carries the source's nodes moved", "[app][property]") {
  // The sweep by translation puts each layer's nodes at the source's moved; a wall split
  // along the sweep (where two cells beyond it meet) has an edge across it at such a layer,
  // and the wall's TFI and the faces beyond meet the layer only if that edge carries the
  // same nodes. Before, it was divided evenly: a crack (coincident_boundary_faces).
  // Seed 61001092: the prism over the bottom pocket, its floor split at the pocket's sides
  // into the targets of the two columns below; the source's edge there is a chain of two.
  require_valid("s61001092", R"(difference() {
  union() {
    cube([34.53, 62.54, 5.64]);
    translate([0.00, 0.00, -16.74]) cube([25.97, 6.03, 63.31]);
    translate([0.00, 56.09, 0.00]) cube([34.53, 6.45, 76.06]);
    translate([4.95, 6.03, 5.64]) rotate([90, 0, 90]) linear_extrude(height = 7.59) polygon([[-2.82, -2.82], [24.66, -2.82], [24.66, 0.00], [0.00, 34.98], [-2.82, 34.98]]);
  }
  translate([23.91, 32.20, 3.13]) cube([6.00, 19.13, 3.51]);
  translate([18.02, 16.18, -1.00]) cube([8.26, 16.02, 3.36]);
}
)");
  // Seed 61000230: the same, the edge across and its twin on the source one edge each.
  require_valid("s61000230", R"(difference() {
  union() {
    cube([48.30, 181.84, 4.74]);
    translate([31.10, 43.91, 4.74]) cube([5.80, 57.45, 21.58]);
  }
  translate([3.34, 111.22, -1.00]) cube([8.98, 8.29, 6.74]);
  translate([36.90, 17.34, 2.81]) cube([7.26, 40.33, 2.93]);
  translate([29.34, 121.64, -1.00]) cube([15.97, 34.89, 6.74]);
}
)");
  // Seed 61000788: the same on a part with a wall, three ribs and a top pocket.
  require_valid("s61000788", R"(difference() {
  union() {
    cube([109.40, 116.69, 7.21]);
    translate([105.87, 33.13, 7.21]) cube([3.53, 83.56, 72.39]);
    translate([0.00, 0.00, 0.00]) cube([4.06, 116.69, 68.10]);
    translate([0.00, 62.01, 7.21]) cube([53.75, 5.14, 14.92]);
    translate([40.61, 0.00, -6.31]) cube([4.10, 116.69, 6.31]);
    translate([0.00, 16.27, 7.21]) cube([109.40, 6.64, 16.34]);
  }
  translate([78.14, 29.04, 4.13]) cube([27.73, 33.92, 4.08]);
}
)");
}

TEST_CASE("app/conformity: the recipe ties an edge across a sweep to its twin on the source", "[app][property]") {
  // Seed 61000200: the plate cell beside the through pocket is swept along the plate, through
  // the rib on it; its source's edge under the rib and the rib's feet across the sweep are
  // split at the same point, but the recipe only tied the sums of a wall's bottom and top
  // (2+3 divisions on the source, 3+2 across): the rib's walls missed the layer's nodes.
  require_valid("s61000200", R"(rotate([0, 90, 0])
difference() {
  union() {
    cube([89.81, 70.85, 6.45]);
    translate([0.00, 41.41, 6.45]) cube([89.81, 4.30, 71.45]);
    translate([18.91, 0.00, 6.44]) cube([2.54, 70.85, 6.35]);
    translate([0.00, 4.60, 6.45]) cube([89.81, 4.29, 23.70]);
    translate([84.26, 41.41, 6.45]) rotate([90, 0, 90]) linear_extrude(height = 3.14) polygon([[2.15, 21.36], [0.00, 21.36], [-20.02, 0.00], [-20.02, -2.15], [2.15, -2.15]]);
  }
  translate([25.35, 14.34, -1.00]) cube([21.76, 18.06, 8.45]);
}
)");
}

TEST_CASE("app/conformity: a hole's side cut at two levels through other points still twins across the sweep",
          "[app][property]") {
  // Seed 71001055: the round hole lies across the wall's side plane, and the plate's layer
  // cut at the pocket's depth splits the hole's side at other facet points than the plate's
  // top: the hole's edge on the cut is the top's edge with a corner cut by 1e-4, its
  // arc-length midpoint 1.4e-6 off, and the twins across the sweep (matched at 1e-9 of the
  // part's size) missed it. The target could then not be morphed from the source and was
  // paved apart: 1077 source quads, 1071 target quads (exit 4).
  require_valid("s71001055", R"(rotate([-90, 0, 0])
difference() {
  union() {
    cube([176.72, 129.10, 2.41]);
    translate([98.96, 0.00, -56.01]) cube([7.46, 129.10, 56.01]);
    translate([106.42, 64.55, -16.62]) cylinder(r = 7.47, h = 16.62, $fn = 27);
  }
  translate([106.42, 57.08, -1.00]) cylinder(r = 3.89, h = 4.41, $fn = 28);
  translate([32.89, 14.49, -1.00]) cube([35.91, 37.46, 2.08]);
}
)");
  // Seed 71001152: the same with the round hole under the wall's foot, cut at the bottom
  // pocket's depth; once twinned, two more faults showed: the boss hole's ring, one closed
  // edge, was twinned in the wrong sense (its ends say nothing), and the plate cell whose
  // source was paved first kept its translation sweep after its target was morphed apart (a
  // crack on the target).
  require_valid("s71001152", R"(rotate([0, 90, 0])
difference() {
  union() {
    difference() {
      cube([41.77, 190.38, 4.39]);
      translate([1.81, 138.19, -1.00]) cube([10.66, 14.16, 2.42]);
    }
    translate([7.14, 53.52, 4.39]) cube([2.19, 136.86, 21.06]);
    translate([0.00, 27.78, 4.26]) cube([41.77, 2.68, 15.79]);
    translate([27.41, 92.62, 4.39]) cylinder(r = 8.15, h = 18.51, $fn = 26);
  }
  translate([27.41, 92.62, -1.00]) cylinder(r = 5.48, h = 24.90, $fn = 26);
  translate([14.54, 106.28, -1.00]) cylinder(r = 5.78, h = 6.39, $fn = 26);
}
)");
}

TEST_CASE("app/conformity: faceted curves tied by equalities get one multiplier of their facets", "[app][property]") {
  // Seed 71000732: a paved loop of polygonal edges only, short of 6 nodes, had its edges
  // doubled (at_least_six) while the same curves' twins across the walls kept their facet
  // counts (4 against 2: "the hard goals differ but the curves must be equal"); now every
  // curve tied to them takes the same multiplier (reasoners/interval_facets.h).
  require_valid("s71000732", R"(rotate([0, 90, 0])
difference() {
  union() {
    difference() {
      cube([61.16, 132.95, 7.41]);
      translate([42.27, 116.83, -1.00]) cylinder(r = 2.44, h = 9.41, $fn = 31);
    }
    translate([6.17, 2.49, 7.41]) cube([2.00, 130.46, 23.18]);
    translate([42.27, 121.36, 7.41]) cylinder(r = 10.14, h = 8.69, $fn = 21);
    translate([42.27, 111.22, -18.54]) cylinder(r = 5.61, h = 18.54, $fn = 25);
  }
  translate([42.27, 121.36, -1.00]) cylinder(r = 4.66, h = 18.10, $fn = 21);
}
)");
}

TEST_CASE("app/conformity: paved loops that the equalities make odd together double their arcs", "[app][property]") {
  // Seed 83000456: a boss of 17 facets under a rib, a rectangular hole beside it. No loop of
  // faceted curves alone is odd, but the paved loops whose straight edges the walls tie to
  // the boss's arcs cannot all be even with k = 1 ("these loops cannot all have an even
  // number of divisions"); the parity elimination of reasoners/interval_facets.h doubles them.
  require_valid("s83000456", R"(difference() {
  union() {
    cube([192.11, 69.87, 7.34]);
    translate([126.44, 15.46, 7.34]) cube([2.08, 54.41, 14.52]);
    translate([127.48, 15.46, -11.07]) cylinder(r = 9.02, h = 11.07, $fn = 17);
  }
  translate([139.77, 30.08, -1.00]) cube([17.82, 15.81, 9.34]);
}
)");
}

TEST_CASE("app/conformity: a level section whose rings do not nest is refused, not an internal error", "[app][property]") {
  // Seed 83000365: in the sheets-first sequence a layered cell's section chained into an
  // outer ring crossing itself, so a hole ring's nearest enclosing ring was a hole (map::at,
  // exit 4). The cut is refused now, and the columns-first sequence meshes the part.
  require_valid("s83000365", R"(rotate([-90, 0, 0])
difference() {
  union() {
    cube([125.89, 108.10, 4.59]);
    translate([74.06, 101.33, 0.00]) cube([20.09, 6.77, 45.08]);
    translate([87.61, 48.65, 4.59]) cylinder(r = 6.61, h = 13.76, $fn = 18);
  }
  translate([14.59, 63.93, -1.00]) cylinder(r = 9.01, h = 6.59, $fn = 28);
  translate([87.61, 55.26, -1.00]) cylinder(r = 2.89, h = 6.59, $fn = 19);
  translate([86.72, 32.55, 2.98]) cube([15.00, 32.20, 2.61]);
}
)");
}

TEST_CASE("app/conformity: a sweep's ends are split at the same point inside a facet", "[app][property]") {
  // Seed 71000785: two overlapping bosses; the taller one's rim is split inside two facets
  // where the other's rim crosses it, at one end of its upper sweep only: the sweep ends'
  // matching copied a vertex onto a faceted curve only at a corner, so that end's ring kept
  // 16 facets against 6 + 10 + 2 and the boss's wall could not have as many divisions at its
  // bottom as at its top.
  require_valid("s71000785", R"(rotate([-90, 0, 0])
difference() {
  union() {
    cube([49.81, 199.90, 2.29]);
    translate([35.36, 31.79, 2.29]) cylinder(r = 8.77, h = 19.23, $fn = 16);
    translate([35.36, 23.02, 2.29]) cylinder(r = 9.27, h = 11.96, $fn = 20);
  }
  translate([35.36, 31.79, -1.00]) cylinder(r = 1.00, h = 23.52, $fn = 30);
}
)");
}

TEST_CASE("app/conformity: a sweep's ends share the vertices at its reversed edges", "[app][property]") {
  // Seed 71000805: the sweep ends' matching read a face's vertices as its edges' stored
  // starts; where a loop turns from a forward edge to a reversed one the vertex between them
  // was never read, so it was not copied to the other end of the sweep: the boss's rim was
  // split where the rib meets it on one level only (2 + 9 + 5 facets against 3 + 2 + 2 + 3 + 7).
  require_valid("s71000805", R"(difference() {
  union() {
    cube([120.91, 153.30, 3.53]);
    translate([0.00, 64.53, 3.53]) cube([120.91, 2.01, 7.77]);
    translate([110.98, 64.53, 3.51]) cube([2.84, 37.36, 12.60]);
    translate([0.00, 52.95, 3.53]) cube([91.79, 7.12, 5.49]);
    translate([45.90, 60.07, 3.53]) cylinder(r = 11.00, h = 7.24, $fn = 22);
  }
  translate([81.27, 45.51, -1.00]) cube([21.04, 28.71, 5.53]);
}
)");
}

TEST_CASE("app/conformity: a cutting piece tied to no face of its cell cuts nothing", "[app][property]") {
  // Seed 91001092: three walls and a rib on a plate with two holes. A sheet was found to
  // separate a cell although one of its pieces shared no edge with the cell's faces (nor
  // with a piece that did), and split_body then had nothing to orient that piece by ("a
  // cutting piece touches no face of body 42 and no other piece", exit 4). split_body's
  // sides now count such a sheet as separating nothing.
  require_valid("s91001092", R"(rotate([-90, 0, 0])
difference() {
  union() {
    difference() {
      cube([170.80, 63.34, 7.86]);
      translate([121.17, 38.18, -1.00]) cube([20.06, 7.53, 9.86]);
    }
    translate([3.03, 20.05, 7.86]) cube([6.10, 43.29, 39.22]);
    translate([0.00, 39.79, 7.72]) cube([120.44, 2.00, 35.95]);
    translate([0.00, 45.47, 7.86]) cube([170.80, 5.94, 30.38]);
    translate([15.69, 0.00, 7.86]) cube([5.67, 63.34, 19.03]);
  }
  translate([95.18, 19.57, -1.00]) cylinder(r = 9.00, h = 9.86, $fn = 28);
}
)");
}

TEST_CASE("app/conformity: a lateral cut along a side face's boundary is refused, not made", "[app][property]") {
  // Seed 97000353: two walls, two ribs and two notches. It was refused (a residual cell)
  // until split_or_refuse refused a cut whose middle lies on the face's boundary: such a cut
  // runs along boundary edges and cuts off a face of no area (seed 91000284: a prism pair's
  // lateral edge, after which the cells round it came out flat).
  require_valid("s97000353", R"(rotate([0, 90, 0])
union() {
  difference() {
    cube([56.29, 69.64, 6.98]);
    translate([48.32, 6.17, -1.00]) cube([8.97, 5.87, 8.98]);
    translate([34.76, -1.00, -1.00]) cube([6.15, 15.32, 8.98]);
  }
  translate([32.21, 63.82, -11.67]) cube([22.24, 5.82, 62.93]);
  translate([19.13, 0.00, 6.98]) cube([6.41, 69.64, 19.41]);
  translate([38.31, 0.00, 6.98]) cube([3.91, 44.52, 20.90]);
  translate([5.69, 33.72, 6.98]) cube([6.03, 33.01, 11.24]);
}
)");
}

TEST_CASE("app/conformity: a prism pair's rings get every vertex of both faces, at reversed edges too", "[app][property]") {
  // Seed 97000517: a wall, a rib and a boss standing against the rib. The thin-sheet pairs
  // put the faces' vertices back on the overlap's rings; they were read from each edge's
  // stored start, so a vertex between a forward and a reversed edge of a loop was missed
  // (the part was refused with a residual cell). Read by oriented edge (AnalysisTopology::start_of) now.
  require_valid("s97000517", R"(rotate([-90, 0, 0])
difference() {
  union() {
    cube([59.58, 112.57, 5.91]);
    translate([54.48, 0.00, 5.91]) cube([5.10, 112.57, 66.28]);
    translate([9.08, 0.00, 5.91]) cube([3.45, 112.57, 14.04]);
    translate([12.53, 56.28, 5.91]) cylinder(r = 7.50, h = 16.64, $fn = 28);
  }
  translate([20.03, 56.28, -1.00]) cylinder(r = 2.49, h = 7.91, $fn = 23);
}
)");
}

TEST_CASE("app/conformity: a boss centred on a rib's side face and a notch biting into a wall's foot mesh", "[app][property]") {
  // Seed 101000460: the level at the rib's top met the boss's wall where its arc's middle lay
  // on a facet's vertex; the wall test (a ray up from the arc) missed the rim there and the
  // section lacked that arc (layers' inside_unrolled). Seed 101000931: a lateral cut ran up a
  // notch's edge and on through the plate's bottom face, leaving a loop that runs back along
  // itself (split_or_refuse refuses a cut through a vertex of its face now). Both were
  // refused with residual cells ("the section has 1 edges at vertex ...").
  require_valid("s101000460", R"(rotate([-90, 0, 0])
union() {
  cube([108.60, 178.39, 2.61]);
  translate([31.81, 82.44, 2.61]) cube([2.82, 14.99, 13.94]);
  translate([0.00, 156.24, 2.61]) cube([108.60, 5.31, 4.30]);
  translate([34.63, 89.94, 2.61]) cylinder(r = 3.81, h = 16.69, $fn = 29);
}
)");
  require_valid("s101000931", R"(rotate([-90, 0, 0])
difference() {
  union() {
    cube([148.77, 56.92, 7.59]);
    translate([0.00, 33.30, 7.59]) cube([148.77, 2.65, 20.35]);
  }
  translate([-1.00, 27.67, -1.00]) cube([28.92, 6.68, 9.59]);
}
)");
}

TEST_CASE("app/conformity: a sweep's ends are twinned where a split put a vertex off the exact image", "[app][property]") {
  // Seed 107001222: a bottom pocket that a round hole cuts into. The columns cut the slab
  // above the pocket's floor; the floor's vertex where the pocket's edge meets the hole was
  // copied onto the top face's hole edge by split_edge, which takes the closest point of that
  // polyline: the top's arc passes through other facet points, so the vertex lay 1.5e-5 off
  // the floor vertex's exact image. The sweep's end edges were not twinned (ends matched
  // within the mesher's tolerance only), the top was paved apart from the floor, and the
  // sweep between two different meshes was an internal error (exit 4). Ends now match within
  // the slack the midpoints had (Translator::translated_edges).
  require_valid("s107001222", R"(rotate([0, 90, 0])
difference() {
  union() {
    difference() {
      cube([50.99, 69.55, 2.34]);
      translate([27.43, -1.00, -1.00]) cube([10.57, 8.95, 4.34]);
    }
    translate([15.05, 22.39, 1.93]) cube([35.94, 2.37, 8.40]);
    translate([33.02, 22.39, 2.34]) cylinder(r = 4.51, h = 14.87, $fn = 27);
  }
  translate([16.97, 35.32, -1.00]) cylinder(r = 7.14, h = 4.34, $fn = 30);
  translate([3.14, 35.89, -1.00]) cube([11.96, 18.76, 1.90]);
}
)");
}
