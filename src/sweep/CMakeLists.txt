# The sweep scheduler: types × sizes × k_c as independent runs, reused and resumed.
add_library(tpms_sweep STATIC sweep.cpp)
target_link_libraries(tpms_sweep PUBLIC tpms_packing tpms_config tpms_evacuation PRIVATE nlohmann_json::nlohmann_json)
