add_library(grainsweep_io STATIC
  json_reader.cpp
  scene_json.cpp
  csv_writer.cpp
  lammps_data.cpp
  scene_writer.cpp
)
target_link_libraries(grainsweep_io PUBLIC grainsweep_dem nlohmann_json::nlohmann_json)
