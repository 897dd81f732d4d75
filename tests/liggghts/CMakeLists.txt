# LIGGGHTS interop: data files written and read back to the bit, bad files refused with the
# line named; a scene exported and imported again is the same scene; the engine's contacts
# against LIGGGHTS 3.8.0 on the same data files.
include(GoogleTest)
add_executable(test_liggghts test_data_file.cpp test_import_export.cpp test_vs_liggghts.cpp)
target_link_libraries(test_liggghts PRIVATE tpms_liggghts dem_test_support GTest::gtest_main)
target_include_directories(test_liggghts PRIVATE ${PROJECT_SOURCE_DIR}/tests/packing)
target_compile_definitions(test_liggghts PRIVATE TPMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_liggghts DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
