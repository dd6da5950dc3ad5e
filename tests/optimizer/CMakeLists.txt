file(GLOB _optimizer_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(optimizer_tests ${_optimizer_tests})
target_link_libraries(optimizer_tests PRIVATE wecopt_optimizer GTest::gtest_main)
gtest_discover_tests(optimizer_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT ${WECOPT_TEST_ENVIRONMENT})
