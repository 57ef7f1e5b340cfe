# ROS's URDF parser reads back what robotUrdf writes: an independent reader of the format.
find_package(urdfdom REQUIRED)
srps_test(modeling_tests
  SOURCES
    atomic_file_test.cpp
    available_memory_test.cpp
    input_file_test.cpp
    world/object_library_test.cpp
    geometry/surface_samples_test.cpp
    geometry/convex_hull_test.cpp
    geometry/mesh_io_test.cpp
    geometry/ray_caster_test.cpp
    geometry/mesh_topology_test.cpp
    geometry/mesh_self_intersection_test.cpp
    geometry/hole_filling_test.cpp
    geometry/mesh_measures_test.cpp
    geometry/vertex_normals_test.cpp
    geometry/concave_corners_test.cpp
    geometry/mesh_from_occupancy_test.cpp
    geometry/mesh_decimation_test.cpp
    geometry/fingertip_contact_test.cpp
    geometry/mesh_corpus_test.cpp
    robots/dh_chain_test.cpp
    robots/puma560_test.cpp
    robots/robot_description_test.cpp
    robots/hand_model_test.cpp
    robots/finger_ik_test.cpp
    world/collision_world_test.cpp
    geometry/sharp_edges_test.cpp
    world/scene_test.cpp
    world/scene_writer_test.cpp
    world/robot_collision_test.cpp
    world/robot_urdf_test.cpp
    geometry/roll_pitch_yaw_test.cpp
  DEPS srps::modeling urdfdom::urdfdom_model)
# The robot description test reads the shipped data/robots/*.yaml.
target_compile_definitions(modeling_tests PRIVATE SRPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
