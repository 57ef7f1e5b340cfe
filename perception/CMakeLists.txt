# OpenCV stays private: perception's headers expose only Eigen and our own types.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
srps_library(perception
  SOURCES
    camera.cpp
    camera_yaml.cpp
    contour_masks.cpp
    multiview_dataset.cpp
    silhouette.cpp
  PUBLIC_DEPS srps::modeling Eigen3::Eigen
  PRIVATE_DEPS ${OpenCV_LIBS})
