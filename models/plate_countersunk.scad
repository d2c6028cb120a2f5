// SPDX-License-Identifier: AGPL-3.0-or-later
// Plate with countersunk holes: a flat plate with a row of through holes along its length,
// each countersunk at the top (a 90-degree cone). The cones are neither level nor wall along
// the plate's normal, so the plate below them is swept and the slab that holds the cones is a
// residual cell of pyramids and tets (paper §3.5). Units: mm.
// Frame: the plate spans x in [0, length], y in [0, width], z in [0, t]; the holes sit on
// y = width / 2, evenly spaced along x. Over the ranges below the topology is fixed;
// `hole_count` changes the number of holes (the genus).

/* [Plate] */
// Length of the plate, along x
length = 80; // [80:5:160]
// Width of the plate, along y
width = 40; // [30:5:80]
// Thickness of the plate
t = 6; // [6:0.5:10]

/* [Holes] */
// Number of countersunk holes
hole_count = 2; // [1:1:4]
// Diameter of the holes
hole_d = 6; // [4:0.5:7]
// Diameter of the countersinks at the top face
sink_d = 12; // [8:0.5:12]

/* [Hidden] */
fn = 32;
eps = 1;

difference() {
  cube([length, width, t]);
  for (i = [1:hole_count]) {
    x = i * length / (hole_count + 1);
    depth = (sink_d - hole_d) / 2;  // 90 degrees: the radius grows as fast as the depth
    translate([x, width / 2, -eps]) cylinder(d = hole_d, h = t + 2 * eps, $fn = fn);
    translate([x, width / 2, t - depth]) cylinder(d1 = hole_d, d2 = sink_d + 2 * eps, h = depth + eps, $fn = fn);
  }
}
