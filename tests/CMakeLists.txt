# One GoogleTest file per source file it tests, in folders mirroring the sources.
# A test whose name contains "long" (file *_long_test.cpp) carries the ctest label `long`
# and is left out of the default suite (ctest -LE long); run it with ctest -L long.
include(GoogleTest)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE athletics_sim athletics_pipeline GTest::gtest_main)
  target_link_libraries(${test_name} PRIVATE athletics_render embree OpenEXR::OpenEXR)  # render tests use render/src
  target_include_directories(${test_name} PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/pipeline/src ${CMAKE_SOURCE_DIR}/sim/src
                             ${CMAKE_SOURCE_DIR}/render/src ${HDF5_INCLUDE_DIRS})
  target_include_directories(${test_name} SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_link_libraries(${test_name} PRIVATE ${Simbody_LIBRARIES} ${HDF5_C_LIBRARIES})
  target_compile_definitions(${test_name} PRIVATE ATHLETICS_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(test_name MATCHES "_long_test$")
    gtest_discover_tests(${test_name} PROPERTIES LABELS long DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The tuning tools' own tests (tests/tools/*_test.py, Python's unittest).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB TOOL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*_test.py)
foreach(tool_test ${TOOL_TESTS})
  get_filename_component(test_name ${tool_test} NAME_WE)
  add_test(NAME ${test_name} COMMAND Python3::Interpreter ${tool_test})
  set_tests_properties(${test_name} PROPERTIES ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)  # no __pycache__ in the source tree
endforeach()

# Benchmarks are programs, not tests: build/bin/bench_*. See BENCHMARKS.md.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
foreach(bench_source ${BENCH_SOURCES})
  get_filename_component(bench_name ${bench_source} NAME_WE)
  add_executable(${bench_name} ${bench_source})
  target_link_libraries(${bench_name} PRIVATE athletics_sim athletics_pipeline ${Simbody_LIBRARIES})
  target_include_directories(${bench_name} PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)
  if(bench_name STREQUAL "bench_render")  # compares the integrator with raw Embree calls
    target_link_libraries(${bench_name} PRIVATE athletics_render embree TBB::tbb)
    target_include_directories(${bench_name} PRIVATE ${CMAKE_SOURCE_DIR}/render/src)
  endif()
  target_include_directories(${bench_name} SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
endforeach()
