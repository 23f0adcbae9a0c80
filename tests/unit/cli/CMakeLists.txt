# The grainsweep binary's front door: every bad value is refused before anything runs.
if(NOT TARGET grainsweep_pipeline)
  return()
endif()
grainsweep_add_test(NAME test_cli LABEL unit LIBS grainsweep_pipeline SOURCES test_cli_inputs.cpp)
add_dependencies(test_cli grainsweep)
target_compile_definitions(test_cli PRIVATE GS_GRAINSWEEP_BIN="$<TARGET_FILE:grainsweep>")
