#include "modeling/robots/detail/description_reader.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace srps::modeling {

namespace {

template <typename Input>
YAML::Node parseDocument(Input& input, const std::string& file) {
  try {
    return YAML::Load(input);
  } catch (const YAML::ParserException& error) {
    std::string message = file + ": invalid YAML: " + error.msg;
    if (!error.mark.is_null())
      message += " (line " + std::to_string(error.mark.line + 1) + ", column " +
                 std::to_string(error.mark.column + 1) + ")";
    throw RobotDescriptionError(message);
  }
}

}  // namespace

YAML::Node loadDescriptionDocument(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw RobotDescriptionError(file + ": cannot read: is a directory");
  std::ifstream in(path);
  if (!in) throw RobotDescriptionError(file + ": cannot open: " + std::strerror(errno));
  return parseDocument(in, file);
}

YAML::Node parseDescriptionDocument(const std::string& text, const std::string& source) {
  return parseDocument(text, source);
}

}  // namespace srps::modeling
