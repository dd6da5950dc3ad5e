file(GLOB WECOPT_SOLVER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(solver_tests ${WECOPT_SOLVER_TESTS})
target_link_libraries(solver_tests PRIVATE wecopt_solver GTest::gtest_main)
gtest_discover_tests(solver_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT ${WECOPT_TEST_ENVIRONMENT} TIMEOUT 600)
