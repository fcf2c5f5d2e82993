# Present but empty until its issue lands (see DESIGN.md). Interface target so dependants can
# already name it.
add_library(semloc_localization INTERFACE)
add_library(semloc::localization ALIAS semloc_localization)
target_link_libraries(semloc_localization INTERFACE semloc::core)
