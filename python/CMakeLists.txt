# The `semloc` Python module: the compiled _semloc (pybind11) and the pure-Python package
# around it, laid out in build/python/semloc/ so that PYTHONPATH=build/python imports it from
# the build tree; installed under <prefix>/lib/python3/dist-packages (Debian's layout).
# Debian's numpy, pytest and pybind11 belong to Debian's interpreter; another python3 earlier
# on PATH (pyenv, a venv) would not find them. -DPython3_EXECUTABLE=... still picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(PYTHON_EXECUTABLE "${Python3_EXECUTABLE}")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
# tests/python runs pytest with this interpreter.
set(SEMLOC_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE INTERNAL "")

# NO_EXTRAS: no link-time optimisation (it doubles the module's link time on 2 cores).
pybind11_add_module(semloc_python MODULE NO_EXTRAS
  src/arrays.cpp src/arrays.h
  src/bindings.h
  src/dataset_bindings.cpp
  src/loop_bindings.cpp
  src/module.cpp
  src/scene_bindings.cpp
)
set(semloc_python_dir "${CMAKE_BINARY_DIR}/python/semloc")
set_target_properties(semloc_python PROPERTIES
  OUTPUT_NAME _semloc
  LIBRARY_OUTPUT_DIRECTORY "${semloc_python_dir}")
target_link_libraries(semloc_python PRIVATE semloc::cli semloc::harness semloc::sim)
target_compile_definitions(semloc_python PRIVATE SEMLOC_VERSION="${PROJECT_VERSION}")

set(semloc_python_sources __init__.py)
foreach(source IN LISTS semloc_python_sources)
  add_custom_command(
    OUTPUT "${semloc_python_dir}/${source}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/semloc/${source}"
            "${semloc_python_dir}/${source}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/semloc/${source}")
  list(APPEND semloc_python_outputs "${semloc_python_dir}/${source}")
endforeach()
add_custom_target(semloc_python_package ALL DEPENDS ${semloc_python_outputs})
add_dependencies(semloc_python semloc_python_package)

set(SEMLOC_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python module is installed, relative to the prefix")
install(TARGETS semloc_python LIBRARY DESTINATION "${SEMLOC_PYTHON_INSTALL_DIR}/semloc"
        COMPONENT python)
install(FILES semloc/__init__.py DESTINATION "${SEMLOC_PYTHON_INSTALL_DIR}/semloc"
        COMPONENT python)
