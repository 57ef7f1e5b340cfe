#pragma once

#include "modeling/geometry/mesh_report.hpp"

#include <nlohmann/json.hpp>

namespace srps::app {

nlohmann::json toJson(const modeling::MeshReport& report);

}  // namespace srps::app
