file(GLOB WECOPT_TANK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tank_tests ${WECOPT_TANK_TESTS})
target_link_libraries(tank_tests PRIVATE wecopt_solver wecopt_waves GTest::gtest_main)
gtest_discover_tests(tank_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
