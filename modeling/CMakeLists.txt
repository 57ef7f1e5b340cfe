# OpenMesh (quadric decimation) stays private, inside mesh_from_occupancy.cpp.
find_package(OpenMesh REQUIRED)
srps_library(modeling
  SOURCES
    atomic_file.cpp
    input_file.cpp
    geometry/mesh_io.cpp
    geometry/off_format.cpp
    geometry/ply_format.cpp
    geometry/obj_format.cpp
    geometry/stl_format.cpp
    geometry/polygon_triangulation.cpp
    geometry/text_cursor.cpp
    geometry/mesh_topology.cpp
    geometry/mesh_measures.cpp
    geometry/vertex_normals.cpp
    geometry/concave_corners.cpp
    geometry/ray_caster.cpp
    geometry/fingertip_contact.cpp
    geometry/primitive_meshes.cpp
    geometry/mesh_from_occupancy.cpp
    geometry/mesh_report.cpp
    robots/dh_chain.cpp
    robots/puma560.cpp
    robots/description_reader.cpp
    robots/robot_description.cpp
    robots/hand_model.cpp
    robots/hand_description.cpp
    robots/finger_ik.cpp
    world/collision_world.cpp
    world/shape_distance.cpp
    world/scene.cpp
    world/scene_entry_reader.cpp
    world/scene_description.cpp
    world/object_library.cpp
    world/scene_writer.cpp
    world/robot_collision.cpp
    world/robot_clearance.cpp
    robots/robot_model.cpp
    geometry/sharp_edges.cpp
    geometry/surface_samples.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS embree yaml-cpp fcl OpenMeshTools)
