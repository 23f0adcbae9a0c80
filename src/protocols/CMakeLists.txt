add_library(grainsweep_protocols STATIC
  ac_drive.cpp
  frequency_plan.cpp
  packing.cpp
  preparation.cpp
  quasistatic.cpp
  stage_context.cpp
  stage_runner.cpp
)
# analysis (pure functions on arrays) gives the AC step its steady-state test.
target_link_libraries(grainsweep_protocols PUBLIC grainsweep_dem grainsweep_io grainsweep_analysis
  nlohmann_json::nlohmann_json)
