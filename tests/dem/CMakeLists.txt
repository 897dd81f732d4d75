# DEM engine tests (issue 3).
