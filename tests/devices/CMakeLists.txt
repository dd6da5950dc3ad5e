file(GLOB WECOPT_DEVICES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(devices_tests ${WECOPT_DEVICES_TESTS})
target_link_libraries(devices_tests PRIVATE wecopt_devices GTest::gtest_main)
gtest_discover_tests(devices_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
