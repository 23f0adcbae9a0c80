set(GS_DEFAULT_SCENE ${PROJECT_SOURCE_DIR}/data/scenes/default_scene.json)
file(READ ${GS_DEFAULT_SCENE} GS_DEFAULT_SCENE_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GS_DEFAULT_SCENE})
configure_file(embedded_defaults.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/embedded_defaults.hpp @ONLY)

add_executable(grainsweep main.cpp option_checks.cpp stop_signals.cpp scene_command.cpp bench_command.cpp bench_kernel.cpp
  bench_cores.cpp bench_memory.cpp
  import_command.cpp version.cpp)
target_include_directories(grainsweep PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(grainsweep PRIVATE grainsweep_io grainsweep_protocols grainsweep_analysis
  grainsweep_build_info CLI11::CLI11)
# The workflow commands (protocol, run, node, validate, status, export, gc, report, bench
# accuracy) need the workflow engine.
if(TARGET grainsweep_pipeline)
  target_sources(grainsweep PRIVATE protocol_command.cpp campaign_runner.cpp run_command.cpp
    slurm_options.cpp node_command.cpp workflow_commands.cpp report_command.cpp accuracy_command.cpp
    common_options.cpp)
  target_link_libraries(grainsweep PRIVATE grainsweep_pipeline)
  target_compile_definitions(grainsweep PRIVATE GS_WITH_PIPELINE=1)
endif()
