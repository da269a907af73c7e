#include "simplified_table_command.h"

#include <cmath>
#include <iostream>

#include "cli_common.h"

namespace flange::cli {

SimplifiedTableCommand::SimplifiedTableCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("simplified-table",
                               "contact table from equivalent conicity and contact angle parameter (no profiles)");
  app_->footer("Example: flange simplified-table --lambda 0.05 --epsilon 0 --y-star 6.5 -o simplified.h5");
  app_->add_option("--lambda", g_.lambda, "equivalent conicity")->capture_default_str();
  app_->add_option("--epsilon", g_.epsilon, "contact angle parameter (E(y) = epsilon y)")
      ->capture_default_str()
      ->check(Within(-10.0, 10.0));
  app_->add_option("--beta0", beta0_deg_, "nominal contact angle (deg; default atan(lambda), the cone's)")
      ->check(Within(0.0, 89.0));
  app_->add_option("--y-star", y_star_mm_, "flange clearance: two-point contact from this shift on (mm)")
      ->capture_default_str()
      ->check(Within(0.001, 100.0));
  app_->add_option("--flange-angle", flange_deg_, "flange angle (deg)")
      ->capture_default_str()
      ->check(Within(1.0, 89.9));
  app_->add_option("--flange-point-y", y_r_mm_, "the flange's contact point on the rail, SCR y (mm)")
      ->capture_default_str()
      ->check(Within(-100.0, 100.0));
  app_->add_option("--flange-point-z", z_r_mm_, "and SCR z (mm)")->capture_default_str()->check(Within(-100.0, 100.0));
  app_->add_option("--r0", g_.r0_m, "nominal rolling radius (m)")->capture_default_str()->check(Within(0.2, 0.8));
  app_->add_option("--running-circles", g_.running_circles_m, "distance between the running circles (m)")
      ->capture_default_str()
      ->check(Within(1.0, 2.0));
  app_->add_option("--crown-radius", g_.crown_radius_m, "rail's transverse radius under the tread, for Hertz (m)")
      ->capture_default_str()
      ->check(Within(0.001, 10.0));
  app_->add_option("--corner-radius", g_.gauge_corner_radius_m, "rail's radius at the flange point, for Hertz (m)")
      ->capture_default_str()
      ->check(Within(0.001, 10.0));
  app_->add_option("-o,--output,--out", out_, "output HDF5 file (contact-table format)")->required();
  app_->add_flag("--json", json_, "print the summary as JSON");
}

int SimplifiedTableCommand::Run() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  g_.beta0_rad = beta0_deg_ >= 0.0 ? beta0_deg_ * kDeg : -1.0;
  g_.flange_angle_rad = flange_deg_ * kDeg;
  g_.flange_clearance_m = y_star_mm_ * 1e-3;
  g_.flange_y_rail_m = y_r_mm_ * 1e-3;
  g_.flange_z_rail_m = z_r_mm_ * 1e-3;
  ContactTableData t = contact::BuildSimplifiedTable(g_);
  t.created_by = std::string("flange ") + FLANGE_VERSION + " simplified-table";
  WriteContactTable(out_, t);
  const double beta0 = t.side[0].tread.field[kAngle][t.side[0].dy_m.size() / 2];
  if (json_) {
    PrintJson({{"lambda", g_.lambda},
               {"epsilon", g_.epsilon},
               {"beta0_rad", beta0},
               {"flange_clearance_m", g_.flange_clearance_m},
               {"flange_angle_rad", g_.flange_angle_rad},
               {"output", out_}});
    return kExitOk;
  }
  std::cout << "simplified contact geometry: lambda " << Fmt(g_.lambda, 4) << ", epsilon " << Fmt(g_.epsilon, 4)
            << ", beta0 " << Fmt(beta0 / kDeg, 3) << " deg, two-point contact at y* = " << Fmt(y_star_mm_, 3)
            << " mm, flange angle " << Fmt(flange_deg_, 2) << " deg\n  -> " << out_ << "\n";
  return kExitOk;
}

}  // namespace flange::cli
