add_executable(srps
  main.cpp
  json_output.cpp
  mesh_report_json.cpp
  mesh_info_command.cpp
  eval_command.cpp
  robot_command.cpp
  check_command.cpp
  dataset_info_command.cpp
  carve_command.cpp
  demo_command.cpp)
target_link_libraries(srps PRIVATE srps::modeling srps::perception srps::carving srps::grasping srps::control CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(srps PRIVATE SRPS_VERSION="${PROJECT_VERSION}")
srps_warnings(srps)
