# `wecopt validate`: the band logic, the catalogue, the report writer, and
# the quick tier end to end (the CI run of the catalogue); and `wecopt
# analyze`'s report of what it could not compute.
if(NOT TARGET wecopt_cli)
  return()
endif()
# `wecopt analyze`'s analysis (wave_run_analysis_test.cpp) links the same library.
add_executable(wecopt_cli_tests band_test.cpp catalogue_test.cpp report_test.cpp run_figures_test.cpp
               wave_run_analysis_test.cpp potential_flow_report_test.cpp potential_flow_motion_test.cpp
               ensemble_test.cpp)
target_link_libraries(wecopt_cli_tests PRIVATE wecopt_cli GTest::gtest_main)
target_compile_definitions(wecopt_cli_tests PRIVATE
  WECOPT_VALIDATION_DIR="${CMAKE_SOURCE_DIR}/studies/validation"
  WECOPT_CASES_DIR="${CMAKE_SOURCE_DIR}/studies/cases")
gtest_discover_tests(wecopt_cli_tests DISCOVERY_TIMEOUT 30 PROPERTIES ENVIRONMENT ${WECOPT_TEST_ENVIRONMENT} TIMEOUT 60)

# The quick tier under the default scheme, two cases at once: the report is
# written and the exit status says whether a band was missed. Under 5
# minutes on 2 cores.
add_test(NAME validate_quick_tier
  COMMAND ${CMAKE_COMMAND} -DWECOPT=$<TARGET_FILE:wecopt> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/validate-quick
          -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_quick.cmake)
set_tests_properties(validate_quick_tier PROPERTIES ENVIRONMENT "${WECOPT_TEST_ENVIRONMENT}" TIMEOUT 300)

# `wecopt compare`: Spearman's rho, the matching and the 2-SE rule, the heat
# map, and the command on a real store and a study's export.
add_executable(wecopt_compare_tests compare_statistics_test.cpp compare_heat_map_test.cpp compare_command_test.cpp)
target_link_libraries(wecopt_compare_tests PRIVATE wecopt_cli GTest::gtest_main)
target_compile_definitions(wecopt_compare_tests PRIVATE WECOPT_STUDIES_DIR="${CMAKE_SOURCE_DIR}/studies")
gtest_discover_tests(wecopt_compare_tests DISCOVERY_TIMEOUT 30 PROPERTIES ENVIRONMENT ${WECOPT_TEST_ENVIRONMENT} TIMEOUT 60)
