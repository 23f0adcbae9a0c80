# One library per layer; a layer links only to the layers below it, so a wrong-way include
# fails to link (see ARCHITECTURE.md).
add_subdirectory(core)
add_subdirectory(analysis)
add_subdirectory(dem)
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(protocols)
add_subdirectory(cli)
