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

foreach(dir unit/core unit/analysis unit/dem unit/io unit/protocols unit/pipeline unit/cli validation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# A tiny campaign through a real one-machine Slurm (label cluster): only where Slurm's Debian
# packages are installed (GRAINSWEEP_WITH_SLURM=1 scripts/install-deps.sh, as the README's test
# command does). It starts and stops its own Slurm, and runs alone: its jobs time a limit.
find_program(GS_SLURMCTLD slurmctld PATHS /usr/sbin /sbin)
find_program(GS_SLURMD slurmd PATHS /usr/sbin /sbin)
find_program(GS_MUNGED munged PATHS /usr/sbin /sbin)
find_program(GS_SBATCH sbatch)
if(TARGET grainsweep_pipeline AND GS_SLURMCTLD AND GS_SLURMD AND GS_MUNGED AND GS_SBATCH)
  add_test(NAME cluster.slurm_campaign
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_campaign.sh $<TARGET_FILE:grainsweep>
      ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-output/cluster)
  set_tests_properties(cluster.slurm_campaign PROPERTIES LABELS cluster TIMEOUT 900 RUN_SERIAL TRUE)
else()
  message(STATUS "cluster test skipped: Slurm is not installed "
                 "(GRAINSWEEP_WITH_SLURM=1 scripts/install-deps.sh installs it)")
endif()
