#include "flange/runtime/contact/friction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "flange/formats/text_fields.h"

namespace flange::runtime {

bool FrictionLaw::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!(running >= 0.0 && running <= 1.0 && side >= 0.0 && side <= 1.0))
    return fail("friction coefficients must be in [0, 1]");
  if (!(angle_to >= angle_from && angle_from >= 0.0))
    return fail("friction transition angles must satisfy 0 <= from <= to");
  if (!(a > 0.0 && a <= 1.0)) return fail("friction A must be in (0, 1]");
  if (!(b >= 0.0)) return fail("friction B must be >= 0 s/m");
  return true;
}

double FrictionLaw::At(double beta, double v) const {
  const double bb = std::abs(beta);
  double f0;
  if (bb <= angle_from) f0 = running;
  else if (bb >= angle_to) f0 = side;
  else f0 = running + (side - running) * (bb - angle_from) / (angle_to - angle_from);
  if (a == 1.0) return f0;  // no decrease with the sliding velocity
  return f0 * ((1.0 - a) * std::exp(-b * std::abs(v)) + a);
}

const std::vector<FrictionPreset>& FrictionPresets() {
  static const std::vector<FrictionPreset> kTable = {
      {"typical", "dry", 0.40, 0.60}, {"typical", "wet", 0.40, 0.20}, {"SD45X", "dry", 0.44, 0.60},
      {"DB127", "dry", 0.38, 0.70},   {"S252", "dry", 0.36, 0.55},    {"SBB460", "wet", 0.50, 0.16},
      {"12X", "wet", 0.40, 0.40},     {"SD45X", "wet", 0.38, 0.18},
  };
  return kTable;
}

const FrictionPreset& FindFrictionPreset(const std::string& name) {
  std::string known;
  for (const FrictionPreset& p : FrictionPresets()) {
    const std::string id = ToLower(std::string(p.locomotive) + "-" + p.rail);
    if (id == ToLower(name)) return p;
    known += (known.empty() ? "" : ", ") + id;
  }
  throw std::invalid_argument("unknown friction preset '" + name + "' (known: " + known + ")");
}

}  // namespace flange::runtime
