# LIGGGHTS interop in one place: its data files (atom_style granular) read and written, a
# data file read as a scene, a scene written as a LIGGGHTS case. Above the engine and the
# scene, beside the evacuation run, which does not need it.
add_library(tpms_liggghts STATIC data_file.cpp import.cpp export.cpp)
target_link_libraries(tpms_liggghts PUBLIC tpms_packing tpms_dem tpms_surface tpms_common)
