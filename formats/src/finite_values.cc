#include "flange/formats/finite_values.h"

#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"

namespace flange {

void RequireFinite(const double* v, std::size_t n, const std::string& file, const std::string& what, bool gaps,
                   double limit) {
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(v[i]) <= limit || (gaps && std::isnan(v[i]))) continue;
    const std::string at = n == 1 ? "" : "value " + std::to_string(i + 1) + " of " + std::to_string(n) + ": ";
    if (std::isfinite(v[i])) {
      throw InputError(
          file, what, at + FormatNumber(v[i]) + " is beyond ±" + FormatNumber(limit) + ", the largest this file holds");
    }
    const std::string name = std::isnan(v[i]) ? "NaN" : v[i] > 0 ? "inf" : "-inf";
    throw InputError(
        file, what,
        at + name + ": flange never writes a non-finite number (the inputs led to it; nothing was written)");
  }
}

}  // namespace flange
