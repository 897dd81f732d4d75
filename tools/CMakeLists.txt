add_executable(tpms_mesh tpms_mesh.cpp)
target_link_libraries(tpms_mesh PRIVATE tpms_surface CLI11::CLI11)
target_compile_definitions(tpms_mesh PRIVATE TPMS_VERSION="${PROJECT_VERSION}")
# The library target tpms_dem is the engine; the program of the same name is this target.
add_executable(tpms_dem_cli tpms_dem/main.cpp tpms_dem/config_options.cpp tpms_dem/pack.cpp tpms_dem/evacuate.cpp
  tpms_dem/sweep.cpp tpms_dem/export.cpp tpms_dem/openings.cpp tpms_dem/import.cpp tpms_dem/contact_curve.cpp
  tpms_dem/rest_check.cpp tpms_dem/calibrate.cpp tpms_dem/drain_map.cpp
  tpms_dem/poured_bed.cpp)
target_include_directories(tpms_dem_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(tpms_dem_cli PROPERTIES OUTPUT_NAME tpms_dem)
target_link_libraries(tpms_dem_cli PRIVATE tpms_calibration tpms_evacuation tpms_liggghts tpms_sweep tpms_drainage CLI11::CLI11)
target_compile_definitions(tpms_dem_cli PRIVATE TPMS_VERSION="${PROJECT_VERSION}")

# The engine's side of tools/bench/vs_liggghts.sh (a benchmark, not a test).
add_executable(dem_bench bench/dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE tpms_dem tpms_liggghts CLI11::CLI11)

# cmake --install build [--prefix DIR] (default prefix /usr/local): the two programs and
# tpms_figures (figures.py) in bin/, the bundled scenes and the study's curves in
# share/tpms_evacuation/data/, which figures.py finds relative to itself.
include(GNUInstallDirs)
set(TPMS_SHARE ${CMAKE_INSTALL_DATADIR}/tpms_evacuation)
install(TARGETS tpms_dem_cli tpms_mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${TPMS_SHARE}/data)
install(PROGRAMS figures.py DESTINATION ${TPMS_SHARE}/tools)
install(DIRECTORY tpms_runs figures_parts DESTINATION ${TPMS_SHARE}/tools
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(CODE "file(CREATE_LINK ../${TPMS_SHARE}/tools/figures.py
                   \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/tpms_figures SYMBOLIC)")
