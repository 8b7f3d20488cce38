// A number as messages print it: in `digits` significant digits, printf's %g (no trailing zeros).
#pragma once

#include <cstdio>
#include <string>

namespace spacearm::base {

// "%.<digits>g" of x: significantDigits(0.012345) is "0.0123", significantDigits(1234.5)
// "1.23e+03", significantDigits(x, 6) is "%g"'s text.
inline std::string significantDigits(double x, int digits = 3) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace spacearm::base
