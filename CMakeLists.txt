cmake_minimum_required(VERSION 3.22)
# C is enabled because VTK's config, which PCL's pulls in, links VTK::mpi against MPI::MPI_C:
# without C, configuring fails there (DESIGN.md, known build pitfalls).
project(srps VERSION 0.1.0 DESCRIPTION "images in, verified dextrous grasp and robot program out"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
include(GNUInstallDirs)

# Shared libraries by default: an installed srps::grasping then carries its private dependencies
# (PCL, VTK, OpenCV, FCL, Embree, OctoMap, Qhull, CGAL) inside itself, so that a project
# linking it needs none of them found again, and the Python module can link the same libraries.
option(BUILD_SHARED_LIBS "Build srps's libraries as shared libraries" ON)
if(BUILD_SHARED_LIBS)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # object libraries that go into the shared ones
endif()
# Installed programs and libraries find srps's libraries beside them wherever the tree is moved.
file(RELATIVE_PATH SRPS_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})

option(SRPS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SRPS_BUILD_BENCHMARKS "Build the Google Benchmark targets (never run by ctest)" ON)
option(SRPS_BUILD_PYTHON "Build the srps Python module (pybind11)" ON)
option(SRPS_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
set(SRPS_SANITIZE "" CACHE STRING
    "Sanitizers every target is built with: address,undefined or thread (empty: none)")

# A sanitizer build stops at the first finding, so that a test fails on it instead of printing it.
if(SRPS_SANITIZE)
  add_compile_options(-fsanitize=${SRPS_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SRPS_SANITIZE})
endif()
if(SRPS_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SRPS_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++")
endif()
# libFuzzer steers by coverage: `full` instruments every library the targets reach (edges,
# comparisons, calls: what real fuzzing wants, scripts/fuzz.sh); `harness` only the fuzz targets'
# own sources, enough for libFuzzer to run its seeds and blind mutations of them, for the build
# that also runs the whole suite and smoke-tests the targets for seconds (instrumenting every
# library for that made its compiles about 9 % slower: recognition.cpp 64.6 s against 59.4 s).
set(SRPS_FUZZ_COVERAGE "full" CACHE STRING "Coverage instrumentation for the fuzz targets: full or harness")
if(SRPS_BUILD_FUZZERS AND SRPS_FUZZ_COVERAGE STREQUAL "full")
  add_compile_options(-fsanitize=fuzzer-no-link)
elseif(SRPS_BUILD_FUZZERS AND NOT SRPS_FUZZ_COVERAGE STREQUAL "harness")
  message(FATAL_ERROR "SRPS_FUZZ_COVERAGE is full or harness, not '${SRPS_FUZZ_COVERAGE}'")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(TinyGLTF REQUIRED)  # scene.glb (Debian ships TinyGLTF as a shared library)
# The sanitizer builds are Debug builds at -O2, which CGAL's end-of-configuration notice about
# Debug builds (read at the top level, so set here) does not know.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(fcl 0.7 REQUIRED)
find_package(Threads REQUIRED)

# Warnings on our own targets only; third-party headers come in as SYSTEM. They are errors when
# SRPS_WERROR is on, as CI builds: off by default, so that a newer compiler's new warnings do not
# stop a user's build. GCC 12 reports false -Wrestrict overlaps inside libstdc++'s string
# concatenation at -O3 (GCC bug 105329), so that one warning is off.
option(SRPS_WERROR "Treat warnings in srps's own code as errors" OFF)
function(srps_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${SRPS_WERROR}>:-Werror>
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()

# srps_library(NAME FOLDER folder SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...) defines srps_<name>
# and its alias srps::<name>, the library of one folder of the source tree (a module, or a sub-area
# of one with its own folder). Its public headers are the folder's own *.hpp; a detail/ folder
# beside them holds the headers that only the folder's sources include.
function(srps_library name)
  cmake_parse_arguments(ARG "" "FOLDER" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(srps_${name} ${ARG_SOURCES})
  add_library(srps::${name} ALIAS srps_${name})
  # Sources include each other as "module/...": from the source tree while building, and from
  # include/srps once installed, where <srps/module/...> works as well.
  target_include_directories(srps_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/srps>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(srps_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(srps_${name} PROPERTIES EXPORT_NAME ${name} VERSION ${PROJECT_VERSION}
                        SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                        INSTALL_RPATH "$ORIGIN")
  srps_warnings(srps_${name})
  if(BUILD_SHARED_LIBS)
    install(TARGETS srps_${name} EXPORT srpsTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    file(GLOB headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${ARG_FOLDER}/*.hpp)
    install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/srps/${ARG_FOLDER})
  endif()
endfunction()

# srps_module(NAME PARTS ...): srps::<name>, a module made of the libraries of its sub-areas.
function(srps_module name)
  add_library(srps_${name} INTERFACE)
  add_library(srps::${name} ALIAS srps_${name})
  target_link_libraries(srps_${name} INTERFACE ${ARGN})
  set_target_properties(srps_${name} PROPERTIES EXPORT_NAME ${name})
  if(BUILD_SHARED_LIBS)
    install(TARGETS srps_${name} EXPORT srpsTargets)
  endif()
endfunction()

add_subdirectory(modeling)
add_subdirectory(perception)
add_subdirectory(carving)
add_subdirectory(grasping)
add_subdirectory(control)
add_subdirectory(apps/srps)
# The module links the shared libraries; sanitizer builds (static) leave it out, as Python would
# have to preload the sanitizer runtime.
if(SRPS_BUILD_PYTHON AND BUILD_SHARED_LIBS AND NOT SRPS_SANITIZE)
  add_subdirectory(apps/python)
endif()

# The package: `find_package(srps)` gives srps::modeling, ::perception, ::carving, ::grasping and
# ::control; their public headers expose only Eigen and nlohmann/json of the dependencies. It is
# made of the shared libraries: static ones would need every private dependency found again by
# the user's project.
if(BUILD_SHARED_LIBS)
  include(CMakePackageConfigHelpers)
  set(SRPS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/srps)
  install(EXPORT srpsTargets NAMESPACE srps:: DESTINATION ${SRPS_CMAKE_DIR})
  configure_package_config_file(cmake/srpsConfig.cmake.in ${PROJECT_BINARY_DIR}/srpsConfig.cmake
                                INSTALL_DESTINATION ${SRPS_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/srpsConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/srpsConfig.cmake ${PROJECT_BINARY_DIR}/srpsConfigVersion.cmake
          DESTINATION ${SRPS_CMAKE_DIR})
  install(DIRECTORY data/robots data/scenes data/programs DESTINATION ${CMAKE_INSTALL_DATADIR}/srps)
endif()

if(SRPS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SRPS_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
