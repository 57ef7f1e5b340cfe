find_package(Qhull 8 REQUIRED)
# grasping is two libraries in a one-way order, each of its folder: evaluation (§5: wrench
# spaces, ε, force closure, the grasp file) ← planning (§4: seats, stars, the planner, the grasps
# file), which ranks what it finds by the evaluation.
srps_library(grasping_evaluation
  FOLDER grasping/evaluation
  SOURCES
    evaluation/detail/friction_cone.cpp
    evaluation/detail/contact_wrenches.cpp
    evaluation/wrench_space.cpp
    evaluation/detail/convex_hull.cpp
    evaluation/grasp_quality.cpp
    evaluation/star_equilibrium.cpp
    evaluation/grasp_file.cpp
    evaluation/detail/l1_three_contacts.cpp
    evaluation/detail/linf_incremental.cpp
    evaluation/grasp_evaluator.cpp
    evaluation/force_closure_certificate.cpp
    evaluation/cone_refinement.cpp
  PUBLIC_DEPS srps::modeling Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS Qhull::qhull_r)
srps_library(grasping_planning
  FOLDER grasping/planning
  SOURCES
    planning/grasp_star.cpp
    planning/fingertip_seat.cpp
    planning/detail/corner_triplets.cpp
    planning/detail/star_centre.cpp
    planning/star_search.cpp
    planning/detail/contact_regions.cpp
    planning/star_family.cpp
    planning/palm_placement.cpp
    planning/grasp_planner.cpp
    planning/detail/plan_diagnosis.cpp
    planning/scene_grasp_planning.cpp
    planning/grasp_plan_file.cpp
  PUBLIC_DEPS srps::grasping_evaluation srps::modeling Eigen3::Eigen nlohmann_json::nlohmann_json)
srps_module(grasping srps::grasping_evaluation srps::grasping_planning)
