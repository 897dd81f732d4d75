# The powder tests run in the engine with a scene's material (PHYSICS.md §8-§10): the fixed-base
# heap, the orifice and Hall funnel discharges, the poured bed; and a measured angle, Hall time or
# apparent density read as k_c on their curves.
add_library(tpms_calibration STATIC heap_angle.cpp beverloo_fit.cpp heap_test.cpp kc_match.cpp kc_results.cpp orifice_test.cpp poured_test.cpp revolved_wall.cpp scene_powder.cpp)
target_link_libraries(tpms_calibration PUBLIC tpms_evacuation tpms_packing tpms_dem tpms_common)
