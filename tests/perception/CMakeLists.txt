# The tests use OpenCV directly as an independent reference (projectPoints, decomposeProjectionMatrix,
# FileStorage, drawing synthetic scenes).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
srps_test(perception_tests
  SOURCES
    calibration_test.cpp
    backdrop_clearing_test.cpp
    camera_test.cpp
    multiview_dataset_test.cpp
    overlay_renderer_test.cpp
    silhouette_test.cpp
    recognition_test.cpp
    pose_consensus_test.cpp
    nearest_points_test.cpp
    point_cloud_test.cpp
    planar_recognition_test.cpp
    procedural_texture_test.cpp
  DEPS srps::perception ${OpenCV_LIBS})
