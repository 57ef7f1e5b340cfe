srps_library(control
  SOURCES
    lexer.cpp
    parser.cpp
    printer.cpp
    checker.cpp
  PUBLIC_DEPS srps::modeling Eigen3::Eigen)
