include(GoogleTest)

# Sanitizer builds run every test with the suppressions of known library leaks (CMakeLists.txt).
if(GRAINSWEEP_TEST_ENVIRONMENT)
  set(GRAINSWEEP_TEST_PROPERTIES ENVIRONMENT "${GRAINSWEEP_TEST_ENVIRONMENT}")
endif()

# grainsweep_add_test(NAME <target> LABEL unit|validation LIBS <libs...> SOURCES <files...>)
# Every test case becomes its own ctest entry carrying the label, so `ctest -L unit` runs the
# fast tests and `ctest -L validation` the physics validation.
function(grainsweep_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL" "LIBS;SOURCES" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS ${T_LABEL} ${GRAINSWEEP_TEST_PROPERTIES}
    DISCOVERY_TIMEOUT 120)
endfunction()

foreach(dir unit/analysis unit/dem unit/io unit/protocols unit/pipeline unit/cli validation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
