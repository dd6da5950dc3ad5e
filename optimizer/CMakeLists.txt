# The study engine: turns a study into points to evaluate and decides the
# next ones. Knows nothing of SPH, SQL or HTTP.
file(GLOB WECOPT_OPTIMIZER_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wecopt_optimizer STATIC ${WECOPT_OPTIMIZER_SRC})
target_include_directories(wecopt_optimizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(wecopt_optimizer PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen
                                       PRIVATE PkgConfig::NLOPT Threads::Threads)
