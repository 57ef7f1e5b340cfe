# OpenCV draws the synthetic silhouettes: an independent path from the carving code.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
srps_test(carving_tests
  SOURCES
    visual_hull_test.cpp
  DEPS srps::carving ${OpenCV_LIBS})
