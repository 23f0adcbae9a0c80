# Fast kernel tests of the DEM layer (label `unit`).
grainsweep_add_test(NAME test_dem LABEL unit LIBS grainsweep_dem SOURCES
  test_block_schedule.cpp
  test_contact_kernels.cpp
  test_halo_choice.cpp
  test_halo_plan.cpp
  test_layout_cache.cpp
  test_result_layout.cpp
  test_run_team.cpp
  test_motion_law.cpp
  test_neighbor_list.cpp
  test_pair_kernel.cpp
  test_period_servo.cpp
  test_random_packing.cpp
  test_tile.cpp
  test_wall_kernel.cpp
  test_observables.cpp
  test_pass_footprint.cpp
  test_thin_list_rebuilds.cpp
)
