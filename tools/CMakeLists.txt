add_executable(tpms_mesh tpms_mesh.cpp)
target_link_libraries(tpms_mesh PRIVATE tpms_surface CLI11::CLI11)
# The library target tpms_dem is the engine; the program of the same name is this target.
add_executable(tpms_dem_cli tpms_dem.cpp)
set_target_properties(tpms_dem_cli PROPERTIES OUTPUT_NAME tpms_dem)
target_link_libraries(tpms_dem_cli PRIVATE tpms_evacuation CLI11::CLI11)
target_compile_definitions(tpms_dem_cli PRIVATE TPMS_VERSION="${PROJECT_VERSION}")
