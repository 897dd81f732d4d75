// Test parts for the drain map against DEM (docs/DRAIN_MAP.md, tools/drain_map_parts_study.sh):
// a block with one internal channel shape, chosen by `part`. Millimetres, d = d_p.
//   vertical: a straight vertical channel through the block, 8 d_p wide
//   horizontal: a straight horizontal channel through the block, 8 d_p wide
//   bend: a vertical channel from the top face that turns horizontal to a side face
//   blind: a vertical channel open at the top face only (a dead-end cavity)
//   neck: a chamber 14 d_p wide that opens onto the bottom face through a neck of width w
// openscad -D 'part="neck"' -D w=0.135 -o neck.stl channels.scad
part = "vertical";
d = 0.045;
w = 3 * d;  // the neck's width
c = 8 * d;  // the channels' width
B = 20 * d; // the block's cross-section
H = 30 * d; // its height
$fn = 64;
module block() { translate([-B / 2, -B / 2, 0]) cube([B, B, H]); }
difference() {
  if (part == "horizontal") translate([-20 * d, -B / 2, 0]) cube([40 * d, B, B]); else block();
  if (part == "vertical") translate([0, 0, -1]) cylinder(h = H + 2, r = c / 2);
  if (part == "horizontal") translate([-21 * d, 0, B / 2]) rotate([0, 90, 0]) cylinder(h = 42 * d, r = c / 2);
  if (part == "bend") {
    translate([0, 0, H / 2]) cylinder(h = H, r = c / 2);
    translate([0, 0, H / 2]) rotate([0, 90, 0]) cylinder(h = B, r = c / 2);
    translate([0, 0, H / 2]) sphere(r = c / 2);
  }
  if (part == "blind") translate([0, 0, H / 3]) cylinder(h = H, r = c / 2);
  if (part == "neck") {
    translate([0, 0, H / 2]) sphere(r = 7 * d);
    translate([0, 0, -1]) cylinder(h = H / 2 + 1, r = w / 2);
  }
}
