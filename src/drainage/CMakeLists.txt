# The part-scale drain map (docs/DRAIN_MAP.md): the void space voxelised, classed by what keeps
# its powder in, under the rules measured in DEM (data/drain_rules.csv). OpenVDB only in map_vdb.cpp.
add_library(tpms_drainage STATIC void_space.cpp drain_classes.cpp pockets.cpp rules.cpp drain_map.cpp map_vdb.cpp
            extract.cpp)
target_link_libraries(tpms_drainage PUBLIC tpms_voxel tpms_config tpms_surface tpms_common OpenMP::OpenMP_CXX
                      PRIVATE nlohmann_json::nlohmann_json OpenVDB::openvdb TBB::tbb)
