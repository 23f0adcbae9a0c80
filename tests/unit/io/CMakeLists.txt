grainsweep_add_test(NAME test_io_hdf5 LABEL unit LIBS grainsweep_io
  SOURCES test_h5_handle.cpp test_checkpoint.cpp test_snapshot.cpp test_table.cpp)
# Scenes in and out: histories, loads, single evaluations, LAMMPS / LIGGGHTS import.
grainsweep_add_test(NAME test_io_scene LABEL unit LIBS grainsweep_io
  SOURCES test_scene_contacts.cpp test_lammps_import.cpp test_material_json.cpp)
