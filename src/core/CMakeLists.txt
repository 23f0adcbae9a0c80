add_library(grainsweep_core INTERFACE)
target_link_libraries(grainsweep_core INTERFACE grainsweep_options Eigen3::Eigen)

# Build provenance (core/build_info.hpp). The git commit is read at every build, not only at
# configure time, so a binary built after a commit names that commit; cmake -DGRAINSWEEP_GIT_COMMIT
# names it for a tree that is not a git checkout.
set(GRAINSWEEP_GIT_COMMIT "" CACHE STRING "Commit to record when the source is not a git checkout")
set(GS_GIT_COMMIT_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.cpp)
set(GS_GIT_COMMIT_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DOUTPUT=${GS_GIT_COMMIT_CPP} -DCOMMIT_OVERRIDE=${GRAINSWEEP_GIT_COMMIT}
  -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake)
execute_process(COMMAND ${GS_GIT_COMMIT_COMMAND})
add_custom_target(grainsweep_git_commit COMMAND ${GS_GIT_COMMIT_COMMAND}
  BYPRODUCTS ${GS_GIT_COMMIT_CPP} VERBATIM)
if(CMAKE_BUILD_TYPE)
  set(GS_BUILD_TYPE_NAME ${CMAKE_BUILD_TYPE})
else()
  set(GS_BUILD_TYPE_NAME "unspecified")
endif()
string(REPLACE ";" " " GS_ARCH_FLAGS_TEXT "${GRAINSWEEP_ARCH_FLAGS}")
add_library(grainsweep_build_info STATIC build_info.cpp ${GS_GIT_COMMIT_CPP})
add_dependencies(grainsweep_build_info grainsweep_git_commit)
target_link_libraries(grainsweep_build_info PRIVATE grainsweep_options)
target_compile_definitions(grainsweep_build_info PRIVATE
  GS_BUILD_VERSION="${PROJECT_VERSION}" GS_BUILD_TYPE="${GS_BUILD_TYPE_NAME}"
  GS_BUILD_ARCH_FLAGS="${GS_ARCH_FLAGS_TEXT}")
