# The srps Python module (pybind11), importable from <build>/python and installed beside the
# libraries. It only wires the libraries' entry points to Python, as the command does.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)
pybind11_add_module(srps_python
  srps_module.cpp
  numpy_conversion.cpp
  mesh_bindings.cpp
  grasp_evaluation_bindings.cpp
  grasp_planning_bindings.cpp
  robot_bindings.cpp
  carving_bindings.cpp
  program_bindings.cpp)
target_include_directories(srps_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(srps_python PRIVATE srps::modeling srps::perception srps::carving
                      srps::grasping srps::control)
target_compile_definitions(srps_python PRIVATE SRPS_VERSION="${PROJECT_VERSION}")
srps_warnings(srps_python)
set(SRPS_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "where the module is built")
set(SRPS_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the Python the module is for")
# Installed as <prefix>/lib/python3/dist-packages/srps*.so (Debian's layout), finding the
# libraries two folders up.
set(SRPS_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
file(RELATIVE_PATH SRPS_PYTHON_TO_LIB ${CMAKE_INSTALL_PREFIX}/${SRPS_PYTHON_INSTALL_DIR}
     ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(srps_python PROPERTIES OUTPUT_NAME srps LIBRARY_OUTPUT_DIRECTORY ${SRPS_PYTHON_DIR}
                      INSTALL_RPATH "$ORIGIN/${SRPS_PYTHON_TO_LIB}")
install(TARGETS srps_python LIBRARY DESTINATION ${SRPS_PYTHON_INSTALL_DIR})
