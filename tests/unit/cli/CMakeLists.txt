# The grainsweep binary's front door: every bad value is refused before anything runs.
grainsweep_add_test(NAME test_cli LABEL unit LIBS grainsweep_io SOURCES test_cli_inputs.cpp)
add_dependencies(test_cli grainsweep)
target_compile_definitions(test_cli PRIVATE GS_GRAINSWEEP_BIN="$<TARGET_FILE:grainsweep>")
