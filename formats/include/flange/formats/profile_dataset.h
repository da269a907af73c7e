// A profile stored inside an HDF5 file (contact tables, pair analyses): an
// n x 2 dataset of (y, z) in mm in the profile's own frame, with its name as
// an attribute.
#pragma once
#include <string>

#include "flange/formats/h5file.h"
#include "flange/formats/profile_file.h"

namespace flange {

void WriteProfileDataset(h5::Writer& w, const std::string& path, const ProfileData& p);
// Throws InputError naming `file` and the dataset when it is missing or not n x 2.
ProfileData ReadProfileDataset(const h5::Reader& r, const std::string& file, const std::string& path, ProfileKind kind);

}  // namespace flange
