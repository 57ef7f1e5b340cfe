#pragma once

#include <array>
#include <charconv>
#include <cstdio>
#include <string>

namespace srps::modeling {

// `value` with 17 significant digits, as printf's %.17g writes it: every double reads back
// exactly, for files that programs read again (scenes, URDF).
inline std::string exactDecimal(double value) {
  std::array<char, 32> text{};
  const auto end =
      std::to_chars(text.data(), text.data() + text.size(), value, std::chars_format::general, 17);
  return std::string(text.data(), end.ptr);
}

// `value` with `digits` decimals, as printf's %.*f writes it ("0.250" for 0.25 and 3), for
// tables, captions and reports that people read.
inline std::string fixedDecimals(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

}  // namespace srps::modeling
