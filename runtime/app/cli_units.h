// Units on the command line, shared by flange, flange-run and flange-scan.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace flange::cli {

// CLI11 transforms of a numeric option that accept a unit suffix and
// convert to the option's own unit, so that the same value is written the
// same way on every command: a length in mm or m ("1435mm", "1.435m",
// "1435 mm"), a speed in m/s or km/h ("160km/h", "44.4m/s"). A bare
// number is in the option's unit (its help line names it). Put them before
// a Within check: that one then sees the converted number.
CLI::Validator LengthIn(const std::string& unit);  // unit: "mm" or "m"
CLI::Validator SpeedIn(const std::string& unit);   // unit: "m/s" or "km/h"

// CLI11 check of a numeric option: a finite number in [lo, hi]. NaN,
// infinities and values beyond the bounds (which made commands run for
// ever, e.g. a step of 1e-7 mm) are refused at parse time, naming the
// option and the range.
CLI::Validator Within(double lo, double hi);

// A range check of a length in `unit` (mm or m) that, for a number outside
// [lo, hi] which would fit in the other unit, names the likely mistake:
// "1.435 is outside [900, 2000] mm; did you mean 1.435 m (1.435m)?".
CLI::Validator LengthWithin(double lo, double hi, const std::string& unit);

}  // namespace flange::cli
