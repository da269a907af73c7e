#include "flange/profiles/import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/text_fields.h"
#include "flange/profiles/flange_dimensions.h"
#include "flange/profiles/smoothing_spline.h"
#include "flange/profiles/standard.h"
#include "flange/profiles/thin.h"
#include "flange/profiles/validate.h"
#include "raw_profile.h"

namespace flange {
namespace {
using import::RawProfile;

ImportFormat Detect(const std::string& text, const std::string& name) {
  const std::string ext = ToLower(std::filesystem::path(name).extension().string());
  if (ext == ".whl") return ImportFormat::kMiniProfWheel;
  if (ext == ".ban") return ImportFormat::kMiniProfRail;
  if (ext == ".mpt") return ImportFormat::kMiniProfMpt;
  if (ext == ".prw" || ext == ".prr") return ImportFormat::kSimpack;
  if (ext == ".prf") return ImportFormat::kPrf;
  // by content
  const std::string_view head = Trim(std::string_view(text).substr(0, 4096));
  if (head.rfind("#MINIWHEELPROF", 0) == 0 || head.rfind("MINIPROF", 0) == 0) {
    return ImportFormat::kMiniProfWheel;
  }
  if (head.find("header.begin") != std::string_view::npos) return ImportFormat::kSimpack;
  if (head.rfind("[FileInfo]", 0) == 0) return ImportFormat::kMiniProfMpt;
  if (head.rfind("# flange profile", 0) == 0) return ImportFormat::kPrf;
  if (head.find("XYPoints=") != std::string_view::npos) return ImportFormat::kMiniProfRail;
  return ImportFormat::kText;
}

// True when the profile rises further above its end points than it dips
// below them (a rail head pointing up).
bool InteriorIsMax(const RawProfile& r) {
  const auto [mn, mx] = std::minmax_element(r.z_mm.begin(), r.z_mm.end());
  const double z_ends = 0.5 * (r.z_mm.front() + r.z_mm.back());
  return (*mx - z_ends) >= (z_ends - *mn);
}

// Brings a profile whose header left its orientation open into the flange
// convention, checking the shape: rails have the head top as interior
// maximum; wheels have the flange below the tread, toward +y.
void Orient(RawProfile& r, ProfileKind kind) {
  const std::size_t n = r.z_mm.size();
  std::string done;
  if (kind == ProfileKind::kRail) {
    if (!InteriorIsMax(r)) {
      for (double& z : r.z_mm) z = -z;
      done = "z reflected (the head pointed down)";
    }
  } else {
    std::vector<double> zs = r.z_mm;
    std::nth_element(zs.begin(), zs.begin() + static_cast<long>(n / 2), zs.end());
    const double med = zs[n / 2];
    const auto [mn, mx] = std::minmax_element(r.z_mm.begin(), r.z_mm.end());
    if (*mx - med > med - *mn) {
      for (double& z : r.z_mm) z = -z;
      done = "z reflected (the flange pointed up)";
    }
    const auto tip = std::min_element(r.z_mm.begin(), r.z_mm.end()) - r.z_mm.begin();
    std::vector<double> ys = r.y_mm;
    std::nth_element(ys.begin(), ys.begin() + static_cast<long>(n / 2), ys.end());
    if (r.y_mm[static_cast<std::size_t>(tip)] < ys[n / 2]) {
      for (double& y : r.y_mm) y = -y;
      done += std::string(done.empty() ? "" : ", ") + "y reflected (the flange lay toward -y)";
    }
  }
  if (!done.empty()) r.meta.Set("orientation_fix", done);
}

void Transform(RawProfile& r, const ImportOptions& o) {
  const double c = std::cos(o.rotate_rad), s = std::sin(o.rotate_rad);
  for (std::size_t i = 0; i < r.y_mm.size(); ++i) {
    double y = r.y_mm[i], z = r.z_mm[i];
    if (o.reflect_y) y = -y;
    if (o.reflect_z) z = -z;
    const double yr = c * y - s * z, zr = s * y + c * z;
    r.y_mm[i] = yr + o.move_y_mm;
    r.z_mm[i] = zr + o.move_z_mm;
  }
  std::string t;
  if (o.reflect_y) t += "reflect y; ";
  if (o.reflect_z) t += "reflect z; ";
  if (o.rotate_rad != 0.0) t += "rotate " + FormatNumber(o.rotate_rad) + " rad; ";
  if (o.move_y_mm != 0.0 || o.move_z_mm != 0.0)
    t += "move (" + FormatNumber(o.move_y_mm) + ", " + FormatNumber(o.move_z_mm) + ") mm; ";
  if (!t.empty()) r.meta.Set("transform", t.substr(0, t.size() - 2));
}

// Measured files round x to 0.1 um .. 0.01 mm, so two rows can share y.
// Rows with equal y and z within kDuplicateTolMm are merged (recorded); a
// larger z step at equal y is a vertical face and ends the kept run.
constexpr double kDuplicateTolMm = 0.1;

// "3 (lines 12, 40, 41)": a count of rows and their source lines, sorted.
std::string CountAndLines(std::vector<std::size_t> lines) {
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (std::size_t l : lines) out += (out.empty() ? "" : ", ") + std::to_string(l);
  return std::to_string(lines.size()) + " (line" + (lines.size() == 1 ? " " : "s ") + out + ")";
}

void MergeDuplicates(RawProfile& r) {
  std::size_t k = 0;
  std::vector<std::size_t> merged;
  for (std::size_t i = 1; i < r.y_mm.size(); ++i) {
    if (r.y_mm[i] == r.y_mm[k]) {
      r.z_mm[k] = 0.5 * (r.z_mm[k] + r.z_mm[i]);
      merged.push_back(r.line[i]);
      continue;
    }
    ++k;
    r.y_mm[k] = r.y_mm[i];
    r.z_mm[k] = r.z_mm[i];
    r.line[k] = r.line[i];
  }
  r.y_mm.resize(k + 1);
  r.z_mm.resize(k + 1);
  r.line.resize(k + 1);
  if (!merged.empty()) r.meta.Set("merged_duplicate_points", CountAndLines(merged));
}

// Keeps the run of points around the anchor along which y strictly
// increases (the part of the measured curve that is a function z(y)).
void KeepGraph(RawProfile& r, ProfileKind kind, const std::string& file) {
  const std::size_t n = r.y_mm.size();
  std::size_t a = 0;
  if (kind == ProfileKind::kRail) {
    a = static_cast<std::size_t>(std::max_element(r.z_mm.begin(), r.z_mm.end()) - r.z_mm.begin());
  } else {
    double best = INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(r.y_mm[i]) < best) {
        best = std::abs(r.y_mm[i]);
        a = i;
      }
    }
  }
  // point order so that y increases at the anchor
  const bool reverse = (a + 1 < n) ? r.y_mm[a + 1] < r.y_mm[a] : (a > 0 && r.y_mm[a - 1] > r.y_mm[a]);
  if (reverse) {
    std::reverse(r.y_mm.begin(), r.y_mm.end());
    std::reverse(r.z_mm.begin(), r.z_mm.end());
    std::reverse(r.line.begin(), r.line.end());
    a = n - 1 - a;
  }
  // equal y (rounded measurements) does not end the run; merged below
  std::size_t lo = a, hi = a;
  auto step_ok = [&](std::size_t i, std::size_t j) {  // j follows i in y order
    return r.y_mm[j] > r.y_mm[i] || (r.y_mm[j] == r.y_mm[i] && std::abs(r.z_mm[j] - r.z_mm[i]) <= kDuplicateTolMm);
  };
  // A curve that turns back (a flange's back, a worn overhang) goes on the
  // other way and is trimmed there. Rows out of order (a measuring glitch,
  // two swapped rows) are followed within a few rows by the profile going on
  // beyond the point they broke off at: those rows are dropped, and named,
  // instead of the rest of the profile.
  constexpr std::size_t kLook = 3;
  std::vector<bool> drop(n, false);
  std::vector<std::size_t> dropped;
  for (;;) {
    while (hi + 1 < n && step_ok(hi, hi + 1)) ++hi;
    std::size_t j = hi + 2;
    while (j < n && j <= hi + 1 + kLook && !(r.y_mm[j] > r.y_mm[hi])) ++j;
    if (hi + 1 >= n || j >= n || j > hi + 1 + kLook) break;
    for (std::size_t k = hi + 1; k < j; ++k) drop[k] = true, dropped.push_back(k);
    hi = j;
  }
  for (;;) {
    while (lo > 0 && step_ok(lo - 1, lo)) --lo;
    if (lo < 2) break;
    std::size_t j = lo - 2, seen = 1;
    while (j > 0 && seen < kLook && !(r.y_mm[j] < r.y_mm[lo])) --j, ++seen;
    if (!(r.y_mm[j] < r.y_mm[lo])) break;
    for (std::size_t k = j + 1; k < lo; ++k) drop[k] = true, dropped.push_back(k);
    lo = j;
  }
  if (lo > 0 || hi + 1 < n) {
    r.meta.Set("trimmed_points",
               std::to_string(lo) + " before, " + std::to_string(n - 1 - hi) + " after the part where y increases");
  }
  if (hi - lo + 1 < 4) {
    throw InputError(file, r.line.empty() ? "" : AtLine(r.line[a]),
                     "fewer than 4 points with increasing y around the " +
                         std::string(kind == ProfileKind::kRail ? "head top" : "running circle"));
  }
  if (!dropped.empty()) {
    std::vector<std::size_t> at;
    for (std::size_t k : dropped) at.push_back(r.line.empty() ? k + 1 : r.line[k]);
    r.meta.Set("dropped_out_of_order_points", CountAndLines(at));
  }
  const auto keep = [&](auto& v) {
    std::size_t out = 0;
    for (std::size_t i = lo; i <= hi; ++i)
      if (!drop[i]) v[out++] = v[i];
    v.resize(out);
  };
  keep(r.y_mm);
  keep(r.z_mm);
  keep(r.line);
  MergeDuplicates(r);
}

// y where the flank on one side (dir = +1 / -1 from `from`) first drops below `level`.
bool FlankCrossing(const std::vector<double>& y, const std::vector<double>& z, std::size_t from, int dir, double level,
                   double* out) {
  for (std::size_t i = from;;) {
    const std::size_t j = dir > 0 ? i + 1 : i - 1;
    if ((dir > 0 && j >= y.size()) || (dir < 0 && i == 0)) return false;
    if (z[j] <= level && z[i] > level) {
      *out = y[i] + (level - z[i]) / (z[j] - z[i]) * (y[j] - y[i]);
      return true;
    }
    i = j;
  }
}

void Align(RawProfile& r, ProfileKind kind, const std::string& file) {
  auto& y = r.y_mm;
  auto& z = r.z_mm;
  // lateral shift first; then z so that the spline the profile will carry
  // passes through the origin (a rail's highest point is a data point, so
  // it is exact there too)
  double dy = 0.0;
  if (kind == ProfileKind::kWheel) {
    if (!(y.front() <= 0.0 && y.back() >= 0.0)) {
      throw InputError(file, "",
                       "wheel profile spans y = " + FormatNumber(y.front()) + " .. " + FormatNumber(y.back()) +
                           " mm and misses the running circle y = 0 (check --tape-offset)");
    }
    r.meta.Set("alignment", "running circle point y = 0 moved to z = 0");
  } else {
    const std::size_t top = static_cast<std::size_t>(std::max_element(z.begin(), z.end()) - z.begin());
    const double level = z[top] - 14.0;  // gauge point depth, EN 13848-1
    double yl = 0.0, yr = 0.0;
    if (FlankCrossing(y, z, top, -1, level, &yl) && FlankCrossing(y, z, top, +1, level, &yr)) {
      dy = -0.5 * (yl + yr);
      r.meta.Set("alignment",
                 "symmetry axis midway between the flanks 14 mm below the top; "
                 "head top on the axis moved to the origin");
    } else {
      dy = -y[top];
      r.meta.Set("alignment", "highest point moved to the origin (one flank not measured to 14 mm)");
    }
  }
  for (auto& v : y) v += dy;
  const double z0 = SmoothingSpline(y, z, 0.0).Evaluate(0.0).f;
  for (auto& v : z) v -= z0;
}

ProfileData Finish(RawProfile r, const std::string& file, const ImportOptions& o) {
  if (r.y_mm.empty()) throw InputError(file, "", "no profile points");
  if (r.y_mm.size() < 4) {
    throw InputError(file, "", "has " + std::to_string(r.y_mm.size()) + " points (expected at least 4)");
  }
  if (o.expected && !o.kind && r.kind && *r.kind != *o.expected) {
    throw InputError(file, "",
                     std::string("is a ") + ToString(*r.kind) + " profile (its " + r.format +
                         " format says so), expected a " + ToString(*o.expected));
  }
  const ProfileKind kind = o.kind ? *o.kind : (r.kind ? *r.kind : (o.expected ? *o.expected : ProfileKind::kWheel));
  if (!o.kind && !r.kind && !o.expected) {
    throw InputError(file, "", "the format does not say wheel or rail (pass --kind wheel|rail)");
  }
  for (std::size_t i = 0; i < r.y_mm.size(); ++i) {
    if (!(std::abs(r.y_mm[i]) <= import::kMaxProfileCoordinateMm) ||
        !(std::abs(r.z_mm[i]) <= import::kMaxProfileCoordinateMm)) {
      throw InputError(file, r.line.empty() ? "" : AtLine(r.line[i]),
                       "point (" + FormatNumber(r.y_mm[i]) + ", " + FormatNumber(r.z_mm[i]) + ") mm is not within ±" +
                           FormatNumber(import::kMaxProfileCoordinateMm) + " mm (a profile spans under 200 mm)");
    }
  }
  r.meta.Set("points_read", std::to_string(r.y_mm.size()));
  if (o.align && !r.orientation_known) Orient(r, kind);
  Transform(r, o);
  KeepGraph(r, kind, file);
  // duplicate / NaN checks with the source line in the message
  for (std::size_t i = 1; i < r.y_mm.size(); ++i) {
    if (!(r.y_mm[i] > r.y_mm[i - 1])) {
      throw InputError(file, AtLine(r.line[i]), "y does not increase (duplicate point)");
    }
  }
  if (o.align) Align(r, kind, file);
  ProfileData p;
  p.kind = kind;
  p.name = !r.name.empty() ? r.name : std::filesystem::path(file).stem().string();
  p.meta.Set("source", std::filesystem::path(file).filename().string());
  p.meta.Set("source_format", r.format);
  p.meta.Set("frame", kind == ProfileKind::kWheel ? kWheelFrame : kRailFrame);
  for (const auto& [k, v] : r.meta.items()) p.meta.Set(k, v);
  p.y_mm = std::move(r.y_mm);
  p.z_mm = std::move(r.z_mm);
  if (o.thin_step_mm > 0.0) p = ThinToStep(p, o.thin_step_mm);
  ValidateProfilePoints(p.y_mm, p.z_mm, file);
  AnnotateFlangeDimensions(p);
  return p;
}

}  // namespace

const char* ToString(ImportFormat f) {
  switch (f) {
    case ImportFormat::kAuto:
      return "auto";
    case ImportFormat::kMiniProfWheel:
      return "miniprof-whl";
    case ImportFormat::kMiniProfRail:
      return "miniprof-ban";
    case ImportFormat::kMiniProfMpt:
      return "miniprof-mpt";
    case ImportFormat::kSimpack:
      return "simpack";
    case ImportFormat::kPrf:
      return "prf";
    case ImportFormat::kText:
      return "text";
  }
  return "?";
}

ProfileData ImportProfileText(const std::string& text, const std::string& file, const ImportOptions& o) {
  const ImportFormat f = o.format == ImportFormat::kAuto ? Detect(text, file) : o.format;
  RawProfile raw;
  switch (f) {
    case ImportFormat::kMiniProfWheel:
      raw = import::ReadMiniProfWheel(text, file, o.wheel_tape_offset_mm);
      break;
    case ImportFormat::kMiniProfRail:
      raw = import::ReadMiniProfRail(text, file);
      break;
    case ImportFormat::kMiniProfMpt:
      raw = import::ReadMiniProfMpt(text, file, o.index, o.kind ? o.kind : o.expected, o.wheel_tape_offset_mm);
      break;
    case ImportFormat::kSimpack:
      raw = import::ReadSimpack(text, file);
      break;
    case ImportFormat::kText:
      raw = import::ReadPlainText(text, file);
      break;
    case ImportFormat::kPrf: {
      ProfileData p = ParseProfileText(text, file);
      raw.kind = p.kind;
      raw.name = p.name;
      raw.format = "flange .prf";
      raw.meta = p.meta;
      raw.y_mm = p.y_mm;
      raw.z_mm = p.z_mm;
      for (std::size_t i = 0; i < raw.y_mm.size(); ++i) raw.line.push_back(i + 1);
      ImportOptions keep = o;
      keep.align = false;  // already in the flange frame
      return Finish(std::move(raw), file, keep);
    }
    case ImportFormat::kAuto:
      break;
  }
  return Finish(std::move(raw), file, o);
}

ProfileData ImportProfile(const std::filesystem::path& file, const ImportOptions& o) {
  // an HDF5 file is named for what it is (a contact table given as a wheel)
  const std::string h5_kind = h5::PeekFormatKind(file);
  if (!h5_kind.empty()) {
    throw InputError(file.string(), "",
                     "is a flange " + h5_kind + " file (HDF5), not a profile (.prf, MiniProf, SIMPACK or text)");
  }
  return ImportProfileText(ReadTextFile(file), file.string(), o);
}

int CountProfiles(const std::filesystem::path& file) {
  const std::string text = ReadTextFile(file);
  if (Detect(text, file.string()) == ImportFormat::kMiniProfMpt) {
    return import::CountMptProfiles(text, file.string());
  }
  return 1;
}

}  // namespace flange
