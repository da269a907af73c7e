#include "flange/formats/track_file.h"

#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"

namespace flange {
namespace {

struct Column {
  const char* path;
  const char* units;
  const char* description;
  std::vector<double> TrackFileData::*member;
};

const Column kAlong[] = {
    {"/s", "m", "distance along the track centre line", &TrackFileData::s},
    {"/x", "m", "centre line X (base frame, X ahead at the start)", &TrackFileData::x},
    {"/y", "m", "centre line Y (to the left)", &TrackFileData::y},
    {"/z", "m", "centre line height (vertical profile)", &TrackFileData::z},
    {"/heading", "rad", "angle of the tangent from X, positive to the left", &TrackFileData::heading},
    {"/curvature", "1/m", "horizontal curvature, positive in left curves", &TrackFileData::curvature},
    {"/cant_left", "m", "elevation of the left rail", &TrackFileData::cant_left},
    {"/cant_right", "m", "elevation of the right rail", &TrackFileData::cant_right},
    {"/widening", "m", "gauge widening, half on each rail", &TrackFileData::widening},
    {"/grade", "1", "dz/ds of the vertical profile", &TrackFileData::grade},
    {"/friction/left_running", "1", "friction coefficient, left rail running surface",
     &TrackFileData::friction_left_running},
    {"/friction/left_flange", "1", "friction coefficient, left rail gauge side", &TrackFileData::friction_left_flange},
    {"/friction/right_running", "1", "friction coefficient, right rail running surface",
     &TrackFileData::friction_right_running},
    {"/friction/right_flange", "1", "friction coefficient, right rail gauge side",
     &TrackFileData::friction_right_flange},
    {"/friction/angle_from", "rad", "contact angle where running friction starts passing into flange friction",
     &TrackFileData::friction_angle_from},
    {"/friction/angle_to", "rad", "contact angle where flange friction is reached", &TrackFileData::friction_angle_to},
};

const Column kKinks[] = {
    {"/kinks/s", "m", "position of a heading jump (switch point)", &TrackFileData::kink_s},
    {"/kinks/angle", "rad", "heading jump, positive to the left", &TrackFileData::kink_angle},
};

const Column kCurves[] = {
    {"/curves/start", "m", "start of the curve (entry transition)", &TrackFileData::curve_start},
    {"/curves/end", "m", "end of the curve (exit transition)", &TrackFileData::curve_end},
    {"/curves/radius", "m", "steady radius", &TrackFileData::curve_radius},
    {"/curves/cant", "m", "outer rail cant in the steady curve", &TrackFileData::curve_cant},
    {"/curves/widening", "m", "gauge widening in the steady curve", &TrackFileData::curve_widening},
    {"/curves/balance_speed", "m/s", "speed with zero uncompensated lateral acceleration",
     &TrackFileData::curve_balance_speed},
    {"/curves/right", "1", "1 for a right curve, 0 for a left one", &TrackFileData::curve_right},
};

}  // namespace

void WriteTrackFile(const std::filesystem::path& path, const TrackFileData& t) {
  h5::Writer w(path, kTrackKind, kTrackVersion);
  for (const Column& c : kAlong) w.WriteDataset(c.path, t.*c.member, c.units, c.description);
  for (const Column& c : kKinks) w.WriteDataset(c.path, t.*c.member, c.units, c.description);
  for (const Column& c : kCurves) w.WriteDataset(c.path, t.*c.member, c.units, c.description);
  w.SetAttribute("/", "name", t.name);
  w.SetAttribute("/", "sections", t.sections);
  w.SetAttribute("/", "created_by", t.created_by);
  w.SetAttribute("/", "rail_distance_m", t.rail_distance_m);
  w.SetAttribute("/", "length_m", t.s.empty() ? 0.0 : t.s.back());
  w.Commit();
}

TrackFileData ReadTrackFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  h5::Reader r(path, kTrackKind, kTrackVersion);
  TrackFileData t;
  // expect: the number of values (or any)
  auto read = [&](const Column& c, std::size_t expect) { t.*c.member = r.ReadVector(c.path, 0, expect); };
  read(kAlong[0], h5::Reader::kAnySize);
  if (t.s.size() < 2) throw InputError(file, "dataset /s", "expected at least 2 samples");
  for (std::size_t i = 1; i < t.s.size(); ++i)
    if (!(t.s[i] > t.s[i - 1]))
      throw InputError(file, "dataset /s", "must increase strictly (entry " + std::to_string(i + 1) + ")");
  for (std::size_t k = 1; k < std::size(kAlong); ++k) read(kAlong[k], t.s.size());
  read(kKinks[0], h5::Reader::kAnySize);
  read(kKinks[1], t.kink_s.size());
  read(kCurves[0], h5::Reader::kAnySize);
  for (std::size_t k = 1; k < std::size(kCurves); ++k) read(kCurves[k], t.curve_start.size());
  t.name = r.ReadStringAttribute("/", "name");
  t.sections = r.ReadStringAttribute("/", "sections");
  t.created_by = r.ReadStringAttribute("/", "created_by");
  t.rail_distance_m = r.ReadNumberAttribute("/", "rail_distance_m");
  return t;
}

}  // namespace flange
