# The evacuation run: a scene set up for the engine, observed at output times, into
# a run directory that a stopped run continues from.
add_library(tpms_evacuation STATIC
  evacuation_setup.cpp retention.cpp diagnostics.cpp snapshots.cpp progress_bar.cpp
  evacuation_run.cpp summary.cpp leakage.cpp contact_curve.cpp rest_watch.cpp cell_retention.cpp
  retention_band.cpp realizations.cpp)
target_link_libraries(tpms_evacuation PUBLIC tpms_packing tpms_dem tpms_surface tpms_common
                      PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(tpms_evacuation PRIVATE TPMS_VERSION="${PROJECT_VERSION}")
