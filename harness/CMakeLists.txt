# Present but empty until its issue lands (see DESIGN.md). Interface target so dependants can
# already name it.
add_library(semloc_harness INTERFACE)
add_library(semloc::harness ALIAS semloc_harness)
target_link_libraries(semloc_harness INTERFACE semloc::core)
