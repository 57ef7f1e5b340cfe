find_package(GTest REQUIRED)
include(GoogleTest)

# Real meshes from libcgal-demo are read in place from its tarball, unpacked once per build tree.
set(SRPS_CGAL_DATA_TARBALL /usr/share/doc/libcgal-dev/data.tar.gz)
set(SRPS_TEST_DATA_DIR ${PROJECT_BINARY_DIR}/test-data)
if(EXISTS ${SRPS_CGAL_DATA_TARBALL} AND NOT EXISTS ${SRPS_TEST_DATA_DIR}/cgal/data/meshes)
  file(MAKE_DIRECTORY ${SRPS_TEST_DATA_DIR}/cgal)
  file(ARCHIVE_EXTRACT INPUT ${SRPS_CGAL_DATA_TARBALL} DESTINATION ${SRPS_TEST_DATA_DIR}/cgal
       PATTERNS data/meshes)
endif()

# srps_test(NAME [COST C] SOURCES ... DEPS ...): one GoogleTest executable, its cases registered
# in ctest. ctest starts tests of a higher COST first; a fresh build has no timings of its own, so
# executables whose tests are long give a COST, lest the longest run last with one core idle.
# The headers nearly every test includes are precompiled once per executable instead of parsed
# once per source file. GCC 12 then reports libstdc++'s own inlined string copies as out of bounds
# or overflowing (false positives it does not report without the precompiled header), so those
# two warnings are off in the tests. The tests' own code is assertions and small reference
# computations, built at -O1; the suite runs as fast and the code under test keeps its build's
# level. Measured (Release, GCC 12, CPU s): modeling_tests 156 → 124 with the precompiled header,
# → 100 with -O1 too; all test executables 700 → 414. They are also compiled as unity builds,
# eight files to a translation unit, so that the code each file's headers instantiate is built
# once per batch: the test objects 347 → 183 CPU s. A file's helpers in its anonymous namespace
# therefore need names no other file of its executable uses; helpers several files share live
# in headers (tests/support, simulation_support.hpp).
function(srps_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} srps_test_support GTest::gtest_main GTest::gmock)
  srps_warnings(${name})
  target_precompile_headers(${name} PRIVATE
    <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <Eigen/Geometry>
    <algorithm> <array> <cmath> <cstddef> <cstdint> <filesystem> <fstream> <limits> <memory>
    <numbers> <optional> <random> <sstream> <stdexcept> <string> <vector>)
  target_compile_options(${name} PRIVATE -O1
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds -Wno-stringop-overflow>)
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES COST ${ARG_COST})
endfunction()

add_library(srps_test_support STATIC support/test_data.cpp)
target_include_directories(srps_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(srps_test_support PUBLIC GTest::gtest)
# Defaults baked in so that a test binary run by hand finds its data too; the environment
# variables SRPS_CGAL_MESHES and SRPS_DATA override them.
target_compile_definitions(srps_test_support PRIVATE
  SRPS_DEFAULT_CGAL_MESHES="${SRPS_TEST_DATA_DIR}/cgal/data/meshes"
  SRPS_DEFAULT_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
srps_warnings(srps_test_support)

# The ThreadSanitizer build needs only the tests of the code that runs threads: the visual hull,
# camera refinement, the depth maps, recognition, the ray caster's concurrent queries and the evaluators'
# concurrent calls. Building the rest there would double its compile time for nothing, so that
# build asks for this set alone. The carved YCB recognition statistic is left out: it runs only
# the visual hull's and recognition's threads, which the tests here run, and took 84 of the
# part's 195 test CPU seconds.
set(SRPS_TEST_SET "all" CACHE STRING "Which tests to build: all, or concurrency (see above)")
if(SRPS_TEST_SET STREQUAL "concurrency")
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
  srps_test(concurrency_tests
    SOURCES
      modeling/geometry/ray_caster_test.cpp
      perception/recognition_test.cpp
      carving/visual_hull_test.cpp
      carving/camera_refinement_test.cpp
      carving/depth_maps_test.cpp
      grasping/evaluation/l1_three_contacts_test.cpp
      grasping/evaluation/linf_incremental_test.cpp
    DEPS srps::carving srps::perception srps::grasping ${OpenCV_LIBS})
  return()
elseif(NOT SRPS_TEST_SET STREQUAL "all")
  message(FATAL_ERROR "SRPS_TEST_SET is all or concurrency, not '${SRPS_TEST_SET}'")
endif()

# A project of its own builds against the installed package and uses it (tests/cmake_consumer).
# It needs the package, which is built of shared libraries (the sanitizer builds are static).
if(BUILD_SHARED_LIBS)
  add_test(NAME package.cmake_consumer
           COMMAND ${CMAKE_COMMAND} -DSRPS_BUILD=${PROJECT_BINARY_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cmake_consumer -DGENERATOR=${CMAKE_GENERATOR}
                   -DCXX=${CMAKE_CXX_COMPILER} -DCUBE=${SRPS_TEST_DATA_DIR}/cgal/data/meshes/cube.off
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_consumer/run_consumer.cmake)
  set_tests_properties(package.cmake_consumer PROPERTIES SKIP_REGULAR_EXPRESSION "consumer skipped:")
endif()

# The Python module's tests (pytest), on the module as built, beside the command they compare with.
if(TARGET srps_python)
  add_test(NAME python.pytest
           COMMAND ${SRPS_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
    "PYTHONPATH=${SRPS_PYTHON_DIR};SRPS_SOURCE_DIR=${PROJECT_SOURCE_DIR};SRPS_BIN=$<TARGET_FILE:srps>;SRPS_CGAL_MESHES=${SRPS_TEST_DATA_DIR}/cgal/data/meshes")
endif()

add_subdirectory(modeling)
add_subdirectory(perception)
add_subdirectory(carving)
add_subdirectory(grasping)
add_subdirectory(control)
add_subdirectory(apps)
add_subdirectory(regression)
if(SRPS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
