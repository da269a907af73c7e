#include "flange/formats/profile_file.h"

#include <cmath>
#include <cstdio>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/finite_values.h"
#include "flange/formats/text_fields.h"

namespace flange {

const char* ToString(ProfileKind kind) { return kind == ProfileKind::kWheel ? "wheel" : "rail"; }

ProfileKind ParseProfileKind(const std::string& text, const std::string& context) {
  const std::string k = ToLower(Trim(text));
  if (k == "wheel") return ProfileKind::kWheel;
  if (k == "rail") return ProfileKind::kRail;
  throw InputError(context, "", "kind '" + text + "' is not 'wheel' or 'rail'");
}

void Metadata::Set(const std::string& key, const std::string& value) {
  for (auto& [k, v] : items_) {
    if (k == key) {
      v = value;
      return;
    }
  }
  items_.emplace_back(key, value);
}

std::string Metadata::Get(const std::string& key) const {
  for (const auto& [k, v] : items_) {
    if (k == key) return v;
  }
  return {};
}

bool Metadata::Has(const std::string& key) const {
  for (const auto& kv : items_) {
    if (kv.first == key) return true;
  }
  return false;
}

ProfileData ParseProfileText(const std::string& text, const std::string& file) {
  ProfileData p;
  bool have_kind = false;
  const auto lines = SplitLines(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = Trim(lines[i]);
    const std::string where = AtLine(i + 1);
    if (line.empty()) continue;
    if (line.front() == '#') {
      std::string_view body = Trim(line.substr(1));
      const auto colon = body.find(':');
      if (colon == std::string_view::npos) continue;  // free comment
      const std::string key = ToLower(Trim(body.substr(0, colon)));
      const std::string value(Trim(body.substr(colon + 1)));
      if (key.empty() || key.find(' ') != std::string::npos) continue;
      if (!p.y_mm.empty()) {
        throw InputError(file, where, "header line after the data rows (headers go first)");
      }
      if (key == "name") {
        p.name = value;
      } else if (key == "kind") {
        p.kind = ParseProfileKind(value, file + ":" + where);
        have_kind = true;
      } else if (key == "units") {
        if (ToLower(value) != "mm") {
          throw InputError(file, where, "units '" + value + "' not supported (expected mm)");
        }
      } else {
        p.meta.Set(key, value);
      }
      continue;
    }
    const auto fields = SplitFields(line);
    if (fields.size() != 2) {
      throw InputError(file, where, "expected 2 columns 'y z', got " + std::to_string(fields.size()));
    }
    const auto y = ParseNumber(fields[0]);
    const auto z = ParseNumber(fields[1]);
    if (!y || !z) {
      throw InputError(file, where,
                       "'" + std::string(!y ? fields[0] : fields[1]) + "' is not a number (expected y z in mm)");
    }
    if (!std::isfinite(*y) || !std::isfinite(*z)) {
      throw InputError(file, where, "non-finite coordinate (expected finite y z in mm)");
    }
    if (!p.y_mm.empty() && !(*y > p.y_mm.back())) {
      throw InputError(file, where,
                       "y = " + std::string(fields[0]) +
                           " does not increase (previous row has y = " + std::to_string(p.y_mm.back()) + ")");
    }
    p.y_mm.push_back(*y);
    p.z_mm.push_back(*z);
  }
  if (!have_kind) throw InputError(file, "", "missing '# kind: wheel|rail' header");
  if (p.y_mm.size() < 4) {
    throw InputError(file, "", "has " + std::to_string(p.y_mm.size()) + " points (expected at least 4)");
  }
  if (p.name.empty()) p.name = std::filesystem::path(file).stem().string();
  return p;
}

ProfileData ReadProfileFile(const std::filesystem::path& file) {
  return ParseProfileText(ReadTextFile(file), file.string());
}

namespace {
// Header keys are single lower-case words and values single lines, or the
// file would not read back (imported headers can carry anything).
std::string HeaderKey(const std::string& key) {
  std::string k = ToLower(key);
  for (char& c : k) {
    if (c == ' ' || c == ':' || c == '\t' || c == '\n' || c == '\r') c = '_';
  }
  return k;
}
std::string HeaderValue(std::string v) {
  for (char& c : v) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return v;
}
}  // namespace

std::string FormatProfileText(const ProfileData& p) {
  std::string out = "# flange profile\n";
  out += "# name: " + HeaderValue(p.name) + "\n";
  out += std::string("# kind: ") + ToString(p.kind) + "\n";
  out += "# units: mm\n";
  for (const auto& [k, v] : p.meta.items()) {
    const std::string key = HeaderKey(k);
    if (key.empty() || key == "name" || key == "kind" || key == "units") continue;
    out += "# " + key + ": " + HeaderValue(v) + "\n";
  }
  char buf[64];
  for (std::size_t i = 0; i < p.y_mm.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.6f %.6f\n", p.y_mm[i], p.z_mm[i]);
    out += buf;
  }
  return out;
}

void WriteProfileFile(const std::filesystem::path& file, const ProfileData& p) {
  RequireFinite(p.y_mm, file.string(), "y");
  RequireFinite(p.z_mm, file.string(), "z");
  WriteTextAtomically(file, FormatProfileText(p));
}

}  // namespace flange
