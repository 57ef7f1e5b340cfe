# ROS's URDF parser reads back what robotUrdf writes: an independent reader of the format.
find_package(urdfdom REQUIRED)
srps_test(modeling_tests
  SOURCES
    atomic_file_test.cpp
    input_file_test.cpp
    object_library_test.cpp
    surface_samples_test.cpp
    mesh_io_test.cpp
    ray_caster_test.cpp
    mesh_topology_test.cpp
    mesh_self_intersection_test.cpp
    hole_filling_test.cpp
    mesh_measures_test.cpp
    vertex_normals_test.cpp
    concave_corners_test.cpp
    mesh_from_occupancy_test.cpp
    fingertip_contact_test.cpp
    mesh_corpus_test.cpp
    dh_chain_test.cpp
    puma560_test.cpp
    robot_description_test.cpp
    hand_model_test.cpp
    finger_ik_test.cpp
    collision_world_test.cpp
    sharp_edges_test.cpp
    scene_test.cpp
    scene_writer_test.cpp
    robot_collision_test.cpp
    robot_urdf_test.cpp
    roll_pitch_yaw_test.cpp
  DEPS srps::modeling urdfdom::urdfdom_model)
# The robot description test reads the shipped data/robots/*.yaml.
target_compile_definitions(modeling_tests PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
