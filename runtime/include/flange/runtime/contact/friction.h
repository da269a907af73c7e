// Wheel-rail friction (§1.3.3): running-surface and rail-side coefficients
// with a transition linear in the contact angle, and the decrease with
// sliding velocity f = f0 ((1 - A) exp(-B v) + A) (§1.3.3, the model the
// manual cites as [6]) with the parameter sets of Table 1.3.
#pragma once
#include <string>
#include <vector>

namespace flange::runtime {

struct FrictionLaw {
  double running = 0.3;        // f_r on the running surface
  double side = 0.3;           // f_s on the rail's inward side
  double angle_from = 0.5236;  // beta_r (rad): running value up to here (30 deg)
  double angle_to = 0.6981;    // beta_s (rad): side value from here (40 deg)
  double a = 1.0;              // A = f_inf / f_0 (1: no decrease with sliding)
  double b = 0.0;              // B (s/m)
  bool IsValid(std::string* error) const;
  // Coefficient at contact angle beta (rad) and sliding speed (m/s).
  double At(double beta, double sliding_speed) const;
};

struct FrictionPreset {
  const char* locomotive;
  const char* rail;  // "dry" / "wet"
  double a, b;       // A, B (s/m)
};
// Table 1.3 of the manual.
const std::vector<FrictionPreset>& FrictionPresets();
// "typical-dry", "sd45x-wet", ...; throws std::invalid_argument listing the names.
const FrictionPreset& FindFrictionPreset(const std::string& name);

}  // namespace flange::runtime
