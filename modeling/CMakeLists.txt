# Qhull stays private, inside convex_hull.cpp.
find_package(Qhull 8 REQUIRED)
# CGAL (Polygon Mesh Processing and Surface Mesh Simplification, header-only) stays private, inside
# the files that use it.
# They are built as objects of their own so that CGAL's compile options (-frounding-math, which
# its exact predicates need under GCC) and its defines reach them alone, not every file of the
# library; the objects go into srps_modeling_geometry.
find_package(CGAL 5.5 REQUIRED)
include(CGAL_Eigen3_support)  # the sparse solver that fairs filled holes
add_library(srps_modeling_cgal OBJECT geometry/detail/cgal_mesh.cpp geometry/detail/mesh_self_intersection.cpp
  geometry/hole_filling.cpp geometry/mesh_decimation.cpp)
target_include_directories(srps_modeling_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(srps_modeling_cgal PRIVATE CGAL::CGAL CGAL::Eigen3_support Eigen3::Eigen)
srps_warnings(srps_modeling_cgal)
# The default hand is built into the library, so that planning works from any folder.
file(READ ${PROJECT_SOURCE_DIR}/data/robots/hand.yaml SRPS_HAND_YAML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/robots/hand.yaml)
configure_file(robots/built_in_hand.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/built_in_hand.cpp @ONLY)
# modeling is four libraries in a one-way order, each of its folder: files and text ← geometry ←
# robots ← world (collision, scenes, URDF, which use both).
srps_library(modeling_io
  FOLDER modeling
  SOURCES
    atomic_file.cpp
    available_memory.cpp
    input_file.cpp)
srps_library(modeling_geometry
  FOLDER modeling/geometry
  SOURCES
    geometry/mesh.cpp
    geometry/mesh_io.cpp
    geometry/detail/off_format.cpp
    geometry/detail/ply_format.cpp
    geometry/detail/obj_format.cpp
    geometry/detail/stl_format.cpp
    geometry/detail/polygon_triangulation.cpp
    geometry/detail/text_cursor.cpp
    geometry/mesh_topology.cpp
    geometry/mesh_measures.cpp
    geometry/vertex_normals.cpp
    geometry/concave_corners.cpp
    geometry/ray_caster.cpp
    geometry/detail/embree_errors.cpp
    geometry/detail/triangle_closest_point.cpp
    geometry/detail/morton_order.cpp
    geometry/fingertip_contact.cpp
    geometry/primitive_meshes.cpp
    geometry/mesh_from_occupancy.cpp
    geometry/mesh_report.cpp
    geometry/sharp_edges.cpp
    geometry/surface_samples.cpp
    geometry/convex_hull.cpp
  PUBLIC_DEPS srps::modeling_io Eigen3::Eigen
  PRIVATE_DEPS embree srps_modeling_cgal Qhull::qhull_r)
srps_library(modeling_robots
  FOLDER modeling/robots
  SOURCES
    robots/detail/description_reader.cpp
    robots/dh_chain.cpp
    robots/puma560.cpp
    robots/robot_description.cpp
    robots/hand_model.cpp
    robots/hand_description.cpp
    robots/finger_ik.cpp
    robots/robot_model.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/built_in_hand.cpp
  PUBLIC_DEPS srps::modeling_geometry Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
srps_library(modeling_world
  FOLDER modeling/world
  SOURCES
    world/collision_world.cpp
    world/shape_distance.cpp
    world/scene.cpp
    world/detail/scene_entry_reader.cpp
    world/scene_description.cpp
    world/object_library.cpp
    world/scene_writer.cpp
    world/scene_robot.cpp
    world/robot_collision.cpp
    world/robot_clearance.cpp
    world/robot_urdf.cpp
  PUBLIC_DEPS srps::modeling_robots srps::modeling_geometry Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp fcl)
srps_module(modeling srps::modeling_io srps::modeling_geometry srps::modeling_robots
            srps::modeling_world)
