srps_test(control_tests
  SOURCES
    lexer_test.cpp
    parser_test.cpp
    printer_test.cpp
    checker_test.cpp
    contact_force_test.cpp
    nonnegative_least_squares_test.cpp
    simulator_test.cpp
    path_planner_test.cpp
    program_compiler_test.cpp
    graspin_test.cpp
    example_program_test.cpp
  DEPS srps::control)
# The parser, printer and checker tests read the shipped data/programs/pick.srps.
target_compile_definitions(control_tests PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
