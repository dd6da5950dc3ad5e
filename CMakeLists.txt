cmake_minimum_required(VERSION 3.20)
project(wecopt VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WECOPT_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(WECOPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WECOPT_BUILD_BENCH "Build the benchmarks" ON)
# x86-64-v3 (AVX2, FMA): the neighbour loops run 4 doubles wide. Any x86
# server since about 2015 has it; set x86-64-v2 for an older machine.
set(WECOPT_ARCH "x86-64-v3" CACHE STRING "Value for -march in Release builds")

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -march=${WECOPT_ARCH}")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG -march=${WECOPT_ARCH}")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Nothing reads errno or floating-point trap flags. Without these, sqrt in
# the neighbour loops is a possible library call and the kernel's selects
# are branches, and those loops do not vectorise. Neither changes a value:
# no reassociation, IEEE results as before.
add_compile_options(-fno-math-errno -fno-trapping-math)
if(WECOPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)

# The solver version is part of every case's cache key: a change to the
# solver sources must never be answered by a result computed with old code.
file(GLOB_RECURSE WECOPT_SOLVER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/solver/*.cpp ${CMAKE_SOURCE_DIR}/solver/*.hpp)
list(SORT WECOPT_SOLVER_SOURCES)
# An edit to any of them re-runs this configure step, so the hash follows
# the contents and not only the list of files.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${WECOPT_SOLVER_SOURCES})
set(_hash_input "")
foreach(f ${WECOPT_SOLVER_SOURCES})
  file(SHA256 ${f} _h)
  string(APPEND _hash_input ${_h})
endforeach()
string(SHA256 WECOPT_SOLVER_HASH "${_hash_input}")
string(SUBSTRING ${WECOPT_SOLVER_HASH} 0 12 WECOPT_SOLVER_HASH)
set(WECOPT_SOLVER_VERSION "${PROJECT_VERSION}+${WECOPT_SOLVER_HASH}")
message(STATUS "wecopt solver version ${WECOPT_SOLVER_VERSION}")

# Modules, in dependency order. A module that is not there yet is skipped.
foreach(module solver optimizer db server cli web)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

if(WECOPT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(WECOPT_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
