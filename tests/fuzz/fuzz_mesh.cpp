// One mesh format's reader (SRPS_FUZZ_MESH_READER: readOff, readPly, readObj or readStl) on bytes,
// then what srps mesh-info does with what it read: topology, outward orientation, measures,
// concave corners.
#include "modeling/geometry/detail/mesh_formats.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_report.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace srps::modeling;
  Mesh mesh;
  try {
    mesh = detail::SRPS_FUZZ_MESH_READER("fuzz", srps::fuzz::asText(data, size));
  } catch (const MeshFileError&) {
    return 0;
  }
  (void)inspectMesh(mesh);
  return 0;
}
