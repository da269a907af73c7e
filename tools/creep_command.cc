#include "creep_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_common.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/creep_curves_file.h"
#include "flange/formats/csv_table.h"
#include "flange/formats/error.h"
#include "flange/formats/text_fields.h"
#include "flange/runtime/contact/contact_table.h"
#include "flange/runtime/contact/creep_sweep.h"

namespace flange::cli {
namespace {

constexpr const char* kCommandLine = "<command line>";
constexpr double kLikelyKilonewtons = 1000.0;  // N: a contact load under it gets a warning

std::string Num(double v) { return FormatNumber(v, 4); }

// The forces of one model as the table and JSON show them; the moment and
// adhesion only where the model has them.
nlohmann::json ModelJson(const runtime::ModelForce& f) {
  nlohmann::json j;
  j["model"] = runtime::CreepModelName(f.model);
  j["fx_n"] = f.force.fx;
  j["fy_n"] = f.force.fy;
  j["mz_nm"] = f.has_moment ? nlohmann::json(f.moment) : nlohmann::json(nullptr);
  j["adhesion_fraction"] = f.has_adhesion ? nlohmann::json(f.force.adhesion_fraction) : nlohmann::json(nullptr);
  return j;
}

}  // namespace

SweepSpec ParseSweep(const std::string& text) {
  const std::size_t eq = text.find('=');
  auto bad = [&](const std::string& what) {
    return InputError(kCommandLine, "--sweep", what + ", got '" + text + "'");
  };
  if (eq == std::string::npos) throw bad("expected NAME=from:to:count (NAME: xi_x, xi_y, phi, load or friction)");
  SweepSpec s;
  s.name = std::string(Trim(std::string_view(text).substr(0, eq)));
  const auto& names = CreepSweepNames();
  if (std::find(names.begin(), names.end(), s.name) == names.end())
    throw bad("expected NAME to be xi_x, xi_y, phi, load or friction");
  std::vector<std::string_view> parts;
  for (std::string_view rest = std::string_view(text).substr(eq + 1);;) {
    const std::size_t colon = rest.find(':');
    parts.push_back(rest.substr(0, colon));
    if (colon == std::string_view::npos) break;
    rest = rest.substr(colon + 1);
  }
  if (parts.size() != 3) throw bad("expected from:to:count after '='");
  const auto from = ParseNumber(Trim(parts[0])), to = ParseNumber(Trim(parts[1])), count = ParseNumber(Trim(parts[2]));
  if (!from || !to || !std::isfinite(*from) || !std::isfinite(*to)) throw bad("expected finite from and to");
  if (!count || *count != std::floor(*count) || *count < 2 || *count > 100001)
    throw bad("expected a whole count of points from 2 to 100001");
  const int n = static_cast<int>(*count);
  for (int i = 0; i < n; ++i) s.values.push_back(*from + (*to - *from) * i / (n - 1));
  if (s.name == "load" || s.name == "friction")
    for (double v : s.values)
      if (s.name == "load" ? !(v > 0.0) : !(v >= 0.0))
        throw bad(s.name == "load" ? "expected loads > 0 (N)" : "expected friction coefficients >= 0");
  return s;
}

CreepCommand::CreepCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "creep", "one wheel-rail contact: Hertz patch, Kalker's coefficients and creep forces by model (§1.3.1.2.2)");
  app_->footer(
      "The patch from curvatures, radii, semi-axes or a contact table; the load as a force or an approach.\n"
      "Examples:\n"
      "  flange creep --wheel-radius 0.46 --wheel-profile-radius 0 --rail-radius 0.3 --load 80e3 --xi-y 1e-3\n"
      "  flange creep --semi-axes 6e-3,4e-3 --load 80e3 --spin 0.5 --model kalker,fastsim --json\n"
      "  flange creep --table s1002_60e1.h5 --dy 0.004 --load 80e3 --xi-y 2e-3\n"
      "  flange creep --curvatures 1.09,1.67 --load 80e3 --sweep xi_y=0:0.01:101 -o curves.h5 --csv curves.csv\n"
      "Units SI (m, N, Pa, 1/m); docs/commands/creep.md.");
  auto* g = app_->add_option_group("patch", "give exactly one of these");
  g->add_option("--curvatures", curvatures_, "A,B: half sums of the principal relative curvatures (1/m)")
      ->expected(2)
      ->delimiter(',')
      ->check(Within(1e-9, 1e6));
  g->add_option("--wheel-radius", wheel_radius_, "the wheel's rolling radius (m), with the two radii below")
      ->check(Within(1e-4, 100.0));
  app_->add_option("--wheel-profile-radius", wheel_profile_radius_,
                   "the wheel profile's radius across the rail (m; convex > 0, concave < 0, 0 straight)")
      ->capture_default_str()
      ->check(Within(-1e6, 1e6));
  app_->add_option("--rail-radius", rail_radius_, "the rail's crown radius (m; 0 flat)")
      ->capture_default_str()
      ->check(Within(0.0, 1e6));
  g->add_option("--semi-axes", semi_axes_, "a,b: the patch's semi-axes along and across the rolling direction (m)")
      ->expected(2)
      ->delimiter(',')
      ->check(Within(1e-7, 1.0));
  g->add_option("--table", table_, "a contact table (flange contact-table): curvatures at --dy, --dalpha");
  app_->add_option("--dy", dy_, "with --table: the wheel's offset over the rail (m)")
      ->transform(LengthIn("m"))
      ->capture_default_str()
      ->check(Within(-1.0, 1.0));
  app_->add_option("--dalpha", dalpha_, "with --table: the wheel's roll relative to the rail (rad)")
      ->capture_default_str()
      ->check(Within(-1.0, 1.0));
  app_->add_option("--side", side_, "with --table: left or right")
      ->capture_default_str()
      ->check(CLI::IsMember({"left", "right"}));
  app_->add_option("--contact", slot_, "with --table: tread or flange")
      ->capture_default_str()
      ->check(CLI::IsMember({"tread", "flange"}));
  app_->add_option("--load", load_, "normal load of the contact (N)")->check(Within(1e-6, 1e9));
  app_->add_option("--wheel-load", wheel_load_,
                   "with --table, instead of --load: the vertical wheel load Q (N); N = Q / cos(contact angle)")
      ->check(Within(1e-6, 1e9));
  app_->add_option("--approach", approach_, "instead of --load: the Hertz approach of the bodies (m)")
      ->check(Within(1e-12, 0.1));
  app_->add_option("--young", young_, "Young's modulus of both bodies (Pa; default 2.1e11)")->check(Within(1e3, 1e15));
  app_->add_option("--shear", shear_, "instead of --young: the shear modulus G (Pa)")->check(Within(1e3, 1e15));
  app_->add_option("--poisson", poisson_, "Poisson's ratio, in (0, 0.5)")
      ->capture_default_str()
      ->check(Within(1e-6, 0.499999));
  app_->add_option("--friction", friction_, "coefficient of friction")->capture_default_str()->check(Within(0.0, 10.0));
  app_->add_option("--xi-x", xi_x_, "longitudinal creepage xi_x (1)")->capture_default_str()->check(Within(-10, 10));
  app_->add_option("--xi-y", xi_y_, "lateral creepage xi_y (1)")->capture_default_str()->check(Within(-10, 10));
  app_->add_option("--spin", spin_, "spin creepage phi (1/m)")->capture_default_str()->check(Within(-1e4, 1e4));
  app_->add_option("--model", models_, "creep models, comma-separated: kalker, fastsim, polach, mueller, minov")
      ->capture_default_str();
  app_->add_option("--strips", strips_, "FASTSIM: strips across the patch")
      ->capture_default_str()
      ->check(Within(1, 1000));
  app_->add_option("--elements", elements_, "FASTSIM: elements along each strip")
      ->capture_default_str()
      ->check(Within(1, 1000));
  app_->add_option("--polach-ka", polach_ka_, "Polach's reduction factor kA (1: the 1999 model)")
      ->capture_default_str()
      ->check(Within(1e-6, 100.0));
  app_->add_option("--polach-ks", polach_ks_, "Polach's reduction factor kS")
      ->capture_default_str()
      ->check(Within(1e-6, 100.0));
  app_->add_flag("--no-polach-spin", no_polach_spin_, "Polach without its spin correction");
  app_->add_option("--mueller-m", mueller_m_, "Mueller's exponent m")->capture_default_str()->check(Within(0.01, 100));
  app_->add_option("--speed", speed_, "rolling speed (m/s): Minov's chi (Table 1.2)")
      ->capture_default_str()
      ->check(Within(0.0, 1000.0));
  app_->add_option("--sweep", sweep_, "NAME=from:to:count, NAME one of xi_x, xi_y, phi, load, friction");
  app_->add_option("-o,--output,--out", out_, "with --sweep: write the curves to this HDF5 file (flange plot creep)");
  app_->add_option("--csv", csv_, "write the result (one row per model, or per sweep point) to this CSV file");
  app_->add_flag("--json", json_, "print the result as JSON");
}

runtime::CreepSettings CreepCommand::Settings() const {
  runtime::CreepSettings s;
  s.material.poisson = poisson_;
  if (app_->count("--young") && app_->count("--shear"))
    throw InputError(kCommandLine, "--shear", "give Young's modulus or the shear modulus, not both");
  if (app_->count("--young")) s.material.young = young_;
  if (app_->count("--shear")) s.material.young = 2.0 * shear_ * (1.0 + poisson_);
  s.friction = friction_;
  s.speed = speed_;
  s.models.fastsim = {strips_, elements_};
  s.models.polach.k_a = polach_ka_;
  s.models.polach.k_s = polach_ks_;
  s.models.polach.spin = !no_polach_spin_;
  s.models.mueller_exponent = mueller_m_;
  return s;
}

runtime::CreepCase CreepCommand::Case(std::string* source) const {
  const int given = static_cast<int>(!curvatures_.empty()) + static_cast<int>(app_->count("--wheel-radius") > 0) +
                    static_cast<int>(!semi_axes_.empty()) + static_cast<int>(!table_.empty());
  if (given != 1)
    throw InputError(kCommandLine, "",
                     "give the patch exactly one way: --curvatures, --wheel-radius (with the "
                     "profile and rail radii), --semi-axes or --table");
  const bool radii_options = app_->count("--wheel-profile-radius") || app_->count("--rail-radius");
  if (radii_options && !app_->count("--wheel-radius"))
    throw InputError(kCommandLine, "--wheel-radius", "the profile and rail radii need the wheel's rolling radius");
  if ((app_->count("--dy") || app_->count("--dalpha")) && table_.empty())
    throw InputError(kCommandLine, "--dy", "--dy and --dalpha place the wheel in a --table");
  const runtime::CreepSettings s = Settings();
  runtime::CreepCase c;
  c.creepage = {xi_x_, xi_y_, spin_};
  double contact_angle = 0.0;  // of a table entry
  if (!curvatures_.empty()) {
    c.curvatures = {curvatures_[0], curvatures_[1]};
    *source = "curvatures A " + Num(c.curvatures.a) + " 1/m, B " + Num(c.curvatures.b) + " 1/m";
  } else if (app_->count("--wheel-radius")) {
    c.curvatures = runtime::CurvaturesFromRadii(wheel_radius_, wheel_profile_radius_, rail_radius_);
    *source = "radii: wheel rolling " + Num(wheel_radius_) + " m, wheel profile " +
              (wheel_profile_radius_ == 0.0 ? std::string("straight") : Num(wheel_profile_radius_) + " m") +
              ", rail crown " + (rail_radius_ == 0.0 ? std::string("flat") : Num(rail_radius_) + " m");
  } else if (!semi_axes_.empty()) {
    c.semi_axis_a = semi_axes_[0];
    c.semi_axis_b = semi_axes_[1];
    *source = "semi-axes a " + Num(1e3 * c.semi_axis_a) + " mm, b " + Num(1e3 * c.semi_axis_b) + " mm";
  } else {
    const runtime::ContactTable table = runtime::ContactTable::Load(table_);
    const runtime::WheelSide side = side_ == "left" ? runtime::WheelSide::kLeft : runtime::WheelSide::kRight;
    const runtime::ContactLookup look = table.Lookup(side, dy_, dalpha_);
    const runtime::ContactCandidate& k = slot_ == "tread" ? look.tread : look.flange;
    if (!k.valid)
      throw InputError(table_, side_ + "/" + slot_,
                       "no " + slot_ + " contact at dy " + Num(dy_) + " m, dalpha " + Num(dalpha_) + " rad");
    if (look.clamped)
      throw InputError(table_, side_ + "/dy",
                       "dy " + Num(dy_) + " m, dalpha " + Num(dalpha_) + " rad lie outside the table's grid");
    c.curvatures = runtime::CurvaturesFromContact(k);
    const double angle = k[kAngle], radius = k[kRollingRadius];
    contact_angle = angle;
    *source = "table " + table_ + ", " + side_ + " " + slot_ + " at dy " + Num(1e3 * dy_) + " mm, dalpha " +
              Num(dalpha_) + " rad: contact angle " + Num(angle * 180.0 / M_PI) + " deg, rolling radius " +
              Num(1e3 * radius) + " mm, spin of pure rolling sin(angle)/r " + Num(std::sin(angle) / radius) + " 1/m";
  }
  if (app_->count("--load") + app_->count("--approach") + app_->count("--wheel-load") != 1)
    throw InputError(kCommandLine, "--load",
                     "give the normal load (--load, N), the approach (--approach, m) or, with --table, the wheel "
                     "load (--wheel-load, N)");
  if (app_->count("--wheel-load") && table_.empty())
    throw InputError(kCommandLine, "--wheel-load", "the wheel load needs the contact angle of a --table entry");
  // a wheel carries tens of kN; under 1 kN a load in kN was most likely meant
  for (const auto& [option, value] : {std::pair{"--load", load_}, std::pair{"--wheel-load", wheel_load_}}) {
    if (app_->count(option) && value < kLikelyKilonewtons)
      Warn(option, Num(value) + " N is the weight of " + Num(value / 9.81) + " kg; did you mean " + Num(value) +
                       " kN (" + option + " " + FormatNumber(value * 1e3, 10) + ")?");
  }
  if (app_->count("--load")) {
    c.normal_force = load_;
  } else if (app_->count("--wheel-load")) {
    c.normal_force = wheel_load_ / std::cos(contact_angle);
  } else {
    if (c.semi_axis_a > 0.0)
      throw InputError(kCommandLine, "--approach", "an approach needs curvatures, not --semi-axes");
    c.normal_force = runtime::NormalForceForApproach(c.curvatures, approach_, s.material);
  }
  return c;
}

int CreepCommand::Run() {
  if (!out_.empty() && sweep_.empty())
    throw InputError(kCommandLine, "-o", "-o writes the curves of a --sweep; for one point use --json or --csv");
  const std::vector<runtime::CreepModel> models = runtime::ParseCreepModels(models_);
  const runtime::CreepSettings settings = Settings();
  std::string source;
  const runtime::CreepCase base = Case(&source);
  return sweep_.empty() ? RunPoint(base, models, settings, source) : RunSweep(base, models, settings, source);
}

// one point: every model's forces, the patch and Kalker's coefficients
int CreepCommand::RunPoint(const runtime::CreepCase& base, const std::vector<runtime::CreepModel>& models,
                           const runtime::CreepSettings& settings, const std::string& source) const {
  const runtime::CreepEvaluation e = runtime::EvaluateCreep(base, models, settings);
  const double mun = settings.friction * base.normal_force;
  if (!csv_.empty()) {
    std::string csv = "model,fx_n,fy_n,mz_nm,adhesion_fraction\n";
    for (const runtime::ModelForce& f : e.models)
      csv += std::string(runtime::CreepModelName(f.model)) + "," + CsvNumber(f.force.fx, csv_, "fx_n") + "," +
             CsvNumber(f.force.fy, csv_, "fy_n") + "," + (f.has_moment ? CsvNumber(f.moment, csv_, "mz_nm") : "") +
             "," + (f.has_adhesion ? CsvNumber(f.force.adhesion_fraction, csv_, "adhesion_fraction") : "") + "\n";
    WriteTextAtomically(csv_, csv);
  }
  if (json_) {
    nlohmann::json j;
    j["source"] = source;
    j["inputs"] = {
        {"normal_force_n", base.normal_force}, {"friction", settings.friction},  {"xi_x", base.creepage.xi},
        {"xi_y", base.creepage.eta},           {"phi_per_m", base.creepage.phi}, {"young_pa", settings.material.young},
        {"poisson", settings.material.poisson}};
    j["patch"] = {{"a_m", e.patch.a},
                  {"b_m", e.patch.b},
                  {"max_pressure_pa", e.patch.max_pressure},
                  {"approach_m", e.from_hertz ? nlohmann::json(e.patch.penetration) : nlohmann::json(nullptr)}};
    j["kalker"] = {{"c11", e.kalker.c11}, {"c22", e.kalker.c22}, {"c23", e.kalker.c23}, {"c33", e.kalker.c33}};
    j["models"] = nlohmann::json::array();
    for (const runtime::ModelForce& f : e.models) j["models"].push_back(ModelJson(f));
    PrintJson(j);
    return kExitOk;
  }
  std::cout << source << "\n  load " << Fmt(1e-3 * base.normal_force, 2) << " kN, friction "
            << Fmt(settings.friction, 3) << ", xi_x " << Num(base.creepage.xi) << ", xi_y " << Num(base.creepage.eta)
            << ", spin " << Num(base.creepage.phi) << " 1/m\n";
  std::cout << "Hertz patch: a " << Fmt(1e3 * e.patch.a, 3) << " mm, b " << Fmt(1e3 * e.patch.b, 3) << " mm (a/b "
            << Fmt(e.patch.a / e.patch.b, 3) << "), peak pressure " << Fmt(1e-6 * e.patch.max_pressure, 0) << " MPa"
            << (e.from_hertz ? ", approach " + Fmt(1e6 * e.patch.penetration, 2) + " um" : std::string()) << "\n";
  std::cout << "Kalker (nu " << Fmt(settings.material.poisson, 3) << "): C11 " << Fmt(e.kalker.c11, 3) << ", C22 "
            << Fmt(e.kalker.c22, 3) << ", C23 " << Fmt(e.kalker.c23, 3) << ", C33 " << Fmt(e.kalker.c33, 3) << "\n";
  std::printf("%-9s %11s %11s %11s %9s %9s\n", "model", "Fx (kN)", "Fy (kN)", "Mz (N m)", "|F|/muN", "adhesion");
  for (const runtime::ModelForce& f : e.models)
    std::printf("%-9s %11s %11s %11s %9s %9s\n", runtime::CreepModelName(f.model), Fmt(1e-3 * f.force.fx, 4).c_str(),
                Fmt(1e-3 * f.force.fy, 4).c_str(), f.has_moment ? Fmt(f.moment, 3).c_str() : "-",
                mun > 0.0 ? Fmt(std::hypot(f.force.fx, f.force.fy) / mun, 4).c_str() : "-",
                f.has_adhesion ? Fmt(f.force.adhesion_fraction, 3).c_str() : "-");
  if (!csv_.empty()) std::cout << "  -> " << csv_ << "\n";
  return kExitOk;
}

// the sweep: every point evaluated with the swept quantity set
int CreepCommand::RunSweep(const runtime::CreepCase& base, const std::vector<runtime::CreepModel>& models,
                           const runtime::CreepSettings& settings, const std::string& source) const {
  const SweepSpec sweep = ParseSweep(sweep_);
  const CreepCurvesData d = runtime::SweepCreep(base, models, settings, sweep.name, sweep.values, source);
  if (!out_.empty()) WriteCreepCurves(out_, d);
  if (!csv_.empty()) {
    CsvTable t;
    auto add = [&](const std::string& name, const std::vector<double>& col) {
      t.names.push_back(name);
      t.columns.push_back(col);
    };
    add(sweep.name, d.swept_values);
    add("normal_force_n", d.normal_force);
    add("a_m", d.a);
    add("b_m", d.b);
    add("max_pressure_pa", d.max_pressure);
    for (const CreepCurve& c : d.curves) {
      add(c.model + "_fx_n", c.fx);
      add(c.model + "_fy_n", c.fy);
      if (!c.mz.empty()) add(c.model + "_mz_nm", c.mz);
      if (!c.adhesion.empty()) add(c.model + "_adhesion_fraction", c.adhesion);
    }
    WriteCsvTable(csv_, t);
  }
  if (json_) {
    nlohmann::json j;
    j["source"] = source;
    j["swept"] = sweep.name;
    j["values"] = d.swept_values;
    j["a_m"] = d.a;
    j["b_m"] = d.b;
    j["models"] = nlohmann::json::object();
    for (const CreepCurve& c : d.curves) {
      nlohmann::json m = {{"fx_n", c.fx}, {"fy_n", c.fy}};
      if (!c.mz.empty()) m["mz_nm"] = c.mz;
      if (!c.adhesion.empty()) m["adhesion_fraction"] = c.adhesion;
      j["models"][c.model] = m;
    }
    PrintJson(j);
    return kExitOk;
  }
  std::cout << source << "\n  " << sweep.name << " from " << Num(sweep.values.front()) << " to "
            << Num(sweep.values.back())
            << (CreepSweepUnits(sweep.name) == "1" ? std::string() : " " + CreepSweepUnits(sweep.name)) << " in "
            << sweep.values.size() << " points\n";
  std::printf("%-9s %14s %14s\n", "model", "largest |F|", "at");
  for (const CreepCurve& c : d.curves) {
    std::size_t at = 0;
    for (std::size_t i = 1; i < c.fx.size(); ++i)
      if (std::hypot(c.fx[i], c.fy[i]) > std::hypot(c.fx[at], c.fy[at])) at = i;
    std::printf("%-9s %11.4f kN %14s\n", c.model.c_str(), 1e-3 * std::hypot(c.fx[at], c.fy[at]),
                Num(d.swept_values[at]).c_str());
  }
  if (!out_.empty()) std::cout << "  -> " << out_ << "\n";
  if (!csv_.empty()) std::cout << "  -> " << csv_ << "\n";
  return kExitOk;
}

}  // namespace flange::cli
