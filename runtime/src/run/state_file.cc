#include "flange/runtime/run/state_file.h"

#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/text_fields.h"
#include "flange/runtime/vehicle/state_layout.h"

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
  s.x = in.ReadVector("/state", StateLayout::kPerBody);
  const double bodies = in.ReadNumberAttribute("/", "bodies");
  if (!(bodies >= 1.0 && bodies <= 1e6 && bodies == std::floor(bodies)))
    throw InputError(file.string(), "attribute /bodies",
                     "expected a whole number of bodies >= 1, got " + FormatNumber(bodies));
  s.bodies = static_cast<int>(bodies);
  if (s.x.size() < StateLayout::kPerBody * static_cast<std::size_t>(s.bodies))
    throw InputError(file.string(), "dataset /state",
                     "expected 12 values per body for its " + std::to_string(s.bodies) + " bodies, got " +
                         std::to_string(s.x.size()));
  return s;
}

}  // namespace flange::runtime
