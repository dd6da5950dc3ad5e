file(GLOB WECOPT_WAVES_TEST_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(wecopt_waves_tests ${WECOPT_WAVES_TEST_SRC})
target_link_libraries(wecopt_waves_tests PRIVATE wecopt_waves GTest::gtest_main)
gtest_discover_tests(wecopt_waves_tests PROPERTIES ENVIRONMENT ${WECOPT_TEST_ENVIRONMENT})
