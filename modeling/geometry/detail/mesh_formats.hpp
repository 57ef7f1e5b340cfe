#pragma once

// The per-format readers behind loadMesh, and what they share. Internal to modeling/geometry.
//
// Each reader parses a whole file already in memory and throws MeshFileError, prefixed with
// `path` (the path as the caller gave it), on anything malformed. Element numbers in messages
// follow the format's own numbering: 0-based for OFF, PLY and STL facets, 1-based for OBJ, whose
// face corners count from 1.

#include "modeling/geometry/detail/polygon_triangulation.hpp"
#include "modeling/geometry/mesh.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace srps::modeling::detail {

Mesh readOff(const std::string& path, std::string_view bytes);
Mesh readPly(const std::string& path, std::string_view bytes);
Mesh readObj(const std::string& path, std::string_view bytes);
Mesh readStl(const std::string& path, std::string_view bytes);

// "a non-finite coordinate (nan)" (or inf, -inf) for a vertex with one, else an empty string.
inline std::string nonFiniteDefect(const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) {
    if (std::isnan(v[k])) return "a non-finite coordinate (nan)";
    if (std::isinf(v[k]))
      return v[k] > 0 ? "a non-finite coordinate (inf)" : "a non-finite coordinate (-inf)";
  }
  return {};
}

// What makes a vertex's coordinates unusable for srps, or an empty string: nonFiniteDefect, or
// "a coordinate beyond 1e+18 in magnitude (4e+38)" (kMaxMeshCoordinate).
inline std::string coordinateDefect(const Eigen::Vector3d& v) {
  if (std::string defect = nonFiniteDefect(v); !defect.empty()) return defect;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(v[k]) > kMaxMeshCoordinate) {
      char text[64];
      std::snprintf(text, sizeof text, "a coordinate beyond %.0e in magnitude (%.3g)",
                    kMaxMeshCoordinate, v[k]);
      return text;
    }
  }
  return {};
}

// Appends the triangles of one face whose corners are valid indices into mesh.vertices.
inline void appendPolygon(Mesh& mesh, std::span<const int> corners) {
  if (corners.size() == 3) {
    mesh.triangles.emplace_back(corners[0], corners[1], corners[2]);
  } else {
    triangulatePolygon(mesh.vertices, corners, mesh.triangles);
  }
}

// Faces exactly as read, triangulated only once every vertex is known: PLY may list its faces
// before its vertices and OBJ faces may refer to vertices defined further down.
class PolygonList {
 public:
  void reserve(std::size_t faces, std::size_t corners) {
    sizes_.reserve(faces);
    corners_.reserve(corners);
  }
  void add(std::span<const int> corners) {
    sizes_.push_back(static_cast<std::uint32_t>(corners.size()));
    corners_.insert(corners_.end(), corners.begin(), corners.end());
  }
  std::size_t size() const { return sizes_.size(); }

  // Appends the triangles of every face, in file order, to mesh.triangles. All corner indices
  // must be valid indices into mesh.vertices.
  void triangulateInto(Mesh& mesh) const;

 private:
  std::vector<std::uint32_t> sizes_;
  std::vector<int> corners_;
};

}  // namespace srps::modeling::detail
