# DEM engine tests: each checks physics against theory or against LIGGGHTS 3.8.0.
include(GoogleTest)

add_library(dem_test_support STATIC dem_test_support.cpp)
target_link_libraries(dem_test_support PUBLIC tpms_dem GTest::gtest)
target_include_directories(dem_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(test_dem test_normal_impact.cpp test_cohesion_equilibrium.cpp test_tangential.cpp
  test_rolling_friction.cpp test_conservation.cpp test_neighbor_list.cpp test_removal.cpp
  test_guards.cpp test_determinism.cpp test_walls.cpp test_kernel_selection.cpp
  test_hard_cases.cpp test_vibration.cpp test_rotation.cpp test_storage_sides.cpp test_periodic.cpp
  test_precision.cpp)
target_link_libraries(test_dem PRIVATE dem_test_support GTest::gtest_main)
# ctest -j runs tests side by side on few cores: threads that spin-wait at OpenMP barriers
# then stall behind each other, so the tests ask OpenMP to sleep instead.
gtest_discover_tests(test_dem DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
