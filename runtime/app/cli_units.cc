#include "cli_units.h"

#include <cctype>
#include <cmath>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "flange/formats/text_fields.h"

namespace flange::cli {

namespace {

// "1435mm" -> 1435 in mm; units: suffix -> value of one of it in the option's unit
CLI::Validator WithUnits(const std::string& unit, const std::vector<std::pair<std::string, double>>& units) {
  std::string names;
  for (const auto& [name, factor] : units) names += (names.empty() ? "" : ", ") + name;
  return CLI::Validator(
      [unit, units, names](std::string& text) -> std::string {
        std::size_t end = text.size();
        while (end > 0 && (std::isalpha(static_cast<unsigned char>(text[end - 1])) || text[end - 1] == '/')) --end;
        const std::string suffix = text.substr(end);
        if (suffix.empty()) return "";  // a bare number: the option's unit
        std::string number = text.substr(0, end);
        while (!number.empty() && number.back() == ' ') number.pop_back();
        if (number.empty()) return "";  // a word ("nan"): the range check names it
        const std::optional<double> v = ParseNumber(number);
        for (const auto& [name, factor] : units) {
          if (suffix != name) continue;
          if (!v) return "'" + text + "' is not a number with a unit";
          text = ShortestNumber(*v * factor);
          return "";
        }
        return "'" + text + "': unknown unit '" + suffix + "' (expected " + names + ", or a number in " + unit + ")";
      },
      unit + " or " + names, "units");
}

}  // namespace

CLI::Validator LengthIn(const std::string& unit) {
  const double m = unit == "mm" ? 1e3 : 1.0;
  return WithUnits(unit, {{"mm", m * 1e-3}, {"cm", m * 1e-2}, {"m", m}});
}

CLI::Validator SpeedIn(const std::string& unit) {
  const double ms = unit == "km/h" ? 3.6 : 1.0;
  return WithUnits(unit, {{"m/s", ms}, {"km/h", ms / 3.6}, {"kmh", ms / 3.6}});
}

namespace {

// a finite number in [lo, hi]; hint(v) adds to the message of one outside
CLI::Validator RangeCheck(double lo, double hi, const std::string& unit,
                          const std::function<std::string(double)>& hint) {
  const std::string range = "[" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<double> v = ParseNumber(text);
        if (!v) return "'" + text + "' is not a number";
        if (!std::isfinite(*v)) return "'" + text + "' is not a finite number";
        if (*v >= lo && *v <= hi) return "";
        return text + " is outside " + range + (hint ? hint(*v) : std::string());
      },
      range);
}

}  // namespace

CLI::Validator Within(double lo, double hi) { return RangeCheck(lo, hi, "", nullptr); }

CLI::Validator LengthWithin(double lo, double hi, const std::string& unit) {
  const std::string other = unit == "mm" ? "m" : "mm";
  const double to_other = unit == "mm" ? 1e-3 : 1e3;  // a value in unit as a number of the other
  return RangeCheck(lo, hi, unit, [=](double v) {
    // the same number read in the other unit fits: a unit mistake
    const double meant = v / to_other;
    const std::string text = FormatNumber(v);
    return meant >= lo && meant <= hi ? "; did you mean " + text + " " + other + " (" + text + other + ")?"
                                      : std::string();
  });
}

}  // namespace flange::cli
