srps_test(grasping_tests
  SOURCES
    friction_cone_test.cpp
    grasp_quality_test.cpp
  DEPS srps::grasping)
