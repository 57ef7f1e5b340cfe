find_package(Qhull 8 REQUIRED)
srps_library(grasping
  SOURCES
    friction_cone.cpp
    contact_wrenches.cpp
    wrench_space.cpp
    convex_hull.cpp
    grasp_quality.cpp
    star_equilibrium.cpp
    grasp_file.cpp
    l1_three_contacts.cpp
    linf_incremental.cpp
    grasp_evaluator.cpp
    force_closure_certificate.cpp
    grasp_star.cpp
    cone_refinement.cpp
    fingertip_seat.cpp
    corner_triplets.cpp
    star_centre.cpp
    star_search.cpp
    contact_regions.cpp
    star_family.cpp
    palm_placement.cpp
    grasp_planner.cpp
    plan_diagnosis.cpp
    scene_grasp_planning.cpp
    grasp_plan_file.cpp
  PUBLIC_DEPS srps::modeling Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPS Qhull::qhull_r)
