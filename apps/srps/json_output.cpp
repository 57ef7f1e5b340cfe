#include "apps/srps/json_output.hpp"

#include "modeling/atomic_file.hpp"

#include <iostream>

namespace srps::app {

void emitJson(const nlohmann::json& result, const std::optional<std::filesystem::path>& file) {
  const std::string text = result.dump(2) + "\n";
  if (file) modeling::writeFileAtomically(*file, text);
  std::cout << text << std::flush;
}

}  // namespace srps::app
