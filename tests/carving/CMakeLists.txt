# OpenCV draws the synthetic silhouettes: an independent path from the carving code.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
# OctoMap reads the written trees back in the tests: the library's own reader as the reference.
find_package(octomap 1.9 REQUIRED)
# The real data sets are carved here, among the suite's longest tests: they start first.
srps_test(carving_tests
  COST 10
  SOURCES
    visual_hull_test.cpp
    silhouette_distance_test.cpp
    surface_colours_test.cpp
    carving_output_test.cpp
    photo_hull_test.cpp
    depth_fusion_test.cpp
    depth_maps_test.cpp
    stereo_real_data_test.cpp
    model_accuracy_test.cpp
    face_observation_test.cpp
    carving_regression_test.cpp
    silhouette_coverage_test.cpp
    camera_refinement_test.cpp
    carved_recognition_test.cpp
  DEPS srps::carving srps::perception ${OpenCV_LIBS} ${OCTOMAP_LIBRARIES} nlohmann_json::nlohmann_json)
target_include_directories(carving_tests SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
# The regression test reads data/regression/carving.json.
target_compile_definitions(carving_tests PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
