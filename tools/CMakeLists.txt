add_executable(tpms_mesh tpms_mesh.cpp)
target_link_libraries(tpms_mesh PRIVATE tpms_surface CLI11::CLI11)
