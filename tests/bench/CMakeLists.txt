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

# Visual hull: hierarchical against the dense loop on the same leaves; the photo hull's time.
add_executable(carving_bench visual_hull_bench.cpp)
target_link_libraries(carving_bench PRIVATE srps::carving srps_test_support benchmark::benchmark_main)
srps_warnings(carving_bench)

# FK + full collision check of the arm and hand against a 20-body scene (goal ≤ 20 µs); PUMA IK (goal ≤ 2 µs).
add_executable(robot_collision_bench robot_collision_bench.cpp puma_ik_bench.cpp)
target_link_libraries(robot_collision_bench PRIVATE srps::modeling benchmark::benchmark_main)
target_compile_definitions(robot_collision_bench PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
srps_warnings(robot_collision_bench)
