// Wavefront OBJ, geometry only: "v x y z [w]" vertices and "f" faces whose corners are "i",
// "i/t", "i//n" or "i/t/n", with 1-based or negative (counted back from the latest vertex)
// indices. Every other statement (normals, texture coordinates, groups, materials, lines,
// points, free-form geometry) is ignored.

#include "modeling/geometry/detail/mesh_formats.hpp"
#include "modeling/geometry/detail/text_cursor.hpp"

#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace srps::modeling::detail {
namespace {

using Scan = TextCursor::Scan;

// A corner naming a vertex that is not defined yet. OBJ allows vertices after the faces that use
// them, so these can only be checked at the end of the file.
struct ForwardReference {
  std::size_t line;
  std::size_t face;
  std::int64_t index;
};

}  // namespace

Mesh readObj(const std::string& path, std::string_view bytes) {
  // OBJ ignores unknown statements, so without this a binary file would load as an empty mesh.
  if (const void* nul = std::memchr(bytes.data(), '\0', bytes.size())) {
    throwMeshError(cat(path, ": byte ", static_cast<const char*>(nul) - bytes.data(),
                       ": NUL byte; this is not a text OBJ file"));
  }
  TextCursor in(path, bytes, '#');
  Mesh mesh;
  PolygonList faces;
  std::vector<int> corners;
  std::vector<ForwardReference> forward;
  std::size_t face_number = 0;
  while (in.skipToToken()) {
    const std::string_view keyword = in.token();
    if (keyword == "v") {
      const std::size_t number = mesh.vertices.size() + 1;
      double c[3];
      for (int k = 0; k < 3; ++k) {
        switch (in.scanDouble(c[k])) {
          case Scan::kOk:
            break;
          case Scan::kEndOfLine:
            in.fail(cat("vertex ", number, " has ", k, " coordinates, expected 3"));
          case Scan::kBad:
            in.fail(cat("vertex ", number, ": expected a number but found ", in.describeNext()));
        }
      }
      const Eigen::Vector3d v(c[0], c[1], c[2]);
      if (const std::string bad = coordinateDefect(v); !bad.empty()) {
        in.fail(cat("vertex ", number, " has ", bad));
      }
      mesh.vertices.push_back(v);
    } else if (keyword == "f") {
      ++face_number;
      corners.clear();
      const auto defined = static_cast<std::int64_t>(mesh.vertices.size());
      while (!in.atLineEnd()) {
        std::int64_t index = 0;
        if (in.scanIntBeforeSlash(index) != Scan::kOk) {
          in.fail(
              cat("face ", face_number, ": expected a vertex index but found ", in.describeNext()));
        }
        in.skipTokenRest();  // texture and normal indices
        std::int64_t resolved = 0;
        if (index == 0) {
          in.fail(cat("face ", face_number, " refers to vertex 0; OBJ indices start at 1"));
        } else if (index < 0) {
          resolved = defined + index;
          if (resolved < 0) {
            in.fail(cat("face ", face_number, " refers to vertex ", index, " but only ", defined,
                        " vertices precede it"));
          }
        } else {
          if (index > std::numeric_limits<int>::max()) {
            in.fail(cat("face ", face_number, " refers to vertex ", index, ", which is too large"));
          }
          resolved = index - 1;
          if (resolved >= defined) forward.push_back({in.line(), face_number, index});
        }
        corners.push_back(static_cast<int>(resolved));
      }
      if (corners.size() < 3) {
        in.fail(cat("face ", face_number, " has ", corners.size(),
                    " vertices; a face needs at least 3"));
      }
      // Once a face has referred forward, it and all later faces wait for the end of the file,
      // which keeps the triangles in file order.
      if (forward.empty()) {
        appendPolygon(mesh, corners);
      } else {
        faces.add(corners);
      }
    }
    in.skipLine();
  }

  const auto vertex_count = static_cast<std::int64_t>(mesh.vertices.size());
  for (const ForwardReference& ref : forward) {
    if (ref.index > vertex_count) {
      throwMeshError(cat(path, ':', ref.line, ": face ", ref.face, " refers to vertex ", ref.index,
                         " but the file has ", vertex_count, " vertices"));
    }
  }
  faces.triangulateInto(mesh);
  return mesh;
}

}  // namespace srps::modeling::detail
