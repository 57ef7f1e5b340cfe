# OctoMap and OpenCV stay private: carving's headers expose only Eigen and our own types.
find_package(octomap 1.9 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d)
srps_library(carving
  FOLDER carving
  SOURCES
    carving_view.cpp
    leaf_lattice.cpp
    working_volume.cpp
    visual_hull.cpp
    detail/model_silhouette.cpp
    detail/pinhole.cpp
    camera_refinement.cpp
    surface_colours.cpp
    face_observation.cpp
    leaf_states.cpp
    detail/silhouette_distance.cpp
    carving_input.cpp
    detail/silhouette_coverage.cpp
    detail/octree_export.cpp
    cross_sections.cpp
    photo_hull.cpp
    depth_maps.cpp
    depth_fusion.cpp
    model_accuracy.cpp
    carve_model.cpp
  PUBLIC_DEPS srps::perception srps::modeling Eigen3::Eigen
  PRIVATE_DEPS ${OCTOMAP_LIBRARIES} ${OpenCV_LIBS} Threads::Threads)
target_include_directories(srps_carving SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
