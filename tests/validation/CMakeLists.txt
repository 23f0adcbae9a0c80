# Physics validation of the DEM stepper (label `validation`): closed forms, conservation laws and
# invariants on small systems. Run with `ctest --test-dir <build> -L validation`.
add_library(validation_support STATIC
  support/damped_hertz.cpp
  support/impact_rig.cpp
  support/packing_rig.cpp
  support/regression.cpp
)
target_include_directories(validation_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(validation_support PUBLIC grainsweep_dem GTest::gtest
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(validation_support PRIVATE GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

grainsweep_add_test(NAME validation_impact_normal LABEL validation
  LIBS validation_support grainsweep_dem SOURCES test_impact_normal.cpp)
grainsweep_add_test(NAME validation_impact_oblique LABEL validation
  LIBS validation_support grainsweep_dem SOURCES test_impact_oblique.cpp)
grainsweep_add_test(NAME validation_rolling LABEL validation
  LIBS validation_support grainsweep_dem SOURCES test_rolling_resistance.cpp)
grainsweep_add_test(NAME validation_energy LABEL validation
  LIBS validation_support grainsweep_dem SOURCES test_energy_conservation.cpp)
grainsweep_add_test(NAME validation_periodic LABEL validation
  LIBS validation_support grainsweep_dem SOURCES test_periodic_boundaries.cpp)
grainsweep_add_test(NAME validation_servo LABEL validation
  LIBS validation_support grainsweep_dem SOURCES test_servo.cpp)
grainsweep_add_test(NAME validation_determinism LABEL validation
  LIBS validation_support grainsweep_dem SOURCES test_determinism.cpp)
grainsweep_add_test(NAME validation_numerical_safety LABEL validation
  LIBS validation_support grainsweep_dem SOURCES test_numerical_safety.cpp)
grainsweep_add_test(NAME validation_bead_order LABEL validation
  LIBS validation_support grainsweep_dem SOURCES test_bead_order.cpp)
grainsweep_add_test(NAME validation_liggghts_state LABEL validation
  LIBS validation_support grainsweep_io SOURCES test_liggghts_state.cpp)

# Numerical-stability stress suite (docs/stability.md): one binary, StabilityQuick.* in the default
# suite (label validation), StabilityHeavy.* (label stability, minutes) only when configured with
# -DGRAINSWEEP_STABILITY_SUITE=ON, then run with `ctest --test-dir build -L stability`.
option(GRAINSWEEP_STABILITY_SUITE "Register the heavy stability cases (ctest label stability)" OFF)
add_executable(validation_stability test_stability.cpp)
target_link_libraries(validation_stability PRIVATE grainsweep_protocols GTest::gtest_main)
target_compile_definitions(validation_stability PRIVATE
  GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GS_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(validation_stability TEST_FILTER "StabilityQuick.*"
  PROPERTIES LABELS validation ${GRAINSWEEP_TEST_PROPERTIES} DISCOVERY_TIMEOUT 120)
if(GRAINSWEEP_STABILITY_SUITE)
  gtest_discover_tests(validation_stability TEST_FILTER "StabilityHeavy.*"
    PROPERTIES LABELS stability ${GRAINSWEEP_TEST_PROPERTIES} TIMEOUT 3600 DISCOVERY_TIMEOUT 120)
endif()
