#include "flange/formats/profile_dataset.h"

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
  for (std::size_t i = 0; i < d.shape[0]; ++i) {
    p.y_mm.push_back(d.values[2 * i]);
    p.z_mm.push_back(d.values[2 * i + 1]);
  }
  return p;
}

}  // namespace flange
