# DEM engine tests (issue 3): each checks physics against theory or against LIGGGHTS 3.8.0.
include(GoogleTest)

add_library(dem_test_support STATIC dem_test_support.cpp)
target_link_libraries(dem_test_support PUBLIC tpms_dem GTest::gtest)

add_executable(test_dem test_normal_impact.cpp test_cohesion_equilibrium.cpp test_tangential.cpp test_vs_liggghts.cpp)
target_link_libraries(test_dem PRIVATE dem_test_support GTest::gtest_main)
gtest_discover_tests(test_dem DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
