#include "flange/formats/profile_dataset.h"

#include <cmath>
#include <vector>

#include "flange/formats/error.h"

namespace flange {

void WriteProfileDataset(h5::Writer& w, const std::string& path, const ProfileData& p) {
  std::vector<double> v;
  v.reserve(2 * p.y_mm.size());
  for (std::size_t i = 0; i < p.y_mm.size(); ++i) {
    v.push_back(p.y_mm[i]);
    v.push_back(p.z_mm[i]);
  }
  w.WriteDataset(path, v, {p.y_mm.size(), 2}, "mm", std::string("profile '") + p.name + "' (y, z) in its own frame");
  w.SetAttribute(path, "name", p.name);
}

ProfileData ReadProfileDataset(const h5::Reader& r, const std::string& file, const std::string& path,
                               ProfileKind kind) {
  if (!r.HasObject(path)) throw InputError(file, "dataset " + path, "missing");
  h5::Dataset d = r.ReadDataset(path);
  if (d.shape.size() != 2 || d.shape[1] != 2) throw InputError(file, "dataset " + path, "expected shape n x 2");
  ProfileData p;
  p.kind = kind;
  p.name = r.ReadStringAttribute(path, "name");
  // at least two points, finite, y increasing: the figures and the run
  // interpolate the profile (an empty one crashed flange run)
  if (d.shape[0] < 2)
    throw InputError(file, "dataset " + path,
                     "has " + std::to_string(d.shape[0]) + " points (expected at least 2, y increasing)");
  for (std::size_t i = 0; i < d.shape[0]; ++i) {
    const double y = d.values[2 * i], z = d.values[2 * i + 1];
    if (!std::isfinite(y) || !std::isfinite(z))
      throw InputError(file, "dataset " + path, "point " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(y > p.y_mm.back()))
      throw InputError(file, "dataset " + path, "y does not increase at point " + std::to_string(i + 1));
    p.y_mm.push_back(y);
    p.z_mm.push_back(z);
  }
  return p;
}

}  // namespace flange
