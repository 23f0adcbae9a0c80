cmake_minimum_required(VERSION 3.25)
project(grainsweep VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Portable baseline: any x86-64 CPU since ~2015 (AVX2, FMA). Native tuning is opt-in, because a
# binary tuned for the build host may not run, or give other last bits, elsewhere.
option(GRAINSWEEP_NATIVE "Tune for the build machine (-march=native)" OFF)
option(GRAINSWEEP_BUILD_TESTS "Build the test suite" ON)
option(GRAINSWEEP_BUILD_BENCHMARKS "Build the benchmarks" ON)
if(GRAINSWEEP_NATIVE)
  set(GRAINSWEEP_ARCH_FLAGS -march=native)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(GRAINSWEEP_ARCH_FLAGS -march=x86-64-v3)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
# Header-only: Boost.Math for the Student's t quantile of the fitted exponents.
find_package(Boost 1.74 REQUIRED CONFIG)

# Every grainsweep target gets the same warnings and architecture flags.
add_library(grainsweep_options INTERFACE)
target_compile_options(grainsweep_options INTERFACE -Wall -Wextra ${GRAINSWEEP_ARCH_FLAGS})
target_include_directories(grainsweep_options INTERFACE ${PROJECT_SOURCE_DIR}/src)

# Sanitizer build, e.g. -DGRAINSWEEP_SANITIZE=address,undefined (README, "Sanitizers"): every
# grainsweep target is instrumented, and any report aborts the test that triggered it.
set(GRAINSWEEP_SANITIZE "" CACHE STRING
  "Comma-separated -fsanitize= list (e.g. address,undefined); empty: none")
if(GRAINSWEEP_SANITIZE)
  set(GRAINSWEEP_SANITIZE_FLAGS -fsanitize=${GRAINSWEEP_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_compile_options(grainsweep_options INTERFACE ${GRAINSWEEP_SANITIZE_FLAGS})
  target_link_options(grainsweep_options INTERFACE ${GRAINSWEEP_SANITIZE_FLAGS})
endif()

add_subdirectory(src)

if(GRAINSWEEP_SANITIZE MATCHES "undefined")
  # oneTBB 2021.8's flow graph casts a task to its derived type after destroying it
  # (graph_task::destruct_and_deallocate), which the vptr check reports; it is TBB's code,
  # instantiated only in the executor.
  set_source_files_properties(src/pipeline/exec/executor.cpp DIRECTORY src/pipeline
    PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
if(GRAINSWEEP_SANITIZE MATCHES "address")
  # libhdf5 1.10 leaks internal buffers when it decodes a corrupted file (the checkpoint tests
  # flip bytes on purpose); the leak is inside the library, with no grainsweep frame.
  set(GRAINSWEEP_TEST_ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizer/lsan.supp")
endif()

if(GRAINSWEEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GRAINSWEEP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
