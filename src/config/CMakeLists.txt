# The scene config: the key table, reading, checking and writing it, the run settings and the
# de-powdering protocol, the powder's size distribution.
add_library(tpms_config STATIC keys.cpp read.cpp write.cpp validate.cpp scene_config.cpp size_distribution.cpp)
target_link_libraries(tpms_config PUBLIC tpms_common tpms_surface tpms_dem PRIVATE tomlplusplus::tomlplusplus)
