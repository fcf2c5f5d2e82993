# Present but empty until its issue lands (see DESIGN.md). Interface target so dependants can
# already name it.
add_library(semloc_detection INTERFACE)
add_library(semloc::detection ALIAS semloc_detection)
target_link_libraries(semloc_detection INTERFACE semloc::core)
