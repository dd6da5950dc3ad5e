# Devices (OWC, overtopping): geometry builders and figures of merit made
# from the solver's public pieces (case sections, walls, monitors).
file(GLOB WECOPT_DEVICES_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wecopt_devices STATIC ${WECOPT_DEVICES_SRC})
target_include_directories(wecopt_devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wecopt_devices PUBLIC wecopt_solver wecopt_waves nlohmann_json::nlohmann_json)
