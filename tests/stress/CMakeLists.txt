# The ambiguity oracle on hand-built maps without occlusion (lattices and their symmetries) and
# on the shipped station (Embree, no GL context); transforms, suite files, results and metrics.
semloc_add_test(stress_test
  SOURCES ambiguity_oracle_test.cpp results_table_test.cpp run_metrics_test.cpp
          scene_oracle_test.cpp suite_test.cpp transforms_test.cpp
  LIBS semloc::stress semloc::harness semloc::scenes semloc::core)

# The shipped `ci` suite end to end through the command line (renders): it must meet its
# expectations, its junit.xml must read in a JUnit consumer, and two shards run by GNU parallel
# and merged must give its results.csv byte for byte.
set(stress_ci_out ${CMAKE_CURRENT_BINARY_DIR}/stress_ci)
add_test(NAME stress_ci
         COMMAND ${CMAKE_COMMAND} -E env SEMLOC_EXECUTABLE=$<TARGET_FILE:semloc>
                 $<TARGET_FILE:semloc> stress ${SEMLOC_SOURCE_DIR}/suites/ci.yaml
                 --out ${stress_ci_out}/one)
set_tests_properties(stress_ci PROPERTIES LABELS gl FIXTURES_SETUP stress_ci_run TIMEOUT 600)
add_test(NAME stress_ci_junit
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_junit.py
                 ${stress_ci_out}/one/junit.xml ${SEMLOC_SOURCE_DIR}/suites/ci.yaml)
set_tests_properties(stress_ci_junit PROPERTIES FIXTURES_REQUIRED stress_ci_run)
add_test(NAME stress_ci_shards
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_shards.sh $<TARGET_FILE:semloc>
                 ${SEMLOC_SOURCE_DIR}/suites/ci.yaml ${stress_ci_out})
set_tests_properties(stress_ci_shards PROPERTIES LABELS gl FIXTURES_REQUIRED stress_ci_run
                     TIMEOUT 900)

# The failure search on the ci suite's removal case: it must find a failure, shrink it and
# confirm it by rerunning the scene it wrote.
add_test(NAME stress_ci_search
         COMMAND sh -c "$<TARGET_FILE:semloc> stress search ${SEMLOC_SOURCE_DIR}/suites/ci.yaml --case station_removed --budget 6 --out ${stress_ci_out}/search && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_search.py ${stress_ci_out}/search")
set_tests_properties(stress_ci_search PROPERTIES LABELS gl TIMEOUT 900)
