# libFuzzer targets (clang, SRPS_BUILD_FUZZERS=ON, usually with SRPS_SANITIZE=address,undefined).
# Each hands one kind of input to its reader; scripts/fuzz.sh gathers the seed corpora (seeds/,
# data/, real meshes) and runs them.
add_library(srps_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(srps_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
srps_warnings(srps_fuzz_support)

# srps_fuzzer(NAME SOURCE DEPS ... [DEFINES ...]) defines the executable fuzz_<NAME>.
function(srps_fuzzer name source)
  cmake_parse_arguments(ARG "" "" "DEPS;DEFINES" ${ARGN})
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS} srps_fuzz_support)
  target_compile_definitions(fuzz_${name} PRIVATE ${ARG_DEFINES})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  if(SRPS_FUZZ_COVERAGE STREQUAL "harness")
    target_compile_options(fuzz_${name} PRIVATE -fsanitize-coverage=inline-8bit-counters,pc-table)
  endif()
  srps_warnings(fuzz_${name})
  set_property(GLOBAL APPEND PROPERTY SRPS_FUZZERS fuzz_${name})
endfunction()

srps_fuzzer(program fuzz_program.cpp DEPS srps::control)
foreach(format off ply obj stl)
  string(SUBSTRING ${format} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${format} 1 -1 rest)
  srps_fuzzer(mesh_${format} fuzz_mesh.cpp DEPS srps::modeling
              DEFINES SRPS_FUZZ_MESH_READER=read${first}${rest})
endforeach()
srps_fuzzer(scene fuzz_scene.cpp DEPS srps::modeling)
srps_fuzzer(hand fuzz_hand.cpp DEPS srps::modeling)
srps_fuzzer(robot fuzz_robot.cpp DEPS srps::modeling)
srps_fuzzer(grasp fuzz_grasp.cpp DEPS srps::grasping)
srps_fuzzer(camera_yaml fuzz_camera_yaml.cpp DEPS srps::perception)
# OpenCV writes the data sets' images.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
foreach(format middlebury projection_matrices colmap pmvs)
  srps_fuzzer(dataset_${format} fuzz_dataset.cpp DEPS srps::perception ${OpenCV_LIBS}
              DEFINES SRPS_FUZZ_DATASET=${format})
endforeach()

get_property(fuzzers GLOBAL PROPERTY SRPS_FUZZERS)
add_custom_target(fuzzers DEPENDS ${fuzzers})
