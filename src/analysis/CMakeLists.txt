# The analysis layer takes arrays and tables and returns numbers. It must not link anything from
# the DEM code, so that the workflow engine can recompute analysis alone when only an analysis
# parameter changes (tests/unit/analysis/test_dependencies.cpp checks this).
add_library(grainsweep_analysis STATIC
  checks.cpp
  detrend.cpp
  sine_fit.cpp
  local_strain.cpp
  steady_state.cpp
  spectrum.cpp
  peaks.cpp
  onset.cpp
  mode_tracking.cpp
  softening.cpp
  hertz_scaling.cpp
  line_fit.cpp
  moduli.cpp
  student_t.cpp
  power_law.cpp
  sound_speed.cpp
  json.cpp
  columns.cpp
)
target_link_libraries(grainsweep_analysis PUBLIC grainsweep_core nlohmann_json::nlohmann_json
                      PRIVATE Boost::headers)
