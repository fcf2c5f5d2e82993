# The Python module's tests (pytest, Debian's python3-pytest), one CTest test per file. They
# import the module from the build tree and render, so they carry the "gl" label.
set(semloc_pytest_files test_dataset.py test_loop.py test_report.py test_scene.py)
foreach(file IN LISTS semloc_pytest_files)
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME python.${stem}
           COMMAND ${SEMLOC_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${stem} PROPERTIES
    LABELS "gl;python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SEMLOC_SOURCE_DIR=${SEMLOC_SOURCE_DIR}"
    TIMEOUT 600)
endforeach()
