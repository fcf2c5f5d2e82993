# Each bench links semloc::sim unless bench_libs_<name> names what it needs.
set(bench_libs_localization_bench semloc::localization semloc::scenes)
set(bench_libs_detection_bench semloc::detection opencv_core)
foreach(bench_file IN ITEMS detection_bench.cpp laser_bench.cpp localization_bench.cpp
                            render_bench.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bench_file})
    get_filename_component(name ${bench_file} NAME_WE)
    add_executable(${name} ${bench_file})
    if(DEFINED bench_libs_${name})
      target_link_libraries(${name} PRIVATE ${bench_libs_${name}} benchmark::benchmark)
    else()
      target_link_libraries(${name} PRIVATE semloc::sim benchmark::benchmark)
    endif()
  endif()
endforeach()
# The detection bench times the loop-by-loop reference of tests/detection in the same run.
if(TARGET detection_bench)
  target_sources(detection_bench PRIVATE ${SEMLOC_SOURCE_DIR}/tests/detection/reference_detector.cpp)
endif()
