# LIGGGHTS interop in one place: its data files (atom_style granular) read and written, a
# data file read as a scene, a scene written as a LIGGGHTS case, and a LIGGGHTS run of such a
# case read back as a run directory. Above the evacuation run, whose run directories it writes.
add_library(tpms_liggghts STATIC data_file.cpp import.cpp export.cpp run_import.cpp)
target_link_libraries(tpms_liggghts PUBLIC tpms_evacuation tpms_packing tpms_dem tpms_surface tpms_common)
