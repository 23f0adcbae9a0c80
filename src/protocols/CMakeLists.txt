add_library(grainsweep_protocols STATIC
  ac_drive.cpp
  packing.cpp
  preparation.cpp
  quasistatic.cpp
  stage_context.cpp
  stage_runner.cpp
)
target_link_libraries(grainsweep_protocols PUBLIC grainsweep_dem nlohmann_json::nlohmann_json)
