# The study service: REST API, worker pool and static web files.
if(NOT TARGET PkgConfig::HTTPLIB)
  message(WARNING "cpp-httplib not found: the server is not built (scripts/install-deps.sh)")
  return()
endif()
file(GLOB WECOPT_SERVER_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/slurm/*.cpp)
add_library(wecopt_server STATIC ${WECOPT_SERVER_SRC})
target_include_directories(wecopt_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                         PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(wecopt_server PUBLIC wecopt_db wecopt_solver wecopt_optimizer PkgConfig::HTTPLIB
                                    PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(wecopt_server PRIVATE
                           WECOPT_DEFAULT_WEB_DIR="${CMAKE_SOURCE_DIR}/web")
# The OWC and overtopping study devices build their cases for the devices
# module's "device" section, so they come with it.
if(TARGET wecopt_devices)
  target_sources(wecopt_server PRIVATE src/devices/owc_device.cpp src/devices/overtopping_device.cpp
                                     src/devices/point_absorber_device.cpp)
  target_link_libraries(wecopt_server PUBLIC wecopt_devices)
  target_compile_definitions(wecopt_server PRIVATE WECOPT_HAVE_DEVICES)
endif()
