# One library per layer; a layer links only to the layers below it, so a wrong-way include
# fails to link (see ARCHITECTURE.md).
add_subdirectory(core)
# GRAINSWEEP_WITH_ANALYSIS=OFF exists only so the DEM layers can be built while analysis is edited.
option(GRAINSWEEP_WITH_ANALYSIS "Build the analysis layer" ON)
if(GRAINSWEEP_WITH_ANALYSIS)
  add_subdirectory(analysis)
endif()
add_subdirectory(dem)
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(protocols)
add_subdirectory(cli)
