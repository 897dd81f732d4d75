// A hopper for the orifice drains that measure the drain-map's critical width
// (docs/DRAIN_MAP.md, tools/orifice_study.sh): a square block with a conical cavity
// (30 degrees from the vertical, steeper than any angle of repose, so a flowing hopper
// empties) that ends in a round orifice of diameter D at the bottom face and opens at the top;
// the column is 14 d_p wide, or D + 2 d_p for an orifice wider than 12 d_p.
// Millimetres. openscad -D D=0.18 -D d=0.045 -o hopper.stl hopper.scad
D = 0.18;     // orifice diameter
d = 0.045;    // the powder's d_p
Dc = max(14 * d, D + 2 * d);  // the column above the cone
half_angle = 30;
cone_h = (Dc - D) / 2 / tan(half_angle);
H = cone_h + 8 * d;
W = Dc + 4 * d;  // the block's outer width
$fn = 96;
difference() {
  translate([-W / 2, -W / 2, 0]) cube([W, W, H]);
  translate([0, 0, -0.01]) cylinder(h = cone_h + 0.01, r1 = D / 2 - 0.01 * tan(half_angle), r2 = Dc / 2);
  translate([0, 0, cone_h - 1e-4]) cylinder(h = H, r = Dc / 2);
}
