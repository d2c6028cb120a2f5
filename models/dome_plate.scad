// SPDX-License-Identifier: AGPL-3.0-or-later
// Plate with a dome: a flat plate with a spherical cap standing on its top face, centred.
// The plate is a thin sheet; the cap is cut off at the plate's top and left residual, filled
// with pyramids on the plate's quads and tets inside (paper §3.5). Units: mm.
// Frame: the plate spans x in [0, length], y in [0, width], z in [0, t]; the cap's sphere is
// centred above (length / 2, width / 2) so that the cap rises dome_h above z = t. Over the
// ranges below the topology is fixed (the cap is less than a hemisphere and its foot stays
// inside the plate).

/* [Plate] */
// Length of the plate, along x
length = 80; // [60:5:160]
// Width of the plate, along y
width = 60; // [50:5:100]
// Thickness of the plate
t = 4; // [2:0.5:8]

/* [Dome] */
// Radius of the dome's sphere
dome_r = 15; // [12:1:25]
// Height of the dome above the plate
dome_h = 8; // [3:1:10]

/* [Hidden] */
fn = 32;
eps = 1;

union() {
  cube([length, width, t]);
  intersection() {
    translate([length / 2, width / 2, t + dome_h - dome_r]) sphere(r = dome_r, $fn = fn);
    translate([0, 0, t]) cube([length, width, dome_h + eps]);
  }
}
