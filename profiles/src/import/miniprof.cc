// MiniProf files (Greenwood Engineering), §1.4.1.1.6.
//
// Wheels (.whl): header lines up to the first blank line, either the old
// style ("MINIPROF <numbers>" on line 1, "<Sd> <Sh> <qR> (Sd/Sh/qR)") or the
// new style ("#MINIWHEELPROF", "MINIPROF 2020", Sd/Sh/qR on their own line);
// rows "x y [a c ...]" with x measured from the inner face of the wheel
// toward the field side and y toward the flange tip. In SCW:
// y = tape_offset - x, z = -y.
//
// Rails (.ban/.BAN, key=value header; .mpt, INI sections with several
// profiles): rows per ColumnDef (X,Y[,A,C]) with X toward the gauge side
// (track inside) and Y up. In SCR: y = X, z = Y.
#include <cmath>

#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "raw_profile.h"

namespace flange::import {

bool ParseRow(std::string_view line, std::size_t need, double* out, std::string* bad, std::size_t max_fields) {
  line = Trim(line);
  while (!line.empty() && line.front() == '"') line = Trim(line.substr(1));
  const auto f = SplitFields(line);
  // a row may end in a remark (`... -0.036   " zig-zag pattern`, `... add
  // point`): the numbers are the fields before the first word
  std::size_t numbers = 0;
  while (numbers < f.size() && numbers <= max_fields && ParseNumber(f[numbers])) ++numbers;
  if (numbers > max_fields) {
    *bad = "more than " + std::to_string(max_fields) + " numbers in the row";
    return false;
  }
  for (std::size_t i = 0; i < need; ++i) {
    if (i >= f.size()) {
      *bad = "missing column " + std::to_string(i + 1);
      return false;
    }
    const auto v = ParseNumber(f[i]);
    if (!v || !std::isfinite(*v)) {
      *bad = "'" + std::string(f[i]) + "' in column " + std::to_string(i + 1) + " is not a finite number";
      return false;
    }
    out[i] = *v;
  }
  return true;
}

namespace {

std::string_view Unquote(std::string_view s) {
  s = Trim(s);
  if (!s.empty() && s.front() == '"') s.remove_prefix(1);
  if (!s.empty() && s.back() == '"') s.remove_suffix(1);
  return Trim(s);
}

// key=value header (.ban) or INI section body (.mpt)
struct KeyValues {
  Metadata values;
  bool Parse(std::string_view line) {
    const std::string_view s = Unquote(line);
    const auto eq = s.find('=');
    if (eq == std::string_view::npos || eq == 0) return false;
    values.Set(std::string(Trim(s.substr(0, eq))), std::string(Trim(s.substr(eq + 1))));
    return true;
  }
};

// Checks ColumnDef ("X,Y,A,C"): X,Y first, then only the angle (A) and
// curvature (C) columns MiniProf writes. Returns the number of fields a row
// may hold (the columns; without ColumnDef, kMaxRowFields).
std::size_t CheckColumnDef(const Metadata& kv, const std::string& file) {
  const std::string def = kv.Get("ColumnDef");
  if (def.empty()) return kMaxRowFields;
  const auto cols = SplitFields(def);
  if (cols.size() < 2 || ToLower(cols[0]) != "x" || ToLower(cols[1]) != "y") {
    throw InputError(file, "header ColumnDef", "'" + def + "' does not start with X,Y");
  }
  for (std::size_t i = 2; i < cols.size(); ++i) {
    const std::string c = ToLower(cols[i]);
    if (c != "a" && c != "c") {
      throw InputError(
          file, "header ColumnDef",
          "'" + def + "': column '" + std::string(cols[i]) + "' is not a MiniProf column (expected X,Y then A and C)");
    }
  }
  return cols.size();
}

// The numeric header fields MiniProf writes: empty or a finite number in
// their range (offsets and positions in mm, angles in degrees).
void CheckNumericHeader(const Metadata& kv, const std::string& file) {
  struct Field {
    const char* key;
    double max_abs;
  };
  static constexpr Field kFields[] = {{"xoffset", kMaxProfileCoordinateMm},
                                      {"yoffset", kMaxProfileCoordinateMm},
                                      {"baseoffset", kMaxProfileCoordinateMm},
                                      {"aligndx", kMaxProfileCoordinateMm},
                                      {"aligndy", kMaxProfileCoordinateMm},
                                      {"alignox", kMaxProfileCoordinateMm},
                                      {"alignoy", kMaxProfileCoordinateMm},
                                      {"tilt", 360.0},
                                      {"basetilt", 360.0},
                                      {"alignda", 360.0},
                                      {"crownradius", 1e5},
                                      {"areagain", 1e5},
                                      {"arealoss", 1e5},
                                      {"arearef", 1e5}};
  for (const auto& [key, value] : kv.items()) {
    const std::string k = ToLower(key);
    for (const Field& f : kFields) {
      if (k != f.key || Trim(value).empty()) continue;
      const auto v = ParseNumber(Trim(value));
      if (!v || !std::isfinite(*v) || std::abs(*v) > f.max_abs) {
        throw InputError(file, "header " + key,
                         "'" + value + "' is not a number within ±" + FormatNumber(f.max_abs) + " (a MiniProf " +
                             (f.max_abs == 360.0 ? "angle, degrees" : "length, mm") + ")");
      }
    }
  }
}

std::size_t DeclaredPoints(const Metadata& kv, const std::string& file) {
  const std::string s = kv.Get("XYPoints");
  if (s.empty()) return 0;
  const auto v = ParseNumber(s);
  if (!v || !(*v >= 1) || *v > 1e7 || *v != std::floor(*v)) {
    throw InputError(file, "header XYPoints", "'" + s + "' is not a point count (expected 1 .. 10000000)");
  }
  return static_cast<std::size_t>(*v);
}

void ReadRailRows(const std::vector<std::string_view>& lines, std::size_t first, std::size_t end,
                  const std::string& file, std::size_t max_fields, RawProfile& raw) {
  for (std::size_t i = first; i < end; ++i) {
    const std::string_view l = Trim(lines[i]);
    if (l.empty()) continue;
    double v[2];
    std::string bad;
    if (!ParseRow(l, 2, v, &bad, max_fields)) {
      throw InputError(file, AtLine(i + 1), bad + " (expected X Y in mm, then the ColumnDef columns)");
    }
    raw.y_mm.push_back(v[0]);
    raw.z_mm.push_back(v[1]);
    raw.line.push_back(i + 1);
  }
}

void CheckCount(RawProfile& raw, std::size_t declared, const std::string& file) {
  if (declared == 0) return;
  if (raw.y_mm.size() < declared) {
    throw InputError(
        file, "",
        "truncated: XYPoints=" + std::to_string(declared) + " but only " + std::to_string(raw.y_mm.size()) + " rows");
  }
  // more rows than declared: points added by hand after the measurement
  // (the CONTACT sample avg_low2.ban has one, with a remark), kept and noted
  if (raw.y_mm.size() > declared) {
    raw.meta.Set("rows_beyond_xypoints", std::to_string(raw.y_mm.size() - declared) + " (from line " +
                                             std::to_string(raw.line[declared]) + ")");
  }
}

}  // namespace

RawProfile ReadMiniProfWheel(const std::string& text, const std::string& file, double tape) {
  const auto lines = SplitLines(text);
  std::size_t i = 0;
  while (i < lines.size() && Trim(lines[i]).empty()) ++i;
  if (i == lines.size()) throw InputError(file, "", "empty file (expected a MiniProf wheel profile)");
  RawProfile raw;
  raw.kind = ProfileKind::kWheel;
  raw.orientation_known = true;
  const std::string first(Trim(lines[i]));
  if (first.rfind("#MINIWHEELPROF", 0) == 0) {
    raw.format = "MiniProf .whl (new #MINIWHEELPROF header)";
  } else if (first.rfind("MINIPROF", 0) == 0) {
    raw.format = "MiniProf .whl (old MINIPROF header)";
  } else {
    throw InputError(file, AtLine(i + 1),
                     "unknown MiniProf wheel variant (expected 'MINIPROF ...' "
                     "or '#MINIWHEELPROF' on the first line)");
  }
  raw.meta.Set("miniprof_header", first);
  // header: up to the first blank line
  std::size_t h = i + 1;
  for (; h < lines.size() && !Trim(lines[h]).empty(); ++h) {
    std::string_view l = Unquote(lines[h]);
    const std::string s(l);
    if (h == i + 1 && s.find(' ') == std::string::npos) {
      raw.name = s;  // the file name line
      continue;
    }
    const auto dots = s.find("..");
    const auto colon = s.find(':');
    if (dots != std::string::npos && colon != std::string::npos && dots < colon) {
      const std::string key(Trim(std::string_view(s).substr(0, dots)));
      const std::string value(Trim(std::string_view(s).substr(colon + 1)));
      if (!value.empty()) raw.meta.Set("miniprof_" + ToLower(key), value);
      continue;
    }
    if (s.find("Sd/Sh/qR") != std::string::npos) {
      const auto f = SplitFields(s);
      if (f.size() >= 3 && ParseNumber(f[0])) {
        raw.meta.Set("miniprof_sd_sh_qr_mm", std::string(f[0]) + " " + std::string(f[1]) + " " + std::string(f[2]));
      }
      continue;
    }
    const auto f = SplitFields(s);
    if (f.size() == 3 && ParseNumber(f[0]) && ParseNumber(f[1]) && ParseNumber(f[2])) {
      raw.meta.Set("miniprof_sd_sh_qr_mm", s);  // new style: numbers on their own line
      continue;
    }
    if (s.rfind("MINIPROF", 0) == 0) raw.meta.Set("miniprof_version", s);
  }
  if (h == lines.size()) {
    throw InputError(file, "", "no data rows after the header (expected a blank line, then x y rows)");
  }
  for (std::size_t k = h + 1; k < lines.size(); ++k) {
    const std::string_view l = Trim(lines[k]);
    if (l.empty()) continue;
    double v[2];
    std::string bad;
    if (!ParseRow(l, 2, v, &bad, kMaxRowFields)) {
      throw InputError(file, AtLine(k + 1), bad + " (expected x y in mm)");
    }
    raw.y_mm.push_back(tape - v[0]);
    raw.z_mm.push_back(-v[1]);
    raw.line.push_back(k + 1);
  }
  raw.meta.Set("miniprof_tape_offset_mm", std::to_string(tape));
  return raw;
}

RawProfile ReadMiniProfRail(const std::string& text, const std::string& file) {
  const auto lines = SplitLines(text);
  RawProfile raw;
  raw.kind = ProfileKind::kRail;
  raw.format = "MiniProf .ban (key=value header)";
  KeyValues kv;
  std::size_t i = 0;
  while (i < lines.size() && Trim(lines[i]).empty()) ++i;
  if (i == lines.size()) throw InputError(file, "", "empty file (expected a MiniProf rail profile)");
  for (; i < lines.size() && !Trim(lines[i]).empty(); ++i) {
    if (!kv.Parse(lines[i])) {
      throw InputError(file, AtLine(i + 1),
                       "unknown MiniProf rail variant (expected key=value "
                       "header lines, then a blank line)");
    }
  }
  if (!kv.values.Has("XYPoints") && !kv.values.Has("ColumnDef")) {
    throw InputError(file, "", "unknown MiniProf rail variant (no XYPoints or ColumnDef in header)");
  }
  for (const auto& [k, v] : kv.values.items()) {
    if (!v.empty()) raw.meta.Set("miniprof_" + ToLower(k), v);
  }
  raw.name = kv.values.Get("Filename");
  CheckNumericHeader(kv.values, file);
  const std::size_t fields = CheckColumnDef(kv.values, file);
  ReadRailRows(lines, i, lines.size(), file, fields, raw);
  CheckCount(raw, DeclaredPoints(kv.values, file), file);
  return raw;
}

namespace {
struct MptSection {
  std::string name;
  std::size_t first{}, end{};  // body lines [first, end)
};
std::vector<MptSection> MptSections(const std::vector<std::string_view>& lines, const std::string& file) {
  std::vector<MptSection> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view l = Trim(lines[i]);
    if (!l.empty() && l.front() == '[') {
      if (l.back() != ']') throw InputError(file, AtLine(i + 1), "unterminated [section] header");
      if (!out.empty()) out.back().end = i;
      const std::string name(l.substr(1, l.size() - 2));
      for (const MptSection& s : out) {
        if (s.name == name) {
          throw InputError(
              file, AtLine(i + 1),
              "[" + name + "] again (first at line " + std::to_string(s.first) + "; each section appears once)");
        }
      }
      out.push_back({name, i + 1, lines.size()});
    } else if (out.empty() && !l.empty()) {
      throw InputError(file, AtLine(i + 1), "unknown .mpt variant (expected an INI [FileInfo] section first)");
    }
  }
  return out;
}
}  // namespace

int CountMptProfiles(const std::string& text, const std::string& file) {
  const auto lines = SplitLines(text);
  int n = 0;
  for (const auto& s : MptSections(lines, file)) {
    if (s.name.rfind("Profile", 0) == 0 && s.name.size() > 13 && s.name.compare(s.name.size() - 6, 6, "Points") == 0) {
      ++n;
    }
  }
  return n;
}

RawProfile ReadMiniProfMpt(const std::string& text, const std::string& file, int index, std::optional<ProfileKind> kind,
                           double tape) {
  const auto lines = SplitLines(text);
  const auto sections = MptSections(lines, file);
  if (sections.empty()) throw InputError(file, "", "empty file (expected a MiniProf .mpt file)");
  const int count = CountMptProfiles(text, file);
  if (index < 1 || index > count) {
    throw InputError(file, "",
                     "has " + std::to_string(count) + " profiles (asked for number " + std::to_string(index) + ")");
  }
  const std::string info_name = "Profile" + std::to_string(index) + "Info";
  const std::string points_name = "Profile" + std::to_string(index) + "Points";
  RawProfile raw;
  raw.kind = kind.value_or(ProfileKind::kRail);
  raw.format = "MiniProf .mpt (profile " + std::to_string(index) + " of " + std::to_string(count) + ")";
  KeyValues kv;
  for (const auto& s : sections) {
    if (s.name == "FileInfo" || s.name == info_name) {
      for (std::size_t i = s.first; i < s.end; ++i) {
        const std::string_view l = Trim(lines[i]);
        if (l.empty() || l.rfind("MPD", 0) == 0) continue;  // MPD*: drawing entities
        if (!kv.Parse(l)) throw InputError(file, AtLine(i + 1), "expected key=value in [" + s.name + "]");
      }
    }
  }
  for (const auto& [k, v] : kv.values.items()) {
    if (!v.empty()) raw.meta.Set("miniprof_" + ToLower(k), v);
  }
  const MptSection* pts = nullptr;
  for (const auto& s : sections) {
    if (s.name == points_name) pts = &s;
  }
  if (!pts) throw InputError(file, "", "no [" + points_name + "] section");
  CheckNumericHeader(kv.values, file);
  const std::size_t fields = CheckColumnDef(kv.values, file);
  ReadRailRows(lines, pts->first, pts->end, file, fields, raw);
  CheckCount(raw, DeclaredPoints(kv.values, file), file);
  if (raw.kind == ProfileKind::kWheel) {
    for (std::size_t i = 0; i < raw.y_mm.size(); ++i) {
      raw.y_mm[i] = tape - raw.y_mm[i];
      raw.z_mm[i] = -raw.z_mm[i];
    }
  }
  raw.meta.Set("profile_index", std::to_string(index));
  return raw;
}

}  // namespace flange::import
