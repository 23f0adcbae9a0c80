add_library(grainsweep_io STATIC
  json_reader.cpp
  material_json.cpp
  scene_json.cpp
  scene_contacts.cpp
  contact_csv.cpp
  lammps_import.cpp
  csv_writer.cpp
  lammps_data.cpp
  scene_writer.cpp
  atomic_write.cpp
  sample_file.cpp
  hdf5/checkpoint.cpp
  hdf5/h5_handle.cpp
  hdf5/motion_law_h5.cpp
  hdf5/snapshot.cpp
  hdf5/state_layout.cpp
  hdf5/table.cpp
)
target_link_libraries(grainsweep_io PUBLIC grainsweep_dem nlohmann_json::nlohmann_json)
target_link_libraries(grainsweep_io PUBLIC hdf5::hdf5)
