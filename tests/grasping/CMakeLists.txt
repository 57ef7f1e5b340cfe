srps_test(grasping_tests
  SOURCES
    evaluation/friction_cone_test.cpp
    evaluation/grasp_quality_test.cpp
    evaluation/grasp_file_test.cpp
    planning/grasp_plan_file_test.cpp
    planning/scene_grasp_planning_test.cpp
    evaluation/star_equilibrium_test.cpp
    evaluation/l1_three_contacts_test.cpp
    evaluation/linf_incremental_test.cpp
    planning/grasp_star_test.cpp
    planning/star_search_test.cpp
    planning/star_family_test.cpp
    planning/contact_regions_test.cpp
    planning/star_centre_test.cpp
    planning/fingertip_seat_test.cpp
    evaluation/force_closure_certificate_test.cpp
    evaluation/grasp_evaluator_test.cpp
    evaluation/cone_refinement_test.cpp
    planning/corner_triplets_test.cpp
    planning/grasp_planner_test.cpp
    planning/plan_diagnosis_test.cpp
    planning/planning_fixture.cpp
    planning_scene.cpp
    planning/pitted_prism.cpp
  DEPS srps::grasping nlohmann_json::nlohmann_json)
# The planning tests read the shipped hand description.
target_compile_definitions(grasping_tests PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
