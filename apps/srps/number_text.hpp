#pragma once

#include <cstdio>
#include <string>

namespace srps::app {

// `value` with `digits` decimals, as printf's %.*f writes it ("0.250" for 0.25 and 3), for
// tables, captions and reports that people read.
inline std::string fixedDecimals(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

}  // namespace srps::app
