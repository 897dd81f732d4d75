# Packing and carving: the random bed, the shell carving, the scene config and file;

add_library(tpms_packing STATIC size_distribution.cpp random_bed.cpp carve.cpp scene_config.cpp scene.cpp openings.cpp)
target_link_libraries(tpms_packing PUBLIC tpms_common tpms_surface tpms_dem OpenMP::OpenMP_CXX
                      PRIVATE tomlplusplus::tomlplusplus)
