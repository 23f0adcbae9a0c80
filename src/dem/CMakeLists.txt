add_library(grainsweep_dem STATIC
  block_schedule.cpp
  run_team.cpp
  build/random_packing.cpp
  build/tile.cpp
  contact/contact_model.cpp
  halo_plan.cpp
  i_side_layout.cpp
  j_side_layout.cpp
  neighbor/cell_grid.cpp
  neighbor/contact_candidates.cpp
  neighbor/neighbor_list.cpp
  neighbor/spatial_order.cpp
  observe/contact_report.cpp
  observe/observables.cpp
  observe/pass_footprint.cpp
  simd/pair_kernel_avx512.cpp
  simd/simd_level.cpp
  simd/wall_kernel_avx512.cpp
  state/pair_history.cpp
  stepper.cpp
  walls/motion_law.cpp
  walls/wall_motion.cpp
)
target_link_libraries(grainsweep_dem PUBLIC grainsweep_core TBB::tbb)

# The AVX-512 pair and wall kernels: these two files are compiled with AVX-512 on x86-64, and
# the stepper calls them only on CPUs that have it (simd/simd_level.cpp), so the binary still
# runs on any x86-64-v3 CPU. Native builds get it through -march=native where the build host has AVX-512.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(simd/pair_kernel_avx512.cpp simd/wall_kernel_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mavx512vl;-mavx512bw"
    COMPILE_DEFINITIONS GS_BUILD_AVX512_KERNEL)
endif()
