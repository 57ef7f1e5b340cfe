find_package(Qhull 8 REQUIRED)
srps_library(grasping
  SOURCES
    friction_cone.cpp
    contact_wrenches.cpp
    wrench_space.cpp
    convex_hull.cpp
    grasp_quality.cpp
  PUBLIC_DEPS srps::modeling Eigen3::Eigen
  PRIVATE_DEPS Qhull::qhull_r)
