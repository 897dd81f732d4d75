"""Colours and markers the figures share, and the paper's Fig. 6c values (figures.py final and
chart --paper)."""

# Histogram colours of the paper's Figs. 10/11 (violet, blue, green, mustard, orange, crimson).
TIME_COLOURS = ("#663399", "#005aa0", "#1e641e", "#b4b400", "#b44600", "#820000")

# Colour and marker of each type in the paper's Fig. 6c.
TYPE_STYLE = {
    "schwarz_p": ("#1f77b4", "^"),
    "gyroid": ("#ff7f0e", "s"),
    "diamond": ("#2ca02c", "p"),
    "frd": ("#d62728", "o"),
    "i2y": ("#9467bd", "v"),
    "iwp": ("#8c564b", "D"),
}
# Open markers of the paper's retention curves, in its order.
CURVE_MARKERS = ("^", "s", "p", "o", "v", "D", "*", "x", "<", ">", "h", "+")

# Final retention (%) against k_c (kJ/m^3) from the paper's Fig. 6c (for --paper).
PAPER_FINAL = {
    "schwarz_p": [(0, 0.313821138211382), (10, 0.414092140921409), (20, 0.640831074977416),
                  (25, 0.971093044263776), (35, 4.10135501355014), (37, 12.7080397470641),
                  (38, 20.3380307136405), (39, 90.7031616982837), (40, 93.2099367660343),
                  (45, 96.0355916892502)],
    "gyroid": [(0, 0.789611772604156), (20, 1.3868846892869), (25, 2.08428184490968),
               (30, 3.46460733549916), (35, 22.2354906666461), (37, 33.0680073154357),
               (38, 40.3892305674093), (39, 49.7856685366814), (45, 73.3434164936839)],
    "diamond": [(0, 0.84), (35, 58.93)],
    "frd": [(0, 5.13), (35, 84.33)],
    "i2y": [(0, 2.65), (35, 75.69)],
    "iwp": [(0, 4.59), (35, 15.07)],
}

# The classes of a `tpms_dem drain-map` voxel (drain_map.vti's values 0-4): name, colour.
DRAIN_CLASSES = (
    ("solid / no powder", "#9a9a9a"),
    ("drains", "#f3ecd6"),
    ("pocket (gravity)", "#1f5fbf"),
    ("throat (opening < $w_c$)", "#ff8c1a"),
    ("enclosed", "#d62728"),
)
