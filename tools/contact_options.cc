#include "contact_options.h"

#include <cmath>
#include <filesystem>

#include "cli_common.h"
#include "flange/formats/error.h"
#include "flange/profiles/import.h"
#include "flange/profiles/rail_generator.h"
#include "flange/profiles/standard.h"

namespace flange::cli {

namespace {
const std::string kCommandLine = "<command line>";
constexpr double kMaxInclination = 0.2;  // rad (1:5); real rails: 0 to 1:10
}  // namespace

std::shared_ptr<const Profile> LoadProfileArg(const std::string& arg, ProfileKind kind) {
  const std::filesystem::path p(arg);
  if (std::filesystem::exists(p)) {
    ImportOptions o;
    o.expected = kind;
    ProfileData d = ImportProfile(p, o);
    if (d.kind != kind)
      throw InputError(arg, "", std::string("expected a ") + ToString(kind) + " profile, got a " + ToString(d.kind));
    return std::make_shared<Profile>(std::move(d));
  }
  // a path (a folder or an extension in it) that is not there is a missing
  // file, not a misspelt standard name
  if (p.has_parent_path() || p.has_extension())
    throw InputError(arg, "", "no such file (nor a standard profile name: see flange profile list)");
  const StandardProfileInfo& info = FindStandardProfile(arg);  // throws with the known names
  if (info.kind != kind)
    throw InputError("<command line>", "",
                     "'" + arg + "' is a " + ToString(info.kind) + " profile, expected a " + ToString(kind));
  return std::make_shared<Profile>(MakeStandardProfile(info.name));
}

void ContactOptions::Add(CLI::App* app, bool wheels_positional_ok) {
  (void)wheels_positional_ok;
  app->add_option("--wheel", wheel_,
                  "wheel profile for both sides: file (.prf, MiniProf, SIMPACK, text) or standard name");
  app->add_option("--rail", rail_, "rail profile for both sides: file or standard name")->capture_default_str();
  app->add_option("--left-wheel", left_wheel_, "left wheel profile (overrides --wheel)");
  app->add_option("--right-wheel", right_wheel_, "right wheel profile (overrides --wheel)");
  app->add_option("--left-rail", left_rail_, "left rail profile (overrides --rail)");
  app->add_option("--right-rail", right_rail_, "right rail profile (overrides --rail)");
  app->add_option("--r0", r0_m_, "nominal rolling radius (m)")->capture_default_str()->check(Within(0.2, 0.8));
  app->add_option("--inclination", inclination_, "rail inclination toward the track inside: rad or 1:N")
      ->capture_default_str();
  app->add_option("--gauge", gauge_mm_, "track gauge (mm), measured 14 mm below the crown")
      ->transform(LengthIn("mm"))
      ->capture_default_str()
      ->check(LengthWithin(900.0, 2000.0, "mm"));
  app->add_option("--back-to-back", back_to_back_mm_, "wheelset back-to-back distance (mm)")
      ->transform(LengthIn("mm"))
      ->capture_default_str()
      ->check(LengthWithin(900.0, 2000.0, "mm"));
  app->add_option("--tape-offset", tape_offset_mm_, "running circle to wheel inner face (mm)")
      ->transform(LengthIn("mm"))
      ->capture_default_str()
      ->check(Within(0.0, 200.0));
  scr_scw_opt_ =
      app->add_option("--scr-scw", scr_scw_mm_, "SCR-SCW distance (mm, §1.2.1.1); replaces --gauge/--back-to-back")
          ->transform(LengthIn("mm"))
          ->check(Within(0.0, 1200.0));
  app->add_option("--running-circles", running_circles_mm_,
                  "distance between running circles (mm); default back-to-back + 2 tape offsets")
      ->transform(LengthIn("mm"))
      ->check(Within(1000.0, 2000.0));
  app->add_option("--eta-y", eta_y_mm_, "two-point criterion: jump of the rail contact point (mm)")
      ->capture_default_str()
      ->check(Within(0.001, 50.0));
  app->add_option("--eta-n", eta_n_, "two-point criterion: n_y/n_z after the jump")
      ->capture_default_str()
      ->check(Within(0.001, 100.0));
}

contact::WheelsetSetup ContactOptions::Setup(std::shared_ptr<const Profile> wheel_override,
                                             const std::string& rail_override) const {
  contact::WheelsetSetup s;
  auto pick = [](const std::string& specific, const std::string& both) { return specific.empty() ? both : specific; };
  if (wheel_override) {
    s.left.wheel = s.right.wheel = wheel_override;
  } else {
    const std::string lw = pick(left_wheel_, wheel_), rw = pick(right_wheel_, wheel_);
    if (lw.empty() || rw.empty())
      throw std::invalid_argument("a wheel profile is needed: --wheel (or --left-wheel and --right-wheel)");
    s.left.wheel = LoadProfileArg(lw, ProfileKind::kWheel);
    s.right.wheel = rw == lw ? s.left.wheel : LoadProfileArg(rw, ProfileKind::kWheel);
  }
  const std::string lr = rail_override.empty() ? pick(left_rail_, rail_) : rail_override;
  const std::string rr = rail_override.empty() ? pick(right_rail_, rail_) : rail_override;
  s.left.rail = LoadProfileArg(lr, ProfileKind::kRail);
  s.right.rail = rr == lr ? s.left.rail : LoadProfileArg(rr, ProfileKind::kRail);
  const double inc = ParseAngle(inclination_, "--inclination");
  // rails lean inward by 0 to about 1:10; a plain number above 1:5 (0.2 rad)
  // is an inclination written as its n
  if (std::abs(inc) > kMaxInclination)
    throw InputError(kCommandLine, "--inclination",
                     inclination_ + " rad is not a rail inclination (at most " + Fmt(kMaxInclination, 1) +
                         " rad, 1:5)" + (inc >= 5.0 ? "; did you mean 1:" + inclination_ + "?" : ""));
  s.left.inclination_rad = s.right.inclination_rad = inc;
  const bool given = scr_scw_opt_ && scr_scw_opt_->count() > 0;
  for (contact::SideSetup* side : {&s.left, &s.right})
    side->scr_scw_mm =
        given ? scr_scw_mm_ : contact::ScrScwFromGauge(gauge_mm_, back_to_back_mm_, *side->rail, inc, tape_offset_mm_);
  s.r0_m = r0_m_;
  s.running_circles_mm = running_circles_mm_ > 0.0
                             ? running_circles_mm_
                             : contact::RunningCirclesFromBackToBack(back_to_back_mm_, tape_offset_mm_);
  std::string why;
  if (!s.IsValid(&why)) throw std::invalid_argument(why);
  return s;
}

contact::ContactCriteria ContactOptions::Criteria() const {
  contact::ContactCriteria c;
  c.eta_y_mm = eta_y_mm_;
  c.eta_n = eta_n_;
  std::string why;
  if (!c.IsValid(&why)) throw std::invalid_argument(why);
  return c;
}

std::string ContactOptions::Describe(const contact::WheelsetSetup& s) const {
  std::string out = s.left.wheel->name() + " on " + s.left.rail->name();
  if (s.right.wheel != s.left.wheel || s.right.rail != s.left.rail)
    out += " (right: " + s.right.wheel->name() + " on " + s.right.rail->name() + ")";
  out += ", inclination " + Fmt(s.left.inclination_rad, 4) + " rad, SCR-SCW " + Fmt(s.left.scr_scw_mm, 2) + " mm, r0 " +
         Fmt(s.r0_m, 3) + " m, running circles " + Fmt(s.running_circles_mm, 1) + " mm";
  return out;
}

}  // namespace flange::cli
