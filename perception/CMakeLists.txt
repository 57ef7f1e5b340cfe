# OpenCV stays private: perception's headers expose only Eigen and our own types.
# aruco (ChArUco boards) comes from the contrib modules (libopencv-contrib-dev).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d aruco)
# PCL (recognition and point clouds) stays private too. VTK's config, which PCL pulls in, needs
# MPI's C target to exist first (DESIGN.md, known build pitfalls).
find_package(MPI COMPONENTS C)
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search features filters registration sample_consensus segmentation)
srps_library(perception
  FOLDER perception
  SOURCES
    calibration.cpp
    camera.cpp
    camera_yaml.cpp
    image.cpp
    detail/backdrop_clearing.cpp
    contour_masks.cpp
    multiview_dataset.cpp
    detail/colmap_dataset.cpp
    detail/pmvs_dataset.cpp
    overlay_meshes.cpp
    overlay_renderer.cpp
    point_cloud.cpp
    planar_recognition.cpp
    procedural_texture.cpp
    detail/nearest_points.cpp
    detail/pose_consensus.cpp
    recognition.cpp
    silhouette.cpp
  PUBLIC_DEPS srps::modeling Eigen3::Eigen
  PRIVATE_DEPS ${OpenCV_LIBS} ${PCL_LIBRARIES} yaml-cpp)
target_include_directories(srps_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(srps_perception PRIVATE ${PCL_DEFINITIONS})
# GCC 12 reports false -Warray-bounds inside Eigen's SSE loads of 3-float vectors that PCL's
# registration templates instantiate (the reported accesses are inside Eigen's own headers).
set_source_files_properties(recognition.cpp PROPERTIES COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
