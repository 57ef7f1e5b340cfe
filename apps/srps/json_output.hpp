#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>

namespace srps::app {

// Prints the result on stdout, and also writes it atomically to `file` when one is given.
void emitJson(const nlohmann::json& result, const std::optional<std::filesystem::path>& file = std::nullopt);

}  // namespace srps::app
