find_package(benchmark REQUIRED)
# Built with the project, never registered with ctest: run by hand, see docs/benchmarks.md.
add_executable(modeling_bench mesh_io_bench.cpp ray_caster_bench.cpp)
target_link_libraries(modeling_bench PRIVATE srps::modeling srps_test_support benchmark::benchmark_main)
srps_warnings(modeling_bench)

# Grasp evaluation: each fast exact method timed against the one-Qhull-call baseline in the same binary.
add_executable(grasping_bench l1_eval_bench.cpp linf_eval_bench.cpp)
target_link_libraries(grasping_bench PRIVATE srps::grasping benchmark::benchmark_main)
srps_warnings(grasping_bench)

# Visual hull: hierarchical against the dense loop on the same leaves; the photo hull's time.
add_executable(carving_bench visual_hull_bench.cpp)
target_link_libraries(carving_bench PRIVATE srps::carving srps_test_support benchmark::benchmark_main)
srps_warnings(carving_bench)
