# Wave theory and wave-record analysis: pure math, no SPH inside.
file(GLOB WECOPT_WAVES_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wecopt_waves STATIC ${WECOPT_WAVES_SRC})
target_include_directories(wecopt_waves PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wecopt_waves PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
