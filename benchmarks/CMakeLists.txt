foreach(bench analysis dem)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bench}/CMakeLists.txt AND
     (GRAINSWEEP_WITH_ANALYSIS OR NOT bench STREQUAL "analysis"))
    add_subdirectory(${bench})
  endif()
endforeach()
