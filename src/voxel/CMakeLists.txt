# Voxel grids and the walks over them that the openings and the drain map share.
add_library(tpms_voxel STATIC widest_path.cpp)
target_link_libraries(tpms_voxel PUBLIC tpms_common tpms_surface)
