#include "flange/formats/critical_speed_file.h"

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"

namespace flange {
namespace {

const char* const kNumbers[] = {"threshold_m",     "deceleration_m_s2", "window_s",   "dwell_s",
                                "start_speed_m_s", "end_speed_m_s",     "duration_s", "last_s"};

}  // namespace

void WriteCriticalSpeedFile(const std::filesystem::path& path, const CriticalSpeedData& d) {
  h5::Writer w(path, kCriticalSpeedKind, kCriticalSpeedVersion);
  const bool slow = d.method == "slow-decrease";
  if (slow) {
    w.WriteDataset("/time", d.time, "s", "simulated time");
    w.WriteDataset("/speed", d.speed, "m/s", "the vehicle's speed");
    w.WriteDataset("/lateral", d.lateral, "m", "lateral position of the leading wheelset");
    w.WriteDataset("/amplitude", d.amplitude, "m",
                   "half the peak-to-peak lateral motion of the leading wheelset over the trailing window");
  } else {
    w.WriteDataset("/speed", d.speed, "m/s", "the run's speed");
    w.WriteDataset("/amplitude", d.amplitude, "m",
                   "half the peak-to-peak lateral motion of the leading wheelset over the run's last part");
    w.WriteDataset("/rms", d.rms, "m", "RMS about the mean of the leading wheelset's lateral motion, last part");
    w.WriteDataset("/stable", d.stable, "1", "1 when the run stayed below the threshold and ran to its end");
    w.WriteStrings("/run_status", d.statuses, "how each run ended");
  }
  w.SetAttribute("/", "method", d.method);
  w.SetAttribute("/", "vehicle", d.vehicle);
  w.SetAttribute("/", "scenario", d.scenario);
  w.SetAttribute("/", "status", d.status);
  for (const auto& [k, v] : d.numbers) w.SetAttribute("/", k, v);
  if (d.found) {
    w.SetAttribute("/", "critical_speed_m_s", d.critical);
    if (!slow) {
      w.SetAttribute("/", "critical_low_m_s", d.low);
      w.SetAttribute("/", "critical_high_m_s", d.high);
    }
  }
  if (d.linear) w.SetAttribute("/", "linear_critical_speed_m_s", *d.linear);
  w.Commit();
}

CriticalSpeedData ReadCriticalSpeedFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  h5::Reader r(path, kCriticalSpeedKind, kCriticalSpeedVersion);
  CriticalSpeedData d;
  d.method = r.ReadStringAttribute("/", "method");
  if (d.method != "slow-decrease" && d.method != "multivariant")
    throw InputError(file, "attribute method", "expected slow-decrease or multivariant, got '" + d.method + "'");
  d.vehicle = r.ReadStringAttribute("/", "vehicle");
  d.scenario = r.HasAttribute("/", "scenario") ? r.ReadStringAttribute("/", "scenario") : std::string();
  d.status = r.HasAttribute("/", "status") ? r.ReadStringAttribute("/", "status") : std::string();
  d.speed = r.ReadVector("/speed", 1);
  const std::size_t n = d.speed.size();
  d.amplitude = r.ReadVector("/amplitude", n, n);
  if (d.method == "slow-decrease") {
    d.time = r.ReadVector("/time", n, n);
    d.lateral = r.ReadVector("/lateral", n, n);
  } else {
    d.rms = r.ReadVector("/rms", n, n);
    d.stable = r.ReadVector("/stable", n, n);
    d.statuses = r.ReadStrings("/run_status", n);
  }
  for (const char* k : kNumbers)
    if (r.HasAttribute("/", k)) d.numbers[k] = r.ReadNumberAttribute("/", k);
  if (r.HasAttribute("/", "critical_speed_m_s")) {
    d.found = true;
    d.critical = r.ReadNumberAttribute("/", "critical_speed_m_s");
    if (r.HasAttribute("/", "critical_low_m_s")) d.low = r.ReadNumberAttribute("/", "critical_low_m_s");
    if (r.HasAttribute("/", "critical_high_m_s")) d.high = r.ReadNumberAttribute("/", "critical_high_m_s");
  }
  if (r.HasAttribute("/", "linear_critical_speed_m_s"))
    d.linear = r.ReadNumberAttribute("/", "linear_critical_speed_m_s");
  return d;
}

}  // namespace flange
