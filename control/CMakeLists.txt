# OMPL's config lists Boost's development libraries among OMPL_LIBRARIES, which Debian's
# libompl-dev does not pull in; libompl itself carries its run-time dependencies.
find_package(ompl 1.5 REQUIRED)
find_library(SRPS_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
srps_library(control
  FOLDER control
  SOURCES
    detail/lexer.cpp
    parser.cpp
    detail/printer.cpp
    checker.cpp
    contact_force.cpp
    holding.cpp
    detail/rigid_contact.cpp
    detail/finger_closing.cpp
    detail/nonnegative_least_squares.cpp
    motion_result.cpp
    simulator.cpp
    interpreter.cpp
    motion_certificate.cpp
    path_planner.cpp
    detail/goin_expansion.cpp
    graspin_expansion.cpp
    program_compiler.cpp
    scene_program.cpp
  PUBLIC_DEPS srps::grasping srps::modeling Eigen3::Eigen
  PRIVATE_DEPS ${SRPS_OMPL_LIBRARY})
# OMPL's headers stay inside path_planner.cpp.
target_include_directories(srps_control SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
