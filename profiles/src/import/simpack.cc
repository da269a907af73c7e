// SIMPACK rail-wheel profile files (.prw wheels, .prr rails). Layout:
// "header.begin ... header.end" (version, type 0 = rail / 1 = wheel), then
// "spline.begin" with the processing fields and "point.begin ... point.end"
// rows "y z [weight]"; '!' starts a comment. The processing fields are
// applied in SIMPACK's documented order: 1 minimum point distance, 2 shift,
// 3 rotation about x, 4 bounds, 5 mirroring, 6 order inversion, 7 length
// unit factor (user length / m). SIMPACK's profile frame has y pointing
// away from the track centre and z down; flange's SCW/SCR have y toward the
// flange / track inside and z up, so (y, z) -> (-y, -z).
#include <algorithm>
#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "raw_profile.h"

namespace flange::import {
namespace {

std::string_view StripComment(std::string_view l) {
  const auto bang = l.find('!');
  if (bang != std::string_view::npos) l = l.substr(0, bang);
  return Trim(l);
}

// A numeric processing field, within [lo, hi] (the message names both).
double Field(const Metadata& m, const std::string& key, double fallback, const std::string& file, double lo, double hi,
             const char* what) {
  const std::string s = m.Get(key);
  if (s.empty()) return fallback;
  std::string_view v = Trim(s);
  if (!v.empty() && v.front() == '\'') return fallback;  // quoted text
  const auto x = ParseNumber(v);
  if (!x || !std::isfinite(*x) || *x < lo || *x > hi) {
    throw InputError(file, key,
                     "'" + s + "' is not " + what + " (expected " + FormatNumber(lo) + " .. " + FormatNumber(hi) + ")");
  }
  return *x;
}

// A lengths-unit field: the bound is kMaxProfileCoordinateMm in the file's
// length unit (units.len.f is that unit per metre).
double Length(const Metadata& m, const std::string& key, double fallback, const std::string& file, double len_f) {
  const double bound = kMaxProfileCoordinateMm * len_f / 1000.0;
  return Field(m, key, fallback, file, -bound, bound, "a length in the file's unit");
}

// A switch: 0 or 1.
bool Flag(const Metadata& m, const std::string& key, const std::string& file) {
  const std::string s = m.Get(key);
  const auto v = ParseNumber(Trim(s));
  if (s.empty()) return false;
  if (!v || (*v != 0.0 && *v != 1.0)) throw InputError(file, key, "'" + s + "' is not a switch (expected 0 or 1)");
  return *v != 0.0;
}

}  // namespace

RawProfile ReadSimpack(const std::string& text, const std::string& file) {
  const auto lines = SplitLines(text);
  enum class Block { kNone, kHeader, kSpline, kPoints } block = Block::kNone;
  Metadata header, spline;
  RawProfile raw;
  bool saw_header = false, saw_points = false, closed_points = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view l = StripComment(lines[i]);
    if (l.empty()) continue;
    const std::string where = AtLine(i + 1);
    if (l == "header.begin") {
      block = Block::kHeader;
      saw_header = true;
      continue;
    }
    if (l == "header.end" || l == "spline.end") {
      block = Block::kNone;
      continue;
    }
    if (l == "spline.begin") {
      block = Block::kSpline;
      continue;
    }
    if (l == "point.begin") {
      if (block != Block::kSpline) throw InputError(file, where, "point.begin outside spline.begin/end");
      block = Block::kPoints;
      saw_points = true;
      continue;
    }
    if (l == "point.end") {
      block = Block::kSpline;
      closed_points = true;
      continue;
    }
    if (block == Block::kPoints) {
      double v[2];
      std::string bad;
      if (!ParseRow(l, 2, v, &bad, 3)) throw InputError(file, where, bad + " (expected y z [weight] rows)");
      raw.y_mm.push_back(v[0]);
      raw.z_mm.push_back(v[1]);
      raw.line.push_back(i + 1);
      continue;
    }
    const auto eq = l.find('=');
    if (block == Block::kNone || eq == std::string_view::npos) {
      throw InputError(
          file, where,
          "unexpected '" + std::string(l.substr(0, 40)) + "' (expected a SIMPACK header.begin/spline.begin block)");
    }
    const std::string key(Trim(l.substr(0, eq)));
    std::string value(Trim(l.substr(eq + 1)));
    (block == Block::kHeader ? header : spline).Set(key, value);
  }
  if (!saw_header) throw InputError(file, "", "no header.begin block (not a SIMPACK profile)");
  if (!saw_points || !closed_points) {
    throw InputError(file, "", "truncated: no complete point.begin ... point.end block");
  }
  const double version = Field(header, "version", 1.0, file, -1e9, 1e9, "a version number");
  if (version != 1.0) {
    throw InputError(file, "", "SIMPACK profile version " + header.Get("version") + " not supported (expected 1)");
  }
  const std::string type = header.Get("type");
  if (type == "0") raw.kind = ProfileKind::kRail;
  else if (type == "1") raw.kind = ProfileKind::kWheel;
  else throw InputError(file, "", "header type '" + type + "' (expected 0 = rail or 1 = wheel)");
  raw.format = std::string("SIMPACK ") + (type == "0" ? ".prr rail" : ".prw wheel");

  // units.len.f: the length unit per metre (1000 for mm, 1 for m, 39.37 for
  // inches); units.ang.f: the angle unit per radian (1, or 57.3 for degrees)
  const double len_f = Field(spline, "units.len.f", 1000.0, file, 1e-3, 1e6, "a length-unit factor");
  const double ang_f = Field(spline, "units.ang.f", 1.0, file, 1e-3, 1e3, "an angle-unit factor");
  const double dist_min = Length(spline, "point.dist.min", 0.0, file, len_f);
  if (dist_min < 0.0) throw InputError(file, "point.dist.min", "is negative (expected a distance ≥ 0)");
  const double shift_y = Length(spline, "shift.y", 0.0, file, len_f);
  const double shift_z = Length(spline, "shift.z", 0.0, file, len_f);
  const double rotate =
      Field(spline, "rotate", 0.0, file, -2.0 * M_PI * ang_f, 2.0 * M_PI * ang_f, "an angle within a turn") / ang_f;
  const double by0 = Length(spline, "bound.y.min", 1.0, file, len_f);
  const double by1 = Length(spline, "bound.y.max", 0.0, file, len_f);
  const double bz0 = Length(spline, "bound.z.min", 1.0, file, len_f);
  const double bz1 = Length(spline, "bound.z.max", 0.0, file, len_f);
  const bool mirror_y = Flag(spline, "mirror.y", file);
  const bool mirror_z = Flag(spline, "mirror.z", file);
  const bool invert = Flag(spline, "inversion", file);
  // kept as metadata only (flange fits its own smoothing spline); SIMPACK's
  // smoothing value is a factor between 0 (interpolating) and 1
  Field(spline, "approx.smooth", 0.0, file, 0.0, 1.0, "a smoothing value");

  // 1 (minimum point distance) is applied after 2-6 below: distances are
  // invariant under shift, rotation and mirroring.
  RawProfile out;
  out.kind = raw.kind;
  out.format = raw.format;
  out.orientation_known = true;
  const double c = std::cos(rotate), s = std::sin(rotate);
  for (std::size_t i = 0; i < raw.y_mm.size(); ++i) {
    double y = raw.y_mm[i], z = raw.z_mm[i];
    y += shift_y;
    z += shift_z;
    const double yr = c * y - s * z, zr = s * y + c * z;
    y = yr;
    z = zr;
    if (by0 < by1 && (y < by0 || y > by1)) continue;
    if (bz0 < bz1 && (z < bz0 || z > bz1)) continue;
    if (mirror_y) y = -y;
    if (mirror_z) z = -z;
    out.y_mm.push_back(y);
    out.z_mm.push_back(z);
    out.line.push_back(raw.line[i]);
  }
  if (dist_min > 0.0 && !out.y_mm.empty()) {
    RawProfile thin = out;
    thin.y_mm = {out.y_mm[0]};
    thin.z_mm = {out.z_mm[0]};
    thin.line = {out.line[0]};
    for (std::size_t i = 1; i < out.y_mm.size(); ++i) {
      if (std::hypot(out.y_mm[i] - thin.y_mm.back(), out.z_mm[i] - thin.z_mm.back()) >= dist_min) {
        thin.y_mm.push_back(out.y_mm[i]);
        thin.z_mm.push_back(out.z_mm[i]);
        thin.line.push_back(out.line[i]);
      }
    }
    out = thin;
  }
  if (invert) {
    std::reverse(out.y_mm.begin(), out.y_mm.end());
    std::reverse(out.z_mm.begin(), out.z_mm.end());
    std::reverse(out.line.begin(), out.line.end());
  }
  // 7: to mm, then SIMPACK frame -> flange frame
  const double to_mm = 1000.0 / len_f;
  for (std::size_t i = 0; i < out.y_mm.size(); ++i) {
    out.y_mm[i] = -out.y_mm[i] * to_mm;
    out.z_mm[i] = -out.z_mm[i] * to_mm;
  }
  for (const auto& [k, v] : spline.items()) out.meta.Set("simpack_" + k, v);
  std::string comment = spline.Get("comment");
  if (comment.size() >= 2 && comment.front() == '\'') comment = comment.substr(1, comment.find('\'', 1) - 1);
  out.name = comment;
  return out;
}

RawProfile ReadPlainText(const std::string& text, const std::string& file) {
  RawProfile raw;
  raw.format = "plain text (y z in mm)";
  const auto lines = SplitLines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string_view l = Trim(lines[i]);
    if (l.empty() || l.front() == '#' || l.front() == '!' || l.front() == '%') continue;
    double v[2];
    std::string bad;
    if (!ParseRow(l, 2, v, &bad, 2)) {
      // a single header row of column names is allowed at the top
      if (raw.y_mm.empty() && !ParseNumber(SplitFields(l).empty() ? "" : SplitFields(l)[0]) && i == 0) {
        continue;
      }
      throw InputError(file, AtLine(i + 1), bad + " (expected y z in mm)");
    }
    raw.y_mm.push_back(v[0]);
    raw.z_mm.push_back(v[1]);
    raw.line.push_back(i + 1);
  }
  if (raw.y_mm.empty()) throw InputError(file, "", "no data rows (expected y z in mm)");
  return raw;
}

}  // namespace flange::import
