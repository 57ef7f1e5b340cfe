find_package(benchmark REQUIRED)
# Built with the project, never registered with ctest: run by hand, see docs/benchmarks.md.
add_executable(modeling_bench mesh_io_bench.cpp ray_caster_bench.cpp)
target_link_libraries(modeling_bench PRIVATE srps::modeling srps_test_support benchmark::benchmark_main)
srps_warnings(modeling_bench)
