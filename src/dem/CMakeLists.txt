# The DEM engine (issue 3).
