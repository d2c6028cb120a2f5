// SPDX-License-Identifier: AGPL-3.0-or-later
// Benchmark part for `vtmesh update` (scripts/bench): an I-section rib whose web carries n
// lightening holes, one per bay, with a vertical stiffener on both faces of the web between
// every two bays. Each bay is a cell of its own, so changing one hole's diameter (d1) touches
// one bay of n. Units: mm.

// Number of holes (bays)
n = 8; // [2:1:64]
// Diameter of every hole but the first
d = 20; // [8:1:30]
// Diameter of the first hole
d1 = 20; // [8:1:30]

bay = 50;        // bay length along x
height = 60;     // overall height, flanges included
flange_w = 30;   // flange width along y
flange_t = 4;    // flange thickness
web_t = 3;       // web thickness
stiff_t = 3;     // stiffener thickness along x
stiff_w = 8;     // how far a stiffener stands off the web, each side
fn = 24;
eps = 1;

length = n * bay;
difference() {
  union() {
    cube([length, flange_w, flange_t]);
    translate([0, 0, height - flange_t]) cube([length, flange_w, flange_t]);
    translate([0, (flange_w - web_t) / 2, flange_t / 2]) cube([length, web_t, height - flange_t]);
    for (i = [1 : n - 1])
      translate([i * bay - stiff_t / 2, flange_w / 2 - web_t / 2 - stiff_w, flange_t / 2])
        cube([stiff_t, web_t + 2 * stiff_w, height - flange_t]);
  }
  for (i = [0 : n - 1])
    translate([(i + 0.5) * bay, (flange_w + web_t) / 2 + eps, height / 2])
      rotate([90, 0, 0]) cylinder(d = i == 0 ? d1 : d, h = web_t + 2 * eps, $fn = fn);
}
