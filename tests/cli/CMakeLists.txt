add_test(NAME tpms_mesh_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tpms_mesh_errors.sh $<TARGET_FILE:tpms_mesh>)
add_test(NAME tpms_mesh_stl_accepted_by_admesh_and_prusa_slicer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/real_tools_accept_stl.sh $<TARGET_FILE:tpms_mesh>)
set_tests_properties(tpms_mesh_stl_accepted_by_admesh_and_prusa_slicer PROPERTIES TIMEOUT 600)
