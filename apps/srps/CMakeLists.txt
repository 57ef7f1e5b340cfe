add_executable(srps
  main.cpp
  json_output.cpp
  mesh_report_json.cpp
  mesh_info_command.cpp
  eval_command.cpp
  robot_command.cpp
  check_command.cpp
  dataset_info_command.cpp
  calibrate_command.cpp
  overlay_command.cpp
  carve_command.cpp
  carve_report_json.cpp
  stage_progress.cpp
  pipeline_job.cpp
  pipeline_report.cpp
  scene_gltf.cpp
  pipeline_command.cpp
  regression_manifest.cpp
  regress_command.cpp
  recognize_command.cpp
  output_check.cpp
  command_suggestion.cpp
  number_checks.cpp
  trace_json.cpp
  robot_overlays.cpp
  demo_command.cpp
  plan_command.cpp
  grasp_planning_job.cpp
  demo_dataset.cpp
  grasp_picture.cpp
  run_command.cpp
  compile_command.cpp
  program_job.cpp
  scene_drawing.cpp)
target_link_libraries(srps PRIVATE srps::modeling srps::perception srps::carving srps::grasping srps::control CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp TinyGLTF::TinyGLTF)
target_compile_definitions(srps PRIVATE SRPS_VERSION="${PROJECT_VERSION}")
srps_warnings(srps)
# Every command includes CLI11 and nlohmann/json, whose inline code each file would compile again:
# compiled in batches of eight files the command builds in 73 s instead of 103 s on two cores.
set_target_properties(srps PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
set_target_properties(srps PROPERTIES INSTALL_RPATH "$ORIGIN/${SRPS_BIN_TO_LIB}")
install(TARGETS srps RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
