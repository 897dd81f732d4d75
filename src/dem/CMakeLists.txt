# The DEM engine (issue 3): particles, the SPEC §2 contact law, neighbour lists, frozen and
# SDF walls, velocity Verlet, checkpoints.
add_library(tpms_dem STATIC
  material.cpp particles.cpp cell_grid.cpp pair_list.cpp wall_contact_list.cpp
  plane_wall.cpp sdf_wall.cpp kernel_selection.cpp time_step_guard.cpp simulation.cpp
  checkpoint.cpp lammps_data.cpp)
target_link_libraries(tpms_dem PUBLIC tpms_common tpms_surface OpenMP::OpenMP_CXX)
