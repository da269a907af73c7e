// The flange profile text format (.prf).
//
//   # flange profile
//   # name: S1002
//   # kind: wheel            (wheel | rail)
//   # source: EN 13715 ...
//   # units: mm
//   # frame: SCW ...
//   # <any other key>: <value>
//   y z                      (one row per point, mm, y strictly increasing)
//
// Wheels are in the wheel profile frame SCW (§1.1.3.5): origin on the
// running circle, y along the axle toward the flange, z up. Rails are in the
// rail profile frame SCR (§1.2.1.1): origin at the head top on the symmetry
// axis, y toward the inside of the track, z up.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace flange {

enum class ProfileKind { kWheel, kRail };

const char* ToString(ProfileKind kind);
// "wheel" or "rail" (case-insensitive); throws InputError otherwise.
ProfileKind ParseProfileKind(const std::string& text, const std::string& context);

// Ordered key/value metadata (insertion order is kept when written).
class Metadata {
 public:
  void Set(const std::string& key, const std::string& value);
  // Empty string when absent.
  std::string Get(const std::string& key) const;
  bool Has(const std::string& key) const;
  const std::vector<std::pair<std::string, std::string>>& items() const { return items_; }

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

// A profile as stored: points in mm in the profile's own frame.
struct ProfileData {
  std::string name;  // display name
  ProfileKind kind{ProfileKind::kWheel};
  Metadata meta;             // source, frame, import history, ...
  std::vector<double> y_mm;  // lateral coordinate, mm (n), strictly increasing
  std::vector<double> z_mm;  // vertical coordinate, mm (n)
};

// Reads a .prf file. Throws InputError naming the file and line.
ProfileData ReadProfileFile(const std::filesystem::path& file);
// Parses .prf text; `file` is used in messages only.
ProfileData ParseProfileText(const std::string& text, const std::string& file);

// Writes a .prf file atomically (write beside, then rename).
void WriteProfileFile(const std::filesystem::path& file, const ProfileData& profile);
std::string FormatProfileText(const ProfileData& profile);

}  // namespace flange
