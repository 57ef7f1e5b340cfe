#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

namespace srps::app {

// Prints the result on stdout, and also writes it atomically to `file` when one is given.
// A 3-vector as a JSON array [x, y, z].
inline nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void emitJson(const nlohmann::json& result, const std::optional<std::filesystem::path>& file = std::nullopt);

}  // namespace srps::app
