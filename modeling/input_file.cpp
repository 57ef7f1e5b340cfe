#include "modeling/input_file.hpp"

namespace srps::modeling {

std::optional<std::string> inputFileProblem(const std::filesystem::path& path,
                                            const std::string& what, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  if (!std::filesystem::is_regular_file(path, ec))
    return path.string() + ": not a " + what + " (a folder or a device)";
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > max_bytes)
    return path.string() + ": " + std::to_string(bytes) + " bytes; a " + what +
           " may have at most " + std::to_string(max_bytes >> 20) + " MiB";
  return std::nullopt;
}

}  // namespace srps::modeling
