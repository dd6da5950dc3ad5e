# Each module keeps its tests in tests/<module>/ with its own CMakeLists.txt.
include(GoogleTest)
# ctest runs two tests at once (scripts/test.sh, -j2) on a 2-core machine. A
# solver run left to OpenMP's default takes both cores, so two of them put
# four threads on two cores, and every barrier of a step then waits for a
# descheduled thread's next time slice: a still tank of 800 particles took
# 184 s in CI. One thread per test keeps each core busy with one test; a
# test that wants more threads asks for them (RunOptions::threads).
set(WECOPT_TEST_ENVIRONMENT OMP_NUM_THREADS=1)
file(GLOB _test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${_test_dirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
