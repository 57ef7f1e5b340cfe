srps_test(modeling_tests
  SOURCES
    atomic_file_test.cpp
    mesh_io_test.cpp
    ray_caster_test.cpp
    mesh_topology_test.cpp
    mesh_measures_test.cpp
    vertex_normals_test.cpp
    concave_corners_test.cpp
    fingertip_contact_test.cpp
    mesh_corpus_test.cpp
  DEPS srps::modeling)
