# The DEM engine: particles, the PHYSICS.md §2 contact law, neighbour lists, frozen and
# SDF walls, velocity Verlet, checkpoints.
add_library(tpms_dem STATIC
  material.cpp precision.cpp vibration.cpp rotation.cpp particles.cpp cell_grid.cpp pair_list.cpp frozen_pair_list.cpp wall_contact_list.cpp
  plane_wall.cpp sdf_wall.cpp kernel_selection.cpp kernels_no_cohesion.cpp kernels_sjkr.cpp kernels_sjkr_net_cap.cpp
  time_step_guard.cpp runaway_guard.cpp simulation.cpp settle.cpp
  checkpoint.cpp spatial_order.cpp)
target_link_libraries(tpms_dem PUBLIC tpms_common tpms_surface OpenMP::OpenMP_CXX)
# Lanes (lanes.hpp) are only ever passed between functions inlined into the kernels, so GCC's
# note that AVX vectors cross calls differently does not apply to them.
target_compile_options(tpms_dem PUBLIC -Wno-psabi)
# The compiled kernels: lane square roots need no errno (lanes.hpp), and no multiply-add may
# be fused, so every instruction set the kernels are built for gives the same bits.
set_source_files_properties(kernels_no_cohesion.cpp kernels_sjkr.cpp kernels_sjkr_net_cap.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
