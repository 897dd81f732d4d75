# Packing and carving: the random bed, the shell carving, the scene config and file;

add_library(tpms_packing STATIC random_bed.cpp bed_contacts.cpp law_relax.cpp carve.cpp scene.cpp openings.cpp)
target_link_libraries(tpms_packing PUBLIC tpms_common tpms_surface tpms_voxel tpms_dem tpms_config OpenMP::OpenMP_CXX
                      PRIVATE tomlplusplus::tomlplusplus)
