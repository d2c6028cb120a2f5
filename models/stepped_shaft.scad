// SPDX-License-Identifier: AGPL-3.0-or-later
// Stepped shaft: three coaxial cylinders of decreasing diameter, one after the other along z.
// A solid body, not thin-walled: each step is a cell swept along the axis (the annular
// shoulders are its sources and targets). Units: mm.
// Frame: the axis is the z axis; the first step starts at z = 0. Over the ranges below the
// topology is fixed (each step is narrower than the one before).

/* [Steps] */
// Diameter of the first step
d1 = 20; // [18:1:30]
// Length of the first step
l1 = 30; // [10:5:60]
// Diameter of the second step
d2 = 14; // [10:1:16]
// Length of the second step
l2 = 40; // [10:5:80]
// Diameter of the third step
d3 = 8; // [4:1:8]
// Length of the third step
l3 = 20; // [10:5:40]

/* [Hidden] */
fn = 32;
eps = 1;

// Each narrower step reaches eps down into the one before it.
union() {
  cylinder(d = d1, h = l1, $fn = fn);
  translate([0, 0, l1 - eps]) cylinder(d = d2, h = l2 + eps, $fn = fn);
  translate([0, 0, l1 + l2 - eps]) cylinder(d = d3, h = l3 + eps, $fn = fn);
}
