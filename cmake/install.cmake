# `cmake --install`: the semloc binary, libsemloc (every component library in one shared
# library, target semloc::semloc), the public headers, the shipped scenes and assets, and a
# CMake package config (find_package(semloc CONFIG)). docs/install.md describes the layout.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The component libraries are static; libsemloc takes all of their objects, so a downstream
# project links one library and needs only Eigen besides (OpenCV, PCL, Bullet and the rest stay
# private: no public header includes them).
set(semloc_components semloc_core semloc_scenes semloc_sim semloc_detection semloc_recognition
    semloc_depth semloc_multimodal semloc_localization semloc_harness semloc_stress semloc_cli)
add_library(semloc_shared SHARED cmake/semloc_library.cpp)
add_library(semloc::semloc ALIAS semloc_shared)
# CMake's WHOLE_ARCHIVE feature refuses libraries that also appear in the components' own link
# interfaces, so the archives are named between the linker's flags, and linked again as targets
# for their dependencies (an archive adds nothing the second time).
set(semloc_component_files)
foreach(component IN LISTS semloc_components)
  list(APPEND semloc_component_files "$<TARGET_FILE:${component}>")
endforeach()
target_link_libraries(semloc_shared
  PUBLIC Eigen3::Eigen
  PRIVATE -Wl,--whole-archive ${semloc_component_files} -Wl,--no-whole-archive
          ${semloc_components})
target_include_directories(semloc_shared PUBLIC
  "$<BUILD_INTERFACE:${SEMLOC_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/semloc>")
target_compile_features(semloc_shared PUBLIC cxx_std_20)
set_target_properties(semloc_shared PROPERTIES
  OUTPUT_NAME semloc
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME semloc)

# The installed binary finds the shipped scenes relative to itself (apps/flags.cpp).
set(SEMLOC_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/semloc")
set_target_properties(semloc PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS semloc RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
install(TARGETS semloc_shared EXPORT semlocTargets
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/semloc")

# Public headers: every library folder's, without internal/ (except the particle filter's,
# which its header holds by value), without the OpenCV bridge.
foreach(folder core scenes sim detection recognition depth multimodal localization harness
               stress)
  install(DIRECTORY "${SEMLOC_SOURCE_DIR}/${folder}/"
    DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/semloc/${folder}" COMPONENT development
    FILES_MATCHING PATTERN "*.h"
    PATTERN "internal" EXCLUDE PATTERN "generator" EXCLUDE PATTERN "reference" EXCLUDE
    PATTERN "opencv_bridge.h" EXCLUDE)
endforeach()
install(DIRECTORY "${SEMLOC_SOURCE_DIR}/localization/internal/"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/semloc/localization/internal"
  COMPONENT development FILES_MATCHING PATTERN "*.h")
install(FILES apps/cli.h DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/semloc/apps"
  COMPONENT development)

# Shipped scenes and their assets (the scenes refer to assets by relative path).
install(DIRECTORY "${SEMLOC_SOURCE_DIR}/scenes/"
  DESTINATION "${SEMLOC_INSTALL_DATADIR}/scenes" COMPONENT data
  FILES_MATCHING PATTERN "*.yaml" PATTERN "*.csv" PATTERN "*.md" REGEX "/assets/[^/]+$"
  PATTERN "internal" EXCLUDE PATTERN "generator" EXCLUDE)
install(DIRECTORY "${SEMLOC_SOURCE_DIR}/suites/"
  DESTINATION "${SEMLOC_INSTALL_DATADIR}/suites" COMPONENT data)

install(EXPORT semlocTargets NAMESPACE semloc::
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/semloc" COMPONENT development)
configure_package_config_file(cmake/semlocConfig.cmake.in
  "${CMAKE_BINARY_DIR}/cmake/semlocConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/semloc"
  PATH_VARS SEMLOC_INSTALL_DATADIR)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/cmake/semlocConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/cmake/semlocConfig.cmake"
              "${CMAKE_BINARY_DIR}/cmake/semlocConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/semloc" COMPONENT development)
