// SPDX-License-Identifier: AGPL-3.0-or-later
// Issue 10's acceptance parts end to end through the CLI: sixteen general parts (not in models/),
// each meshed by `vtmesh mesh` and accepted by `vtmesh check --ref` against its own surface
// with every GRID used, no inverted element and no hex-tet interface without a pyramid; its
// share of the volume in hexes at least the part's floor; its residual cells (pyramids and
// tets, §3.5) at most the part's bound, and where it has some, their share of the volume that
// of the region no reasoner has a strategy for.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/mesh_runs.h"
#include "tests/support/test_paths.h"

using namespace vtm;
namespace fs = std::filesystem;

namespace {

struct Part {
  const char* name;
  const char* scad;
  double hex_floor;       // report.json hex_share.by_volume, at least
  int residual_max;       // cells with strategy "residual", at most
  double residual_share;  // 1 - by_volume when residual_max > 0: the region no reasoner has a strategy for
};

/// The parts, their floors and bounds. The floors of bosses_both, fillet_bracket, rib_boss (0.90),
/// truss (0.95) and shaft (0.70) are issue 10's; the others are the shares measured (at 76aaab9,
/// and since the tapered sweeps of reasoners/sweepable.h: the cone boss, the countersinks, the
/// drafted boss and the tapered tube all hexes) rounded down a little. The residual bounds are
/// the counts measured: 0 where every cell has a strategy.
std::vector<Part> parts() {
  return {
      {"bosses_both", R"(// plate 120x80x5 with two bosses on top and two below
$fn=32;
union(){
  cube([120,80,5]);
  translate([30,40,4]) cylinder(d=14,h=11);
  translate([90,40,4]) cylinder(d=14,h=11);
  translate([30,40,-10]) cylinder(d=14,h=11);
  translate([90,40,-10]) cylinder(d=14,h=11);
}
)",
       0.90, 0, 0},
      {"fillet_bracket", R"(// L-bracket with an inner fillet r=8, width 40 along y
$fn=32; t=5; r=8;
difference(){
  union(){
    cube([100,40,t]);
    cube([t,40,80]);
    translate([t-0.01,0,t-0.01]) cube([r,40,r]);
  }
  translate([t+r,-1,t+r]) rotate([-90,0,0]) cylinder(r=r,h=42);
}
)",
       0.90, 0, 0},
      {"rib_boss", R"(// rib (I-section) with a boss on the web's side
$fn=32;
union(){
  cube([200,40,5]);
  translate([0,18,0]) cube([200,4,80]);
  translate([0,0,75]) cube([200,40,5]);
  translate([100,21,40]) rotate([-90,0,0]) cylinder(d=16,h=10);
}
)",
       0.90, 0, 0},
      {"boss_slot", R"(// bracket: a plate whose end is rounded, a boss on the rounded end, and a slot
$fn=32;
difference(){
  union(){
    cube([100,50,6]);
    translate([100,25,0]) cylinder(r=25,h=6);
    translate([100,25,5]) cylinder(r=14,h=15);
  }
  translate([100,25,-1]) cylinder(r=6,h=30);
  union(){ translate([30,25,-1]) cylinder(r=5,h=8); translate([30,20,-1]) cube([30,10,8]); translate([60,25,-1]) cylinder(r=5,h=8); }
}
)",
       0.99, 0, 0},
      {"truss", R"(// truss-like frame of long slender square bars: two chords and verticals
b=6;
union(){
  cube([300,b,b]);
  translate([0,0,60]) cube([300,b,b]);
  for (x=[0:60:300-b]) translate([x,0,0]) cube([b,b,60+b]);
}
)",
       0.95, 0, 0},
      {"countersunk", R"(// block 60x40x8 with a through hole d=6 countersunk to d=12 at its top
$fn=32;
difference(){
  cube([60,40,8]);
  translate([30,20,-1]) cylinder(d=6,h=10);
  translate([30,20,8-3+0.001]) cylinder(d1=6,d2=12+0.002,h=3);
}
)",
       0.99, 0, 0},
      {"shaft", R"(// stepped shaft: cylinders d=20, 14 and 8 stacked along z
$fn=32;
union(){ cylinder(d=20,h=30); translate([0,0,29]) cylinder(d=14,h=41); translate([0,0,69]) cylinder(d=8,h=21);}
)",
       0.70, 0, 0},
      {"void_box", R"(// box 40x30x20 with a closed inner void 20x14x8
difference(){ cube([40,30,20]); translate([10,8,6]) cube([20,14,8]); }
)",
       0.99, 0, 0},
      // sphere: no reasoner has a strategy for a ball; the whole of it is residual.
      {"sphere", R"(// ball r=10
$fn=32; sphere(r=10);
)",
       0.0, 1, 1.0},
      {"tube", R"(// tube: outer r=12, inner r=8, length 40
$fn=32; difference(){ cylinder(r=12,h=40); translate([0,0,-1]) cylinder(r=8,h=42);}
)",
       0.99, 0, 0},
      {"cone_boss", R"(// plate with a drafted boss (cone frustum)
$fn=32; union(){ cube([80,60,5]); translate([40,30,4]) cylinder(r1=10,r2=7,h=12); }
)",
       0.99, 0, 0},
      {"draft_boss", R"(// plate with a square boss drafted to 0.7 of its foot (slanted planar walls)
union(){ cube([80,60,5]); translate([40,30,4]) linear_extrude(height=12, scale=0.7) square([20,16], center=true); }
)",
       0.99, 0, 0},
      {"tapered_tube", R"(// tube tapered outside (r 14 to 11), straight inside (r 7)
$fn=32; difference(){ cylinder(r1=14, r2=11, h=30); translate([0,0,-1]) cylinder(r=7,h=32);}
)",
       0.99, 0, 0},
      {"warren_truss", R"(// Warren truss in the x-z plane: chords and diagonals 6x6, clipped to the truss's box
b=6; L=240; H=60; n=4; p=L/n; d=sqrt((p/2)*(p/2)+H*H); a=atan2(H,p/2);
intersection(){
  union(){
    cube([L,b,b]);
    translate([0,0,H]) cube([L,b,b]);
    for (i=[0:n-1]) {
      translate([i*p+b/2,-1,b/2]) rotate([0,-a,0]) translate([-b,0,-b/2]) cube([d+2*b,b+2,b]);
      translate([i*p+p-b/2,-1,b/2]) rotate([0,-(180-a),0]) translate([-b,0,-b/2]) cube([d+2*b,b+2,b]);
    }
  }
  cube([L,b,H+b]);
}
)",
       0.99, 0, 0},
      {"csk_two", R"(// bar 80x30x10 with two holes d=8 countersunk to d=16
$fn=24;
difference(){
  cube([80,30,10]);
  for (x=[20,60]) { translate([x,15,-1]) cylinder(d=8,h=12); translate([x,15,10-4+0.001]) cylinder(d1=8,d2=16+0.002,h=4); }
}
)",
       0.99, 0, 0},
      {"flange_pipe", R"(// pipe with a flange: revolved-type part
$fn=32; difference(){ union(){ cylinder(r=10,h=50); cylinder(r=20,h=6);} translate([0,0,-1]) cylinder(r=6,h=52);}
)",
       0.99, 0, 0},
  };
}

}  // namespace

TEST_CASE("app/general parts: issue 10's parts mesh valid, hex-dominant, residual cells only where no reasoner has a strategy",
          "[app][property]") {
  for (const Part& part : parts()) {
    DYNAMIC_SECTION("part " << part.name) {
      INFO(part.scad);
      test::TempDir dir;
      const fs::path scad = dir.path() / (std::string(part.name) + ".scad");
      std::ofstream(scad) << part.scad;
      const test::MeshRun r = test::require_valid_mesh(scad, dir.path() / "run");
      // vtmesh check's verdict includes these; named so that the acceptance reads off the test.
      const nlohmann::ordered_json& checks = r.check.json.at("checks");
      CHECK(checks.at("element_validity").at("ok") == true);     // no inverted element
      CHECK(checks.at("quad_tri_conformity").at("ok") == true);  // no hex quad on tet triangles

      const double by_volume = r.report.at("hex_share").at("by_volume").get<double>();
      CHECK(by_volume >= part.hex_floor);
      int residual = 0;
      for (const auto& c : r.report.at("cells")) residual += c.at("strategy") == "residual";
      CHECK(residual <= part.residual_max);
      if (residual > 0) CHECK(1 - by_volume == Approx(part.residual_share).epsilon(1e-6));
    }
  }
}
