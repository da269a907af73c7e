// The nonlinear critical speed's curve (flange critical-speed -o): HDF5
// "critical-speed" version 1, SI. Attribute method = "slow-decrease":
//   /time, /speed, /lateral, /amplitude   [n] per output: s, the vehicle's
//                     speed (m/s), the leading wheelset's lateral position
//                     (m) and its amplitude over the trailing window (m)
// method = "multivariant":
//   /speed, /amplitude, /rms, /stable     [k] per run: m/s, the amplitude
//                     and RMS about the mean of the leading wheelset's
//                     lateral motion over the run's last part (m), 1 stable
//   /run_status                           [k] how each run ended (strings)
// Root attributes: vehicle, scenario (its text), status, threshold_m, and
// the method's settings (deceleration_m_s2, window_s, dwell_s, start_speed_m_s,
// end_speed_m_s; duration_s, last_s); where found critical_speed_m_s (and
// for the multivariant method critical_low_m_s, critical_high_m_s); where
// computed linear_critical_speed_m_s.
#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flange {

inline constexpr const char* kCriticalSpeedKind = "critical-speed";
inline constexpr int kCriticalSpeedVersion = 1;

struct CriticalSpeedData {
  std::string method;  // slow-decrease, multivariant
  std::string vehicle, scenario, status;
  std::vector<double> time, lateral;     // slow-decrease
  std::vector<double> speed, amplitude;  // both
  std::vector<double> rms, stable;       // multivariant
  std::vector<std::string> statuses;     // multivariant
  bool found = false;
  double critical = 0, low = 0, high = 0;  // m/s (low, high: multivariant)
  std::optional<double> linear;            // m/s
  std::map<std::string, double> numbers;   // threshold_m and the settings above
};

void WriteCriticalSpeedFile(const std::filesystem::path& path, const CriticalSpeedData& d);
// Throws InputError naming the dataset or attribute at fault.
CriticalSpeedData ReadCriticalSpeedFile(const std::filesystem::path& path);

}  // namespace flange
