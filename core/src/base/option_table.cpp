#include "mien/base/option_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace mien {

std::string format_option_number(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "nan" : value > 0 ? "inf" : "-inf";
  // The shortest %g form that reads back as the same double (0.35, not 0.34999999999999998).
  // Never fewer digits than the integer part has, so that 10 reads "10", not "1e+01".
  const double magnitude = std::fabs(value);
  const int integer_digits =
      magnitude >= 1 ? static_cast<int>(std::floor(std::log10(magnitude))) + 1 : 1;
  char text[32];
  for (int digits = std::min(integer_digits, 17); digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

}  // namespace mien
