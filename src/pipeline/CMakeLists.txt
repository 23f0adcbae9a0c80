# The workflow engine needs the analysis layer; a build with GRAINSWEEP_WITH_ANALYSIS=OFF skips
# it (and the CLI then builds without the workflow commands).
if(NOT TARGET grainsweep_analysis)
  message(STATUS "grainsweep_pipeline skipped: it needs grainsweep_analysis")
  return()
endif()

# gs_embed_text(VAR FILE DELIMITER): VAR_TEXT holds FILE's text, for a C++ raw string closed by
# DELIMITER (which the file must not contain); a change to FILE reconfigures.
function(gs_embed_text var file delimiter)
  file(READ ${file} text)
  string(FIND "${text}" "${delimiter}" found)
  if(NOT found EQUAL -1)
    message(FATAL_ERROR "${file} contains the raw-string delimiter ${delimiter}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  set(${var} ${file} PARENT_SCOPE)
  set(${var}_TEXT "${text}" PARENT_SCOPE)
endfunction()

# The default campaign and the quick accuracy check, embedded so that `grainsweep run` and
# `grainsweep bench accuracy --quick` work without a file.
gs_embed_text(GS_DEMO_WORKFLOW ${PROJECT_SOURCE_DIR}/workflows/demo.json ")gsjson\"")
gs_embed_text(GS_ACCURACY_QUICK_WORKFLOW ${PROJECT_SOURCE_DIR}/workflows/accuracy-quick.json
  ")gsjson\"")
configure_file(embedded_workflows.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/pipeline/embedded_workflows.hpp @ONLY)

# The report's plotting scripts, embedded so that `grainsweep report` and `bench accuracy` draw
# from any build.
gs_embed_text(GS_PLOT_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/report/plot_report.py ")gspy\"")
gs_embed_text(GS_ACCURACY_PLOT_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/report/plot_accuracy.py
  ")gspy\"")
configure_file(embedded_plot_script.hpp.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/pipeline/embedded_plot_script.hpp @ONLY)

add_library(grainsweep_pipeline STATIC
  hash/sha256.cpp
  hash/canonical_json.cpp
  workflow/parse_workflow.cpp
  workflow/workflow_source.cpp
  graph/stage_kind.cpp
  graph/stage_params.cpp
  graph/cost.cpp
  graph/campaign.cpp
  store/artifact.cpp
  store/file_lock.cpp
  store/cache_lock.cpp
  store/entry_lock.cpp
  store/cache_directory.cpp
  store/cache_store.cpp
  provenance.cpp
  stages/state_files.cpp
  stages/sweep_records.cpp
  stages/dem_stages.cpp
  stages/analysis_stages.cpp
  stages/mode_shapes.cpp
  stages/resonance_modulus.cpp
  stages/run_stage.cpp
  exec/node_runner.cpp
  exec/subprocess.cpp
  exec/slurm_client.cpp
  exec/slurm_job_script.cpp
  exec/slurm_records.cpp
  exec/slurm_executor.cpp
  exec/executor.cpp
  exec/console_observer.cpp
  report/accuracy.cpp
  report/csv_table.cpp
  report/status.cpp
  report/export.cpp
  report/gc.cpp
  report/long_table.cpp
  report/python_runner.cpp
  report/report.cpp
  campaign_run.cpp
)
target_include_directories(grainsweep_pipeline PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(grainsweep_pipeline PUBLIC
  grainsweep_protocols grainsweep_analysis grainsweep_io grainsweep_build_info TBB::tbb
  nlohmann_json::nlohmann_json)
