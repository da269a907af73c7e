#include "variable_caption.h"

#include <cctype>
#include <map>
#include <vector>

namespace flange::renders {

namespace {

std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : path) {
    if (c == '/') {
      if (!part.empty()) parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  if (!part.empty()) parts.push_back(part);
  return parts;
}

// "car_body" -> "car body", "wheelset_1" -> "wheelset 1"
std::string Words(std::string s) {
  for (char& c : s)
    if (c == '_') c = ' ';
  return s;
}

// "wheelset12" -> "wheelset 12"
std::string Numbered(const std::string& s) {
  std::size_t i = s.size();
  while (i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1]))) --i;
  return i == 0 || i == s.size() ? s : s.substr(0, i) + " " + s.substr(i);
}

const std::map<std::string, std::string> kAxis = {{"x", "longitudinal"}, {"y", "lateral"}, {"z", "vertical"}};

// a body's coordinate: "y" lateral displacement, "roll_rate" roll rate
std::string Coordinate(const std::string& name) {
  std::string base = name, kind;
  for (const char* suffix : {"_rate", "_acceleration"}) {
    const std::string sfx(suffix);
    if (name.size() > sfx.size() && name.compare(name.size() - sfx.size(), sfx.size(), sfx) == 0) {
      base = name.substr(0, name.size() - sfx.size());
      kind = sfx.substr(1);
    }
  }
  if (const auto a = kAxis.find(base); a != kAxis.end())
    return a->second + (kind.empty() ? " displacement" : kind == "rate" ? " velocity" : " acceleration");
  if (base == "roll" || base == "pitch" || base == "yaw") return base + (kind.empty() ? "" : " " + kind);
  return Words(name);
}

// "force_y" -> "lateral force", "accelerometer_z" -> "vertical accelerometer"
std::string Directional(const std::string& name) {
  const std::size_t u = name.rfind('_');
  if (u != std::string::npos && u + 2 == name.size())
    if (const auto a = kAxis.find(name.substr(u + 1)); a != kAxis.end())
      return a->second + " " + Words(name.substr(0, u));
  if (const auto a = kAxis.find(name); a != kAxis.end()) return a->second + " displacement";
  return Words(name);
}

const std::map<std::string, std::string> kWheelWords = {
    {"Q", "vertical force Q"}, {"Y", "lateral force Y"},         {"Fx", "longitudinal force Fx"},
    {"L_over_V", "Y/Q"},       {"mu_y", "lateral friction use"},
};

const std::map<std::string, std::string> kTopWords = {
    {"time", "time"},
    {"distance", "distance"},
    {"speed", "speed"},
    {"control_force", "speed controller force"},
    {"resistance", "running resistance"},
};

}  // namespace

std::string VariableCaption(const std::string& path) {
  const std::vector<std::string> p = Split(path);
  if (p.empty()) return path;
  if (p.size() == 1) {
    const auto t = kTopWords.find(p[0]);
    return t != kTopWords.end() ? t->second : Words(p[0]);
  }
  if (p[0] == "bodies" && p.size() == 3) return Words(p[1]) + " " + Coordinate(p[2]);
  if (p[0] == "sensors" && p.size() == 3) {
    std::string q = p[2];
    if (q.rfind("accelerometer_", 0) == 0) return Words(p[1]) + " " + Directional(q) + " reading";
    return Words(p[1]) + " " + Directional(q);
  }
  if ((p[0] == "elements" || p[0] == "stages") && p.size() == 3) return Words(p[1]) + " " + Directional(p[2]);
  if (p[0].rfind("wheelset", 0) == 0) {
    std::string out = Numbered(p[0]);
    for (std::size_t i = 1; i < p.size(); ++i) {
      const bool last = i + 1 == p.size();
      const auto w = kWheelWords.find(p[i]);
      out += " " + (last && w != kWheelWords.end() ? w->second : Directional(p[i]));
    }
    return out;
  }
  std::string out;
  for (const std::string& part : p) out += (out.empty() ? "" : " ") + Words(part);
  return out;
}

}  // namespace flange::renders
