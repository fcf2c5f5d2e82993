# Checks that every #include "module/..." in a library module points down the floors
# (core -> scenes / detection / depth / multimodal / localization -> sim -> harness -> stress ->
# apps -> python, fuzz on the readers, with
# recognition on detection) and that a module's
# internal/ headers are included only by that module. Run by ctest as `layout_includes`:
#   cmake -DROOT=<source dir> -P check_includes.cmake
set(allowed_core core)
set(allowed_scenes core scenes)
set(allowed_detection core detection)
set(allowed_recognition core detection recognition)
set(allowed_depth core depth)
set(allowed_multimodal core multimodal)
set(allowed_localization core localization)
set(allowed_sim core scenes sim)
set(allowed_harness core scenes detection recognition depth multimodal localization sim harness)
set(allowed_stress core scenes detection recognition depth multimodal localization sim harness
    stress)
set(allowed_apps core harness stress apps)
# The Python module binds the simulator itself (semloc.Simulator), beside the command line.
set(allowed_python core scenes detection localization sim harness apps python)
# The fuzz targets call the readers they fuzz.
set(allowed_fuzz core scenes stress fuzz)

set(violations "")
foreach(module core scenes detection recognition depth multimodal localization sim harness stress
               apps python fuzz)
  file(GLOB_RECURSE sources "${ROOT}/${module}/*.h" "${ROOT}/${module}/*.cpp")
  foreach(source IN LISTS sources)
    file(STRINGS "${source}" includes REGEX "^#include \"[a-z_]+/")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" target "${line}")
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
      file(RELATIVE_PATH shown "${ROOT}" "${source}")
      list(FIND allowed_${module} "${target}" found)
      if(found EQUAL -1)
        string(APPEND violations "  ${shown}: includes ${header}: ${module}/ may include only "
                                 "${allowed_${module}}\n")
      elseif(NOT target STREQUAL module AND header MATCHES "/internal/")
        string(APPEND violations "  ${shown}: includes ${header}: another module's internals\n")
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "includes that do not point down the floors:\n${violations}")
endif()
message(STATUS "every include points down the floors")
