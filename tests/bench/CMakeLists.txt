find_package(benchmark REQUIRED)
# Built with the project, never registered with ctest: run by hand, see docs/benchmarks.md.
add_executable(modeling_bench mesh_io_bench.cpp ray_caster_bench.cpp mesh_analysis_bench.cpp)
target_link_libraries(modeling_bench PRIVATE srps::modeling srps_test_support benchmark::benchmark_main)
srps_warnings(modeling_bench)

# Grasp evaluation: each fast exact method timed against the one-Qhull-call baseline in the same binary.
# Grasp planning against random contact triples, on the meshes the planning tests use.
add_executable(grasping_bench l1_eval_bench.cpp linf_eval_bench.cpp grasp_planning_bench.cpp
               ${PROJECT_SOURCE_DIR}/tests/grasping/planning_scene.cpp)
target_link_libraries(grasping_bench PRIVATE srps::grasping srps_test_support benchmark::benchmark_main)
target_compile_definitions(grasping_bench PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
srps_warnings(grasping_bench)

# Overlay rendering and silhouettes at camera resolution (goals in the file's header).
add_executable(perception_bench overlay_bench.cpp)
target_link_libraries(perception_bench PRIVATE srps::perception srps_test_support benchmark::benchmark_main)
srps_warnings(perception_bench)

# Visual hull: hierarchical against the dense loop on the same leaves; the photo hull's time;
# model.bt grown from block states against OctoMap's insertion and prune().
find_package(octomap 1.9 REQUIRED)
add_executable(carving_bench visual_hull_bench.cpp octree_export_bench.cpp)
target_link_libraries(carving_bench PRIVATE srps::carving srps_test_support ${OCTOMAP_LIBRARIES}
                      benchmark::benchmark_main)
target_include_directories(carving_bench SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
srps_warnings(carving_bench)

# FK + full collision check of the arm and hand against a 20-body scene (goal ≤ 20 µs); PUMA IK (goal ≤ 2 µs).
add_executable(robot_collision_bench robot_collision_bench.cpp puma_ik_bench.cpp)
target_link_libraries(robot_collision_bench PRIVATE srps::modeling benchmark::benchmark_main)
target_compile_definitions(robot_collision_bench PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
srps_warnings(robot_collision_bench)

# FCL's narrow-phase solvers on CollisionWorld's distance query, side by side (time and agreement).
add_executable(fcl_distance_bench fcl_distance_bench.cpp)
target_link_libraries(fcl_distance_bench PRIVATE srps::modeling fcl benchmark::benchmark_main)
srps_warnings(fcl_distance_bench)

# Arm path planning: planArmPath against plain OMPL RRTConnect + PathSimplifier on 100 feasible
# queries in three cluttered scenes, and planArmPath's OMPL planners side by side (goals in the
# file's header). OMPL is found and linked as control/CMakeLists.txt does it.
find_package(ompl 1.5 REQUIRED)
find_library(SRPS_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
add_executable(path_planning_bench path_planning_bench.cpp)
target_link_libraries(path_planning_bench PRIVATE srps::control srps_test_support benchmark::benchmark_main
                      ${SRPS_OMPL_LIBRARY})
target_include_directories(path_planning_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_compile_definitions(path_planning_bench PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
srps_warnings(path_planning_bench)

# GRASPIN end to end on the five YCB objects standing on a table (goal: median ≤ 1 s per object).
add_executable(graspin_bench graspin_bench.cpp)
target_link_libraries(graspin_bench PRIVATE srps::control srps_test_support benchmark::benchmark_main)
target_compile_definitions(graspin_bench PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
srps_warnings(graspin_bench)

# 3-D recognition against OpenCV's point-pair-feature detector on the same scans, and on carved
# YCB models (goals in the file's header).
find_package(OpenCV 4 REQUIRED COMPONENTS core surface_matching imgproc)
add_executable(recognition_bench recognition_bench.cpp)
target_link_libraries(recognition_bench PRIVATE srps::carving srps::perception srps_test_support
                      benchmark::benchmark_main ${OpenCV_LIBS})
srps_warnings(recognition_bench)
