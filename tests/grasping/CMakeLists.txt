srps_test(grasping_tests
  SOURCES
    friction_cone_test.cpp
    grasp_quality_test.cpp
    grasp_file_test.cpp
    grasp_plan_file_test.cpp
    scene_grasp_planning_test.cpp
    star_equilibrium_test.cpp
    l1_three_contacts_test.cpp
    linf_incremental_test.cpp
    grasp_star_test.cpp
    star_search_test.cpp
    star_family_test.cpp
    contact_regions_test.cpp
    star_centre_test.cpp
    fingertip_seat_test.cpp
    force_closure_certificate_test.cpp
    grasp_evaluator_test.cpp
    cone_refinement_test.cpp
    corner_triplets_test.cpp
    grasp_planner_test.cpp
    plan_diagnosis_test.cpp
    planning_fixture.cpp
    planning_scene.cpp
    pitted_prism.cpp
  DEPS srps::grasping nlohmann_json::nlohmann_json)
# The planning tests read the shipped hand description.
target_compile_definitions(grasping_tests PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
