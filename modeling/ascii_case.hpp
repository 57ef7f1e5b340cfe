#pragma once

#include <cctype>
#include <string>

namespace srps::modeling {

// `text` with ASCII letters in lower case: names and file extensions compared ignoring case.
inline std::string asciiLower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace srps::modeling
