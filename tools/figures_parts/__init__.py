"""The figures of figures.py (the command-line front end), one module per kind of figure:
retention (Figs. 5, 6a,b), final (Fig. 6c and the design chart), paper_times (Figs. 8-11:
slices and histograms), cells (an array's cells), repose (the heap test), drain_map (where a
`tpms_dem drain-map` leaves the powder) and drain_orientations (its ranking of build
directions); common (matplotlib, warnings, the atomic PNG write) and style (colours, markers,
the paper's Fig. 6c values, the drain-map classes) are what they share. The run directories are
read by tpms_runs, beside this package; the importers put tools/ on sys.path and set
sys.dont_write_bytecode (no __pycache__ in the source tree or the installed share/).
"""
