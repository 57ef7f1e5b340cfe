#pragma once

#include "modeling/error.hpp"

#include "modeling/geometry/mesh.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace srps::modeling {

// Corrupt or unreadable mesh input. The message names the file and, where there is one, the
// line (text formats) or byte offset (binary formats) and the element: "bunny.off:17: face 12
// refers to vertex 900 but the file has 850 vertices".
class MeshFileError : public Error {
 public:
  using Error::Error;
};

// Reads OFF, PLY (ASCII and binary), OBJ and STL (ASCII and binary); the format is chosen by
// the file's extension. Polygons are triangulated; duplicate STL vertices are merged. Every
// vertex coordinate is finite and every index is in range, or MeshFileError is thrown.
Mesh loadMesh(const std::filesystem::path& path);

// Writes .ply (binary little-endian) or .obj, chosen by the extension, atomically: the data goes
// to a temporary file in the same folder which is then renamed over `path`.
void saveMesh(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace srps::modeling
