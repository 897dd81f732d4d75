# Evacuation hard cases: real TPMS walls from the pipeline; progress in logs.
include(GoogleTest)
add_executable(test_evacuation test_setup.cpp test_shell_hard_cases.cpp test_progress_bar.cpp test_rest_watch.cpp test_protocol.cpp
                               test_cell_retention.cpp test_retention_band.cpp)
target_link_libraries(test_evacuation PRIVATE tpms_evacuation dem_test_support GTest::gtest_main)
target_compile_definitions(test_evacuation PRIVATE TPMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_evacuation DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
