#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

namespace srps::app {

// Prints the result on stdout, and also writes it atomically to `file` when one is given.
// A 3-vector as a JSON array [x, y, z].
inline nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// A rigid transform as its 4×4 matrix, row by row.
inline nlohmann::json poseRows(const Eigen::Isometry3d& pose) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  return rows;
}

void emitJson(const nlohmann::json& result,
              const std::optional<std::filesystem::path>& file = std::nullopt);

}  // namespace srps::app
