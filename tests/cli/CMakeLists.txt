add_test(NAME tpms_mesh_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_mesh_errors.sh $<TARGET_FILE:tpms_mesh>)
add_test(NAME tpms_mesh_stl_accepted_by_admesh_and_prusa_slicer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/real_tools_accept_stl.sh $<TARGET_FILE:tpms_mesh>)
set_tests_properties(tpms_mesh_stl_accepted_by_admesh_and_prusa_slicer PROPERTIES TIMEOUT 600)
set(TEST_SCENE ${PROJECT_SOURCE_DIR}/data/scenes/test_small.toml)
add_test(NAME tpms_dem_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_errors.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
add_test(NAME tpms_dem_waiting_threads_spin_briefly
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_spin_wait.sh $<TARGET_FILE:tpms_dem_cli>)
add_test(NAME tpms_dem_kill_and_resume_gives_the_same_retention
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_resume.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(tpms_dem_kill_and_resume_gives_the_same_retention PROPERTIES TIMEOUT 600)
add_test(NAME xdmf_snapshots_open_in_paraview
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/xdmf_opens_in_paraview.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
add_test(NAME figures_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/figures.sh ${PROJECT_SOURCE_DIR}/tools/figures.py)
set_tests_properties(figures_cli PROPERTIES TIMEOUT 120)
add_test(NAME chart_rest_study_takes_the_draining_runs_on
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chart_rest_study.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE}
                 ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties(chart_rest_study_takes_the_draining_runs_on PROPERTIES TIMEOUT 300)
add_test(NAME tpms_runs_reads_run_directories_and_study_tables
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_runs.sh ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties(tpms_runs_reads_run_directories_and_study_tables PROPERTIES TIMEOUT 120)
add_test(NAME tpms_dem_contact_curve_matches_spec
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/contact_curve.sh $<TARGET_FILE:tpms_dem_cli>)
add_test(NAME tpms_dem_import_liggghts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_import.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(tpms_dem_import_liggghts PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_cost_switches_change_no_bit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_switches.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(tpms_dem_cost_switches_change_no_bit PROPERTIES TIMEOUT 300)
add_test(NAME liggghts_follows_the_exported_case_with_either_cap
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_follows_export.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(liggghts_follows_the_exported_case_with_either_cap PROPERTIES TIMEOUT 300)
add_test(NAME liggghts_follows_the_exported_vibrated_case
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_follows_vibrated_export.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(liggghts_follows_the_exported_vibrated_case PROPERTIES TIMEOUT 300)
add_test(NAME installed_tools_run_from_path
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(installed_tools_run_from_path PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_run_at_rest_ends_there
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_stop_at_rest.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(tpms_dem_run_at_rest_ends_there PROPERTIES TIMEOUT 300)
add_test(NAME liggghts_runs_read_back_as_run_directories
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_run_import.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(liggghts_runs_read_back_as_run_directories PROPERTIES TIMEOUT 300)
add_test(NAME one_sphere_on_the_sdf_wall_follows_liggghts_on_its_mesh
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_mesh_wall_sphere.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(one_sphere_on_the_sdf_wall_follows_liggghts_on_its_mesh PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_size_distribution_packs_runs_and_exports
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_size_distribution.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(tpms_dem_size_distribution_packs_runs_and_exports PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_calibrate_runs_heaps_and_matches_an_angle
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_calibrate.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE}
                 ${PROJECT_SOURCE_DIR}/tools/figures.py)
set_tests_properties(tpms_dem_calibrate_runs_heaps_and_matches_an_angle PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_calibrate_orifice_follows_beverloo_and_clogs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_calibrate_orifice.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(tpms_dem_calibrate_orifice_follows_beverloo_and_clogs PROPERTIES TIMEOUT 600)
add_test(NAME tpms_dem_calibrate_pours_a_bed_looser_with_cohesion
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_calibrate_poured.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
add_test(NAME tpms_dem_pack_pours_a_poured_bed_first
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_pack_poured.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE}
                 ${PROJECT_SOURCE_DIR}/docs/poured_default.csv)
add_test(NAME tpms_dem_calibrate_reads_an_angle_and_a_hall_time
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_calibrate_readings.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
add_test(NAME tpms_dem_array_of_cells_runs_counts_each_cell_and_resumes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_array.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE}
                 ${PROJECT_SOURCE_DIR}/tools/figures.py)
set_tests_properties(tpms_dem_array_of_cells_runs_counts_each_cell_and_resumes PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_periodic_column_wraps_drains_through_open_faces_and_resumes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_periodic.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(tpms_dem_periodic_column_wraps_drains_through_open_faces_and_resumes PROPERTIES TIMEOUT 300)
add_test(NAME liggghts_runs_an_exported_periodic_column_as_tpms_dem
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_periodic_column.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(liggghts_runs_an_exported_periodic_column_as_tpms_dem PROPERTIES TIMEOUT 300)
add_test(NAME liggghts_runs_an_exported_array_and_reads_back_its_cells
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_array_round_trip.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE}
                 ${PROJECT_SOURCE_DIR}/tools/figures.py)
set_tests_properties(liggghts_runs_an_exported_array_and_reads_back_its_cells PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_sweep_over_sizes_reuses_and_resumes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_sweep.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(tpms_dem_sweep_over_sizes_reuses_and_resumes PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_stl_part_is_the_built_in_cell_and_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_stl_part.sh $<TARGET_FILE:tpms_dem_cli> $<TARGET_FILE:tpms_mesh>
                 ${TEST_SCENE} ${PROJECT_SOURCE_DIR}/tools/figures.py)
set_tests_properties(tpms_dem_stl_part_is_the_built_in_cell_and_runs PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_openings_finds_the_sealed_frd_chamber
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_openings.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
add_test(NAME tpms_dem_drain_map_classes_channels_and_refuses_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_drain_map.sh $<TARGET_FILE:tpms_dem_cli>)
set_tests_properties(tpms_dem_drain_map_classes_channels_and_refuses_bad_input PROPERTIES TIMEOUT 300)
add_test(NAME tpms_dem_realizations_reproduce_resume_and_band
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_dem_realizations.sh $<TARGET_FILE:tpms_dem_cli> ${TEST_SCENE})
set_tests_properties(tpms_dem_realizations_reproduce_resume_and_band PROPERTIES TIMEOUT 300)
