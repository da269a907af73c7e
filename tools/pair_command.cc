#include "pair_command.h"

#include <cmath>
#include <iostream>
#include <limits>

#include "cli_common.h"
#include "flange/formats/csv_table.h"
#include "flange/formats/h5file.h"
#include "flange/formats/profile_dataset.h"

namespace flange::cli {

using contact::PairResult;
using contact::Side;

double ConicityOrNaN(const contact::RrdCurve& rrd, double a, contact::ConicityMethod method) {
  try {
    contact::ConicityOptions o;
    o.method = method;
    return contact::EquivalentConicity(rrd, a, o).tan_gamma_e;
  } catch (const std::domain_error&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

std::string ContactType(const PairResult& r) { return r.two_point() ? "two-point" : "one-point"; }

PairCommand::PairCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("pair", "analyse a wheel/rail profile pair: contact points, dr(y), conicity, E(y)");
  app_->footer(
      "Example: flange pair --wheel s1002 --rail 60e1 --inclination 1:40 --gauge 1435 --back-to-back 1360 "
      "-o pair.h5 --csv pair.csv");
  geometry_.Add(app_);
  app_->add_option("--y-max", options_.y_max_mm, "lateral displacements run over [-y_max, y_max] (mm)")
      ->capture_default_str()
      ->check(Within(0.001, 100.0));
  app_->add_option("--step", options_.step_mm, "step of the lateral displacement (mm)")
      ->capture_default_str()
      ->check(Within(0.001, 10.0));
  app_->add_option("--sigma", options_.sigma_mm, "standard deviation of the normal weight (mm)")
      ->capture_default_str()
      ->check(Within(0.001, 100.0));
  app_->add_option("--interval", options_.interval_mm, "fit interval for lambda and epsilon (mm); 0 = flange clearance")
      ->capture_default_str()
      ->check(Within(0.0, 100.0));
  app_->add_flag("!--no-roll", options_.wheelset_roll, "keep the wheelset level instead of rolling it onto both rails");
  app_->add_option("-o,--output,--out", h5_out_, "write every curve to this HDF5 file");
  app_->add_option("--csv", csv_out_, "write one row per lateral displacement to this CSV file");
  app_->add_flag("--json", json_, "print the summary as JSON");
}

namespace {

void WriteH5(const std::string& path, const PairResult& r, const contact::WheelsetSetup& s) {
  h5::Writer w(path, "pair-analysis", 1);
  auto scaled = [](const std::vector<double>& v, double k) {
    std::vector<double> o(v);
    for (double& x : o) x *= k;
    return o;
  };
  w.WriteDataset("/y", scaled(r.y_mm, 1e-3), "m", "lateral displacement of the wheelset, + toward the left rail");
  w.WriteDataset("/roll", r.roll_rad, "rad", "wheelset roll, + lifts the left wheel");
  w.WriteDataset("/dr", scaled(r.dr_mm, 1e-3), "m", "rolling radius difference r_left - r_right");
  w.WriteDataset("/e", scaled(r.e_mm, 1e-3), "m rad", "E(y) = (beta_left - beta_right) / 2 * e0 (§1.3.1.1.3.2)");
  for (int k = 0; k < 2; ++k) {
    const std::string b = k == 0 ? "/left" : "/right";
    const contact::SideCurves& c = r.side[static_cast<std::size_t>(k)];
    w.WriteDataset(b + "/y_rail", scaled(c.y_rail, 1e-3), "m", "contact point on the rail, SCR y");
    w.WriteDataset(b + "/z_rail", scaled(c.z_rail, 1e-3), "m", "contact point on the rail, SCR z");
    w.WriteDataset(b + "/y_wheel", scaled(c.y_wheel, 1e-3), "m", "contact point on the wheel, SCW y");
    w.WriteDataset(b + "/z_wheel", scaled(c.z_wheel, 1e-3), "m", "contact point on the wheel, SCW z");
    w.WriteDataset(b + "/contact_angle", c.angle, "rad", "contact angle beta in SCR0, + toward the flange");
    w.WriteDataset(b + "/rolling_radius", scaled(c.rolling_radius, 1e-3), "m", "rolling radius at the contact");
    w.WriteDataset(b + "/curvature_wheel", scaled(c.curvature_wheel, 1e3), "1/m",
                   "lateral wheel curvature, convex > 0");
    w.WriteDataset(b + "/curvature_rail", scaled(c.curvature_rail, 1e3), "1/m", "lateral rail curvature, convex > 0");
    std::vector<double> fl(c.flange_contact.begin(), c.flange_contact.end());
    w.WriteDataset(b + "/flange_contact", fl, "1", "1 at and beyond the flange clearance of this side");
    const contact::FlangeContact& f = r.flange[static_cast<std::size_t>(k)];
    w.SetAttribute(b, "two_point", static_cast<long long>(f.found));
    w.SetAttribute(b, "clearance_m", f.found ? f.clearance_mm * 1e-3 : 0.0);
    w.SetAttribute(b, "flange_angle_rad", f.found ? f.flange.angle : 0.0);
    w.SetAttribute(b, "flange_y_rail_m", f.found ? f.flange.y_rail * 1e-3 : 0.0);
    w.SetAttribute(b, "flange_z_rail_m", f.found ? f.flange.z_rail * 1e-3 : 0.0);
    // the profiles themselves, for figures of the pair (Figure 1.113)
    WriteProfileDataset(w, b + "/wheel_profile", (k == 0 ? s.left : s.right).wheel->data());
    WriteProfileDataset(w, b + "/rail_profile", (k == 0 ? s.left : s.right).rail->data());
    w.SetAttribute(b, "wheel", (k == 0 ? s.left : s.right).wheel->name());
    w.SetAttribute(b, "rail", (k == 0 ? s.left : s.right).rail->name());
  }
  // EN 15302 conicity versus amplitude
  std::vector<double> amp, tg;
  for (double a = 0.5; a <= r.y_mm.back() + 1e-9; a += 0.1) {
    const double v = ConicityOrNaN(r.Rrd(), a);
    if (std::isnan(v)) continue;
    amp.push_back(a * 1e-3);
    tg.push_back(v);
  }
  if (!amp.empty()) {
    w.WriteDataset("/conicity/amplitude", amp, "m", "amplitude of the kinematic oscillation");
    w.WriteDataset("/conicity/tan_gamma_e", tg, "1", "equivalent conicity by EN 15302 integration");
  }
  const contact::SimplifiedContact& sc = r.simplified;
  w.SetAttribute("/", "lambda", sc.lambda);
  w.SetAttribute("/", "epsilon", sc.epsilon);
  w.SetAttribute("/", "beta0_rad", sc.beta0);
  w.SetAttribute("/", "e0_m", sc.e0_mm * 1e-3);
  w.SetAttribute("/", "sigma_m", r.sigma_mm * 1e-3);
  w.SetAttribute("/", "interval_m", r.interval_mm * 1e-3);
  w.SetAttribute("/", "contact_type", ContactType(r));
  w.SetAttribute("/", "r0_m", s.r0_m);
  w.SetAttribute("/", "inclination_rad", s.left.inclination_rad);
  w.SetAttribute("/", "scr_scw_left_m", s.left.scr_scw_mm * 1e-3);
  w.SetAttribute("/", "scr_scw_right_m", s.right.scr_scw_mm * 1e-3);
  w.Commit();
}

void WriteCsv(const std::string& path, const PairResult& r) {
  CsvTable t;
  auto col = [&](const std::string& name, std::vector<double> v) {
    t.names.push_back(name);
    t.columns.push_back(std::move(v));
  };
  col("y_mm", r.y_mm);
  col("dr_mm", r.dr_mm);
  col("roll_rad", r.roll_rad);
  col("e_mm_rad", r.e_mm);
  for (int k = 0; k < 2; ++k) {
    const std::string p = k == 0 ? "left_" : "right_";
    const contact::SideCurves& c = r.side[static_cast<std::size_t>(k)];
    col(p + "y_rail_mm", c.y_rail);
    col(p + "z_rail_mm", c.z_rail);
    col(p + "y_wheel_mm", c.y_wheel);
    col(p + "z_wheel_mm", c.z_wheel);
    col(p + "contact_angle_rad", c.angle);
    col(p + "rolling_radius_mm", c.rolling_radius);
    col(p + "flange_contact", std::vector<double>(c.flange_contact.begin(), c.flange_contact.end()));
  }
  WriteCsvTable(path, t);
}

}  // namespace

int PairCommand::Run() {
  const contact::WheelsetSetup setup = geometry_.Setup();
  const PairResult r = contact::AnalysePair(setup, geometry_.Criteria(), options_);
  if (!h5_out_.empty()) WriteH5(h5_out_, r, setup);
  if (!csv_out_.empty()) WriteCsv(csv_out_, r);
  const contact::RrdCurve rrd = r.Rrd();
  const double c2 = ConicityOrNaN(rrd, 2.0), c3 = ConicityOrNaN(rrd, 3.0), c4 = ConicityOrNaN(rrd, 4.0);
  const contact::SimplifiedContact& sc = r.simplified;
  if (json_) {
    nlohmann::json j;
    j["setup"] = geometry_.Describe(setup);
    j["contact_type"] = ContactType(r);
    for (int k = 0; k < 2; ++k) {
      const contact::FlangeContact& f = r.flange[static_cast<std::size_t>(k)];
      nlohmann::json side;
      side["two_point"] = f.found;
      if (f.found) {
        side["clearance_mm"] = f.clearance_mm;
        side["flange_angle_rad"] = f.flange.angle;
        side["flange_y_rail_mm"] = f.flange.y_rail;
        side["flange_z_rail_mm"] = f.flange.z_rail;
      }
      j[k == 0 ? "left" : "right"] = side;
    }
    auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    j["tan_gamma_e"] = {{"2mm", num(c2)}, {"3mm", num(c3)}, {"4mm", num(c4)}};
    j["lambda"] = sc.lambda;
    j["epsilon"] = sc.epsilon;
    j["beta0_rad"] = sc.beta0;
    j["interval_mm"] = r.interval_mm;
    j["sigma_mm"] = r.sigma_mm;
    PrintJson(j);
    return kExitOk;
  }
  auto con = [](double v) { return std::isnan(v) ? std::string("n/a") : Fmt(v, 3); };
  std::cout << geometry_.Describe(setup) << "\n";
  std::cout << "  contact type: " << ContactType(r) << "\n";
  for (int k = 0; k < 2; ++k) {
    const contact::FlangeContact& f = r.flange[static_cast<std::size_t>(k)];
    std::cout << "  " << (k == 0 ? "left " : "right") << ": ";
    if (f.found)
      std::cout << "flange clearance " << Fmt(f.clearance_mm, 3) << " mm, flange contact at y_r "
                << Fmt(f.flange.y_rail, 2) << " mm, angle " << Fmt(f.flange.angle, 4) << " rad\n";
    else std::cout << "no two-point contact within " << Fmt(options_.y_max_mm, 1) << " mm\n";
  }
  std::cout << "  equivalent conicity (EN 15302): " << con(c2) << " at 2 mm, " << con(c3) << " at 3 mm, " << con(c4)
            << " at 4 mm\n";
  std::cout << "  lambda " << Fmt(sc.lambda, 4) << ", contact angle parameter epsilon " << Fmt(sc.epsilon, 3)
            << ", beta0 " << Fmt(sc.beta0, 4) << " rad (interval " << Fmt(r.interval_mm, 2) << " mm, sigma "
            << Fmt(r.sigma_mm, 2) << " mm)\n";
  if (!h5_out_.empty()) std::cout << "  -> " << h5_out_ << "\n";
  if (!csv_out_.empty()) std::cout << "  -> " << csv_out_ << "\n";
  return kExitOk;
}

}  // namespace flange::cli
