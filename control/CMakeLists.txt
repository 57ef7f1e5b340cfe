srps_library(control
  SOURCES
    lexer.cpp
    parser.cpp
    printer.cpp
    checker.cpp
    contact_force.cpp
    holding.cpp
    simulator.cpp
    interpreter.cpp
  PUBLIC_DEPS srps::modeling Eigen3::Eigen)
