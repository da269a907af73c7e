#include "flange/runtime/state_file.h"

#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"

namespace flange::runtime {

void WriteStateFile(const std::filesystem::path& file, const SavedState& s, const std::string& scenario) {
  h5::Writer out(file, "state", 1);
  out.WriteDataset("/state", s.x, "m, rad, m/s, rad/s",
                   "per body x, y, z, roll, pitch, yaw and their rates, relative to the moving track frames; then "
                   "the series dampers' extensions (m)");
  out.SetAttribute("/", "vehicle", s.vehicle);
  out.SetAttribute("/", "bodies", static_cast<long long>(s.bodies));
  out.SetAttribute("/", "time", s.time);
  out.SetAttribute("/", "scenario", scenario);
  out.Commit();
}

SavedState ReadStateFile(const std::filesystem::path& file) {
  const h5::Reader in(file, "state", 1);
  SavedState s;
  s.vehicle = in.ReadStringAttribute("/", "vehicle");
  s.time = in.ReadNumberAttribute("/", "time");
  const h5::Dataset d = in.ReadDataset("/state");
  s.x = d.values;
  const double bodies = in.ReadNumberAttribute("/", "bodies");
  s.bodies = static_cast<int>(bodies);
  if (!(bodies >= 1.0) || s.x.size() < 12 * static_cast<std::size_t>(s.bodies))
    throw InputError(file.string(), "/state",
                     "expected 12 values per body for its " + std::to_string(s.bodies) + " bodies, got " + std::to_string(s.x.size()));
  for (double v : s.x)
    if (!std::isfinite(v)) throw InputError(file.string(), "/state", "expected finite values");
  return s;
}

}  // namespace flange::runtime
