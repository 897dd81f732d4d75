// A saddle neck for the drains that measure the drain-map's critical width on the necks TPMS
// cells have (docs/DRAIN_MAP.md, tools/orifice_study.sh with PART=saddle): a closed round
// chamber (Dc wide, as a cell's chamber) above a neck whose wall curves both ways, as a
// Schwarz-P neck does: the throat, D wide, is a torus's inner equator (its tube radius D/2, so
// the neck flares to 2D within D/2 above and below), and the lower flare opens at the bottom
// face. The chamber is 24 d_p wide, or 2 D + 4 d_p for a neck wider than 10 d_p.
// Millimetres. openscad -D D=0.36 -D d=0.045 -o saddle.stl saddle.scad
D = 0.36;     // throat diameter
d = 0.045;    // the powder's d_p
rho = D / 2;  // the torus tube radius: the neck's curvature along its axis
Dc = max(24 * d, 2 * D + 4 * d);
Rf = D / 2 + rho;  // the flare's radius where it meets the chamber and the bottom face
zc = 2 * rho + sqrt((Dc / 2) * (Dc / 2) - Rf * Rf);  // the chamber's centre
W = Dc + 4 * d;  // the block's outer width
H = zc + Dc / 2 + 2 * d;
$fn = 96;
difference() {
  translate([-W / 2, -W / 2, 0]) cube([W, W, H]);
  rotate_extrude() {
    difference() {
      translate([0, -0.01]) square([Rf, 2 * rho + 0.01]);
      translate([Rf, rho]) circle(r = rho);
    }
    intersection() {
      translate([0, zc]) circle(r = Dc / 2);
      translate([0, zc - Dc / 2]) square([Dc / 2, Dc]);
    }
  }
}
