if(NOT TARGET grainsweep_pipeline)
  return()
endif()
grainsweep_add_test(NAME test_pipeline LABEL unit LIBS grainsweep_pipeline SOURCES
  test_sha256.cpp
  test_canonical_json.cpp
  test_workflow_validation.cpp
  test_campaign_keys.cpp
  test_store.cpp
  test_incremental.cpp
  test_resume.cpp
  test_gc.cpp
  test_doc_examples.cpp
  test_signals.cpp
  test_confinement.cpp
  test_refined_sweep.cpp
  test_export.cpp
  test_report.cpp
  test_cache_ownership.cpp
  test_node_command.cpp
  test_slurm_coordinator.cpp
  test_sweep_records.cpp
  test_protocol_command.cpp
  test_status.cpp
  test_checkpoint_kernel.cpp
)
# The resume tests run the real binary as a child process.
add_dependencies(test_pipeline grainsweep)
target_compile_definitions(test_pipeline PRIVATE GS_GRAINSWEEP_BIN="$<TARGET_FILE:grainsweep>")
