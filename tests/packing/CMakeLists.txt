include(GoogleTest)
add_executable(test_packing test_random_bed.cpp test_size_distribution.cpp test_carve.cpp test_scene.cpp test_openings.cpp
               test_law_relax.cpp test_gravity_settle.cpp)
target_link_libraries(test_packing PRIVATE tpms_packing GTest::gtest_main)
target_compile_definitions(test_packing PRIVATE TPMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_packing DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
