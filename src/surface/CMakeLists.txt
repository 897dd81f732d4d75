# Geometry: TPMS fields, shells, their measures, meshing (CGAL), STL and SDF grids (OpenVDB).
# CGAL is confined to shell_mesher.cpp, mesh_distance.cpp, mesh_self_intersection.cpp and mesh_clip.cpp,
# OpenVDB to sdf_grid.cpp.
add_library(tpms_surface STATIC
  tpms_type.cpp tpms.cpp level_set_distance.cpp shell.cpp line_crossings.cpp
  surface_samples.cpp shell_thickness.cpp level_set_calibration.cpp volume_fractions.cpp
  shell_spec.cpp triangle_mesh.cpp stl.cpp shell_mesher.cpp sdf_grid.cpp
  shell_mesh_refinement.cpp shell_sdf.cpp mesh_distance.cpp part.cpp mesh_self_intersection.cpp
  part_solid.cpp mesh_clip.cpp)
target_link_libraries(tpms_surface PUBLIC tpms_common OpenMP::OpenMP_CXX
                      PRIVATE CGAL::CGAL OpenVDB::openvdb TBB::tbb)
set_source_files_properties(shell_mesher.cpp PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
