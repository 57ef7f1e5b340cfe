# The srps Python module (pybind11), importable from <build>/python and installed beside the
# libraries. It only wires the libraries' entry points to Python, as the command does.
#
# The module is for the Python that scripts/install-deps.sh equips (Debian's: python3-dev,
# pybind11-dev, python3-numpy, python3-pytest), not whichever python3 comes first on PATH: a
# version manager's interpreter there has neither NumPy nor pytest. -DPython3_EXECUTABLE=... picks
# another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# The module imports NumPy and its tests run under pytest: a Python without them is named now rather
# than by a failing import at test time.
set(srps_python_needs numpy)
if(SRPS_BUILD_TESTS)
  list(APPEND srps_python_needs pytest)
endif()
foreach(python_package IN LISTS srps_python_needs)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ${python_package}"
                  RESULT_VARIABLE python_import_failed OUTPUT_QUIET ERROR_QUIET)
  if(python_import_failed)
    message(FATAL_ERROR "The Python for the srps module (${Python3_EXECUTABLE}) cannot import "
                        "${python_package}: run scripts/install-deps.sh, pass "
                        "-DPython3_EXECUTABLE=<a python with numpy and pytest>, or leave the module "
                        "out with -DSRPS_BUILD_PYTHON=OFF.")
  endif()
endforeach()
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
