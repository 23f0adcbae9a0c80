add_library(grainsweep_dem STATIC
  block_schedule.cpp
  build/random_packing.cpp
  contact/contact_model.cpp
  neighbor/cell_grid.cpp
  neighbor/contact_candidates.cpp
  neighbor/neighbor_list.cpp
  neighbor/spatial_order.cpp
  observe/observables.cpp
  stepper.cpp
  walls/motion_law.cpp
  walls/wall_motion.cpp
)
target_link_libraries(grainsweep_dem PUBLIC grainsweep_core TBB::tbb)
