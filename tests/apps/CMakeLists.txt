# OpenCV writes the error matrix's images.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
# The commands' tests run the binary on real data sets, the suite's longest: they start first.
srps_test(srps_cli_tests
  COST 10
  SOURCES srps_cli_test.cpp srps_run_cli_test.cpp srps_compile_cli_test.cpp srps_pipeline_cli_test.cpp srps_dataset_formats_cli_test.cpp srps_recognize_cli_test.cpp
          srps_error_matrix_test.cpp srps_determinism_test.cpp
  DEPS nlohmann_json::nlohmann_json Eigen3::Eigen srps::perception TinyGLTF::TinyGLTF ${OpenCV_LIBS})
target_compile_definitions(srps_cli_tests PRIVATE SRPS_BINARY="$<TARGET_FILE:srps>" SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(srps_cli_tests srps)
