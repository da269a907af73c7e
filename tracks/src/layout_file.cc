#include "flange/tracks/layout_file.h"

#include <cmath>
#include <map>
#include <numbers>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/formats/toml_input.h"

namespace flange::tracks {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using toml_input::Table;

// Bounds that keep a layout finite: beyond them a value is a typing error.
constexpr double kMaxLength = 1e6;  // m, any section or total
constexpr double kMaxRadius = 1e7;  // m
// a measured track's physical ranges: coordinates (m), cant (mm, a fifth of
// the rail distance, beyond any track's 180 mm) and gauge against the
// nominal (mm: narrowed by up to 20, widened by up to 50, BuildTrack's limit)
constexpr double kMaxCoordinate = 1e7, kMaxCantMm = 300.0, kMinGaugeMm = -20.0, kMaxGaugeMm = 50.0;

double Length(Table& t, const char* key, double fallback, bool required = false) {
  if (required && !t.Has(key)) t.Fail("", "missing '" + std::string(key) + "' in " + t.name());
  return t.NumberIn(key, fallback, 0.0, kMaxLength);
}

Friction ReadFriction(Table& t) {
  Friction f;
  const toml::node* n = t.Node("friction");
  if (!n) return f;
  if (n->is_number()) {
    f.outer = f.inner = f.flange = t.NumberIn("friction", 0.0, 0.0, 1.0);
    return f;
  }
  if (!n->is_table()) t.Fail("friction", t.Name("friction") + " must be a number or a table");
  Table ft = t.Section("friction");
  f.outer = ft.NumberIn("outer", f.outer, 0.0, 1.0);
  f.inner = ft.NumberIn("inner", f.inner, 0.0, 1.0);
  f.flange = ft.NumberIn("flange", f.flange, 0.0, 1.0);
  f.angle_from = ft.NumberIn("angle_from_deg", f.angle_from / kDeg, 0.0, 90.0) * kDeg;
  f.angle_to = ft.NumberIn("angle_to_deg", f.angle_to / kDeg, 0.0, 90.0) * kDeg;
  ft.Done();
  if (!(f.angle_to >= f.angle_from)) t.Fail("friction", "angle_to_deg must be >= angle_from_deg");
  return f;
}

Transition ParseTransition(const std::string& s, const std::string& file, const std::string& where) {
  if (s == "clothoid") return Transition::kClothoid;
  if (s == "cubic" || s == "cubic-parabola") return Transition::kCubicParabola;
  throw InputError(file, where, "transition must be 'clothoid' or 'cubic', got '" + s + "'");
}

SwitchParameters Preset(const std::string& name, const std::string& file, const std::string& where) {
  if (ToLower(name) == "r65-1/11") return R65Switch1in11();
  throw InputError(file, where, "unknown switch preset '" + name + "' (known: r65-1/11)");
}

}  // namespace

TrackLayout ReadLayoutFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml_input::Document doc = toml_input::Document::Read(path);
  Table root = doc.Root();
  TrackLayout l;
  l.name = root.String("name", path.stem().string());
  l.step = root.NumberIn("step", l.step, 1e-3, 100.0);
  l.rail_distance = root.NumberIn("rail_distance", l.rail_distance, 0.5, 3.0);
  const double gauge = root.NumberIn("gauge", 1.435, 0.5, 3.0);
  std::vector<Table> horizontal = root.Sections("horizontal");
  if (horizontal.empty()) throw InputError(file, "", "no [[horizontal]] sections");
  for (Table& t : horizontal) {
    const std::string where = t.Where();
    const std::string type = t.Choice("type", "", {"tangent", "curve", "switch", "points"});
    if (type == "tangent") {
      l.horizontal.push_back(TangentSection{Length(t, "length", 0, true), ReadFriction(t)});
    } else if (type == "curve") {
      CurveSection s;
      s.right = t.Enum("side", true, {{"right", true}, {"left", false}});
      if (!t.Has("radius")) t.Fail("", "missing 'radius' in a curve section");
      s.radius = t.NumberIn("radius", 0, 1.0, kMaxRadius);
      s.entry = Length(t, "entry", 0);
      s.steady = Length(t, "steady", 0);
      s.exit = Length(t, "exit", s.entry);
      s.cant = t.NumberIn("cant", 0, -0.3, 0.3);
      if (const toml::node* w = t.Node("widening")) {
        if (w->is_number()) s.widening = t.NumberIn("widening", 0.0, -0.05, 0.1);
        else if (w->value<std::string>() != std::optional<std::string>("auto"))
          t.Fail("widening", "widening must be a number (m) or \"auto\"");
      }
      s.transition = ParseTransition(t.String("transition", "clothoid"), file, t.Where("transition"));
      s.smoothing = Length(t, "smoothing", 0);
      s.friction = ReadFriction(t);
      l.horizontal.push_back(s);
    } else if (type == "switch") {
      SwitchSection s;
      const std::string preset = t.String("preset", "");
      if (!preset.empty()) s.parameters = Preset(preset, file, where);
      SwitchParameters& p = s.parameters;
      const bool need = preset.empty();
      auto number = [&](const char* key, double fallback, bool required) {
        if (required && !t.Has(key)) t.Fail("", "missing '" + std::string(key) + "' in a switch section");
        return t.NumberIn(key, fallback, -kMaxLength, kMaxLength);
      };
      p.q = number("q", p.q, need);
      p.gauge = t.NumberIn("gauge", need ? gauge : p.gauge, 0.5, 3.0);
      p.beta_n = number("beta_n", p.beta_n, need);
      p.alpha = number("alpha", p.alpha, need);
      p.r0 = number("r0", p.r0, need);
      p.r = number("r", p.r, need);
      p.b_r = number("b_r", p.b_r, need);
      p.m = number("m", p.m, need);
      p.d = number("d", p.d, false);
      p.r1 = number("r1", p.r1, false);
      s.facing = t.Bool("facing", true);
      s.left = t.Bool("left", false);
      s.friction = ReadFriction(t);
      l.horizontal.push_back(s);
    } else {
      PointSection s;
      if (t.Has("file")) {
        std::filesystem::path mp(t.String("file"));
        if (mp.is_relative()) mp = path.parent_path() / mp;
        MeasuredTrack m = ReadMeasuredTrack(mp, t.NumberIn("gauge", gauge, 0.5, 3.0));
        s = m.horizontal;
        l.vertical.push_back(m.vertical);
      } else {
        for (const auto& r : t.Rows("xy", 2)) {
          s.x.push_back(r[0]);
          s.y.push_back(r[1]);
        }
        for (const auto& r : t.Rows("cant", 3)) {
          s.cant_s.push_back(r[0]);
          s.cant_left.push_back(r[1]);
          s.cant_right.push_back(r[2]);
        }
        for (const auto& r : t.Rows("widening", 2)) {
          s.widening_s.push_back(r[0]);
          s.widening.push_back(r[1]);
        }
        if (s.x.size() < 2) t.Fail("xy", "a points section needs xy = [[x, y], ...] with >= 2 rows");
      }
      s.friction = ReadFriction(t);
      l.horizontal.push_back(s);
    }
    t.Done();
  }
  for (Table& t : root.Sections("vertical")) {
    const std::string type = t.Choice("type", "", {"slope", "points"});
    if (type == "slope") {
      l.vertical.push_back(SlopeSection{Length(t, "length", 0, true), t.NumberIn("grade_ppt", 0, -200.0, 200.0) * 1e-3,
                                        t.NumberIn("radius", 0, 0.0, kMaxRadius)});
    } else {
      VerticalPointSection s;
      for (const auto& r : t.Rows("sz", 2)) {
        s.s.push_back(r[0]);
        s.z.push_back(r[1]);
      }
      l.vertical.push_back(s);
    }
    t.Done();
  }
  root.Done();
  // the samples BuildTrack will make: bounded, so that a long layout with a
  // fine step is refused, not a memory exhaustion
  double length = 0.0;
  for (const HorizontalSection& h : l.horizontal) {
    if (const auto* t = std::get_if<TangentSection>(&h)) length += t->length;
    if (const auto* c = std::get_if<CurveSection>(&h)) length += c->entry + c->steady + c->exit;
  }
  constexpr double kMaxSamples = 2e7;
  if (length / l.step > kMaxSamples)
    throw InputError(file, "",
                     "the layout's " + FormatNumber(length) + " m at step " + FormatNumber(l.step) + " m make over " +
                         FormatNumber(kMaxSamples) + " samples (raise step)");
  return l;
}

MeasuredTrack ReadMeasuredTrack(const std::filesystem::path& path, double gauge_m) {
  const std::string file = path.string();
  const std::string text = ReadTextFile(path);
  MeasuredTrack m;
  std::vector<double> X, Y, Z, TW, DZ;
  std::vector<int> side;
  std::vector<std::size_t> lines;
  bool header = false;
  std::size_t line_no = 0;
  for (std::string_view raw : SplitLines(text)) {
    ++line_no;
    const std::string_view line = Trim(raw);
    if (line.empty()) continue;
    if (!header) {
      if (line.substr(0, 2) == "N0") header = true;
      continue;
    }
    std::vector<std::string_view> f;
    std::size_t start = 0;
    while (true) {
      const std::size_t tab = line.find('\t', start);
      f.push_back(Trim(line.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start)));
      if (tab == std::string_view::npos) break;
      start = tab + 1;
    }
    if (f.size() != 8)
      throw InputError(file, AtLine(line_no),
                       "expected 8 tab-separated fields (N0 X Y Z Mark TW DZ Side), got " + std::to_string(f.size()));
    double v[6];
    const int cols[6] = {1, 2, 3, 5, 6, 0};
    for (int k = 0; k < 5; ++k) {
      const auto x = ParseNumber(f[static_cast<std::size_t>(cols[k])]);
      if (!x)
        throw InputError(file, AtLine(line_no),
                         "field " + std::to_string(cols[k] + 1) + " ('" +
                             std::string(f[static_cast<std::size_t>(cols[k])]) + "') is not a number");
      if (!std::isfinite(*x))
        throw InputError(file, AtLine(line_no), "field " + std::to_string(cols[k] + 1) + " is not finite");
      v[k] = *x;
    }
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(v[k]) <= kMaxCoordinate))
        throw InputError(file, AtLine(line_no),
                         std::string("XYZ").substr(static_cast<std::size_t>(k), 1) + " = " + FormatNumber(v[k]) +
                             " m is beyond " + FormatNumber(kMaxCoordinate) + " m");
    if (!(std::abs(v[4]) <= kMaxCantMm))
      throw InputError(file, AtLine(line_no),
                       "DZ (cant) = " + FormatNumber(v[4]) + " mm is beyond " + FormatNumber(kMaxCantMm) + " mm");
    if (!(v[3] - gauge_m * 1e3 >= kMinGaugeMm && v[3] - gauge_m * 1e3 <= kMaxGaugeMm))
      throw InputError(file, AtLine(line_no),
                       "TW (track width) = " + FormatNumber(v[3]) + " mm is not within " + FormatNumber(kMinGaugeMm) +
                           " .. +" + FormatNumber(kMaxGaugeMm) + " mm of the gauge " + FormatNumber(gauge_m * 1e3) +
                           " mm (--gauge)");
    const std::string s = ToLower(f[7]);
    if (s != "left" && s != "right")
      throw InputError(file, AtLine(line_no), "Side must be Left or Right, got '" + std::string(f[7]) + "'");
    X.push_back(v[0]);
    Y.push_back(v[1]);
    Z.push_back(v[2]);
    TW.push_back(v[3] * 1e-3);
    DZ.push_back(v[4] * 1e-3);
    side.push_back(s == "left" ? 1 : -1);
    lines.push_back(line_no);
  }
  if (!header) throw InputError(file, "", "no header row starting with N0 (expected N0 X Y Z Mark TW DZ Side)");
  if (X.size() < 3) throw InputError(file, "", "need at least 3 measured points");
  // first chord along +X
  const double a = std::atan2(Y[1] - Y[0], X[1] - X[0]), ca = std::cos(a), sa = std::sin(a);
  double s = 0.0;
  for (std::size_t i = 0; i < X.size(); ++i) {
    const double dx = X[i] - X[0], dy = Y[i] - Y[0];
    if (i > 0) {
      const double cx = X[i] - X[i - 1], cy = Y[i] - Y[i - 1];
      const double chord = std::hypot(cx, cy);
      if (!(chord > 0.0)) throw InputError(file, AtLine(lines[i]), "point repeats the previous one");
      if (i > 1) {
        const double px = X[i - 1] - X[i - 2], py = Y[i - 1] - Y[i - 2];
        if (cx * px + cy * py <= 0.0)
          throw InputError(file, AtLine(lines[i]), "points are not monotonic along the track (the direction reverses)");
      }
      s += chord;
    }
    m.horizontal.x.push_back(ca * dx + sa * dy);
    m.horizontal.y.push_back(-sa * dx + ca * dy);
    m.horizontal.cant_s.push_back(s);
    m.horizontal.cant_left.push_back(side[i] > 0 ? DZ[i] : 0.0);
    m.horizontal.cant_right.push_back(side[i] < 0 ? DZ[i] : 0.0);
    m.horizontal.widening_s.push_back(s);
    m.horizontal.widening.push_back(TW[i] - gauge_m);
    m.vertical.s.push_back(s);
    m.vertical.z.push_back(Z[i] - Z[0]);
  }
  return m;
}

namespace {

std::map<std::string, std::string> KeyValues(const std::string& spec, const char* what) {
  std::map<std::string, std::string> kv;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = spec.find(',', start);
    const std::string item(
        Trim(std::string_view(spec).substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (!item.empty()) {
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos) kv[ToLower(item)] = "";
      else kv[ToLower(item.substr(0, eq))] = item.substr(eq + 1);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  (void)what;
  return kv;
}

double Get(std::map<std::string, std::string>& kv, const std::string& key, double fallback, const char* what,
           bool required = false) {
  const auto it = kv.find(key);
  if (it == kv.end()) {
    if (required) throw InputError("<command line>", what, "missing " + key + "=");
    return fallback;
  }
  const auto v = ParseNumber(it->second);
  if (!v || !std::isfinite(*v))
    throw InputError("<command line>", what, key + "=" + it->second + " is not a finite number");
  if (std::abs(*v) > kMaxRadius)
    throw InputError("<command line>", what, key + "=" + it->second + " is out of range (|value| <= 1e7)");
  kv.erase(it);
  return *v;
}

void NoneLeft(const std::map<std::string, std::string>& kv, const char* what) {
  if (!kv.empty()) throw InputError("<command line>", what, "unknown key '" + kv.begin()->first + "'");
}

Transition TransitionOf(std::map<std::string, std::string>& kv, const char* what) {
  const auto it = kv.find("transition");
  if (it == kv.end()) return Transition::kClothoid;
  const Transition t = ParseTransition(it->second, "<command line>", what);
  kv.erase(it);
  return t;
}

}  // namespace

std::vector<HorizontalSection> ParseQuickCurve(const std::string& spec) {
  const char* what = "--curve";
  auto kv = KeyValues(spec, what);
  CurveSection c;
  c.radius = Get(kv, "r", 0, what, true);
  c.cant = Get(kv, "h", 0, what);
  c.entry = Get(kv, "p1", 0, what);
  c.steady = Get(kv, "s", 0, what);
  c.exit = Get(kv, "p2", c.entry, what);
  c.smoothing = Get(kv, "smoothing", 0, what);
  const double l0 = Get(kv, "l0", 50, what), l1 = Get(kv, "l1", 50, what);
  if (auto it = kv.find("side"); it != kv.end()) {
    if (it->second != "right" && it->second != "left")
      throw InputError("<command line>", what, "side must be right or left");
    c.right = it->second == "right";
    kv.erase(it);
  }
  if (auto it = kv.find("dy"); it != kv.end()) {
    if (it->second != "auto") c.widening = Get(kv, "dy", 0, what);
    else kv.erase(it);
  }
  c.transition = TransitionOf(kv, what);
  NoneLeft(kv, what);
  std::vector<HorizontalSection> out;
  if (l0 > 0) out.push_back(TangentSection{l0, {}});
  out.push_back(c);
  if (l1 > 0) out.push_back(TangentSection{l1, {}});
  return out;
}

std::vector<HorizontalSection> ParseQuickSCurve(const std::string& spec) {
  const char* what = "--s-curve";
  auto kv = KeyValues(spec, what);
  SCurveParameters p;
  p.l0 = Get(kv, "l0", 10, what);
  p.p11 = Get(kv, "p11", 0, what, true);
  p.s1 = Get(kv, "s1", 0, what, true);
  p.r1 = Get(kv, "r1", 0, what, true);
  p.h1 = Get(kv, "h1", 0, what);
  p.p12 = Get(kv, "p12", p.p11, what);
  p.l = Get(kv, "l", 10, what);
  p.p21 = Get(kv, "p21", 0, what, true);
  p.s2 = Get(kv, "s2", 0, what, true);
  p.r2 = Get(kv, "r2", 0, what, true);
  p.h2 = Get(kv, "h2", 0, what);
  p.p22 = Get(kv, "p22", p.p21, what);
  p.l_after = Get(kv, "l1", 50, what);
  p.transition = TransitionOf(kv, what);
  NoneLeft(kv, what);
  return SCurve(p);
}

std::vector<HorizontalSection> ParseQuickSwitch(const std::string& spec) {
  const char* what = "--switch";
  auto kv = KeyValues(spec, what);
  SwitchSection s;
  bool preset = false;
  if (auto it = kv.find("preset"); it != kv.end()) {
    s.parameters = Preset(it->second, "<command line>", what);
    kv.erase(it);
    preset = true;
  }
  SwitchParameters& p = s.parameters;
  p.q = Get(kv, "q", p.q, what, !preset);
  p.gauge = Get(kv, "gauge", preset ? p.gauge : 1.435, what);
  p.beta_n = Get(kv, "beta_n", p.beta_n, what, !preset);
  p.alpha = Get(kv, "alpha", p.alpha, what, !preset);
  p.r0 = Get(kv, "r0", p.r0, what, !preset);
  p.r = Get(kv, "r", p.r, what, !preset);
  p.b_r = Get(kv, "b_r", p.b_r, what, !preset);
  p.m = Get(kv, "m", p.m, what, !preset);
  const double l0 = Get(kv, "l0", 10, what), l1 = Get(kv, "l1", 20, what);
  for (const char* flag : {"facing", "trailing", "left", "right"}) {
    if (auto it = kv.find(flag); it != kv.end()) {
      if (!it->second.empty()) throw InputError("<command line>", what, std::string(flag) + " takes no value");
      if (std::string(flag) == "trailing") s.facing = false;
      if (std::string(flag) == "left") s.left = true;
      kv.erase(it);
    }
  }
  NoneLeft(kv, what);
  std::vector<HorizontalSection> out;
  if (l0 > 0) out.push_back(TangentSection{l0, {}});
  out.push_back(s);
  if (l1 > 0) out.push_back(TangentSection{l1, {}});
  return out;
}

}  // namespace flange::tracks
