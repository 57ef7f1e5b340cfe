# OpenCV stays private: perception's headers expose only Eigen and our own types.
# aruco (ChArUco boards) comes from the contrib modules (libopencv-contrib-dev).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
srps_library(perception
  SOURCES
    calibration.cpp
    camera.cpp
    camera_yaml.cpp
    image.cpp
    backdrop_clearing.cpp
    contour_masks.cpp
    multiview_dataset.cpp
    colmap_dataset.cpp
    pmvs_dataset.cpp
    overlay_meshes.cpp
    overlay_renderer.cpp
    silhouette.cpp
  PUBLIC_DEPS srps::modeling Eigen3::Eigen
  PRIVATE_DEPS ${OpenCV_LIBS})
