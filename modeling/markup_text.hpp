#pragma once

#include <string>
#include <string_view>

namespace srps::modeling {

// `text` safe inside XML or HTML content and attribute values: the five characters with a
// meaning there (& < > " ') as entities, everything else as it is.
inline std::string markupEscaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace srps::modeling
