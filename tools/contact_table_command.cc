#include "contact_table_command.h"

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli_common.h"

namespace flange::cli {

ContactTableCommand::ContactTableCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("contact-table", "build the wheel-rail contact table (HDF5) the runtime interpolates");
  app_->footer("Example: flange contact-table --wheel s1002 --rail 60e1 --inclination 1:40 -o s1002_60e1.h5");
  geometry_.Add(app_);
  app_->add_option("--dy-min", grid_.dy_min_mm,
                   "lowest offset relative to the SCR-SCW distance (mm, toward the flange)")
      ->capture_default_str()
      ->check(Within(-100.0, 100.0));
  app_->add_option("--dy-max", grid_.dy_max_mm, "highest offset relative to the SCR-SCW distance (mm)")
      ->capture_default_str()
      ->check(Within(-100.0, 100.0));
  app_->add_option("--dy-step", grid_.dy_step_mm, "offset step (mm)")
      ->capture_default_str()
      ->check(Within(0.001, 10.0));
  app_->add_option("--dalpha-max", grid_.dalpha_max_rad, "roll range +- (rad)")
      ->capture_default_str()
      ->check(Within(0.0, 0.2));
  app_->add_option("--dalpha-count", grid_.dalpha_count, "number of roll values (odd)")
      ->capture_default_str()
      ->check(Within(1.0, 1001.0));
  app_->add_option("-o,--out", out_, "output HDF5 file")->required();
  app_->add_flag("-q,--quiet", quiet_, "no progress on stderr");
}

int ContactTableCommand::Run() {
  const contact::WheelsetSetup setup = geometry_.Setup();
  const auto t0 = std::chrono::steady_clock::now();
  int last = -1;
  auto progress = [&](double f) {
    const int pct = static_cast<int>(f * 100.0);
    if (quiet_ || !isatty(2) || pct / 10 == last / 10) return;
    last = pct;
    std::fprintf(stderr, "\rcontact table: %3d %%", pct);
    if (pct >= 100) std::fprintf(stderr, "\n");
  };
  ContactTableData table = contact::BuildContactTable(setup, geometry_.Criteria(), grid_, progress);
  table.created_by = std::string("flange ") + FLANGE_VERSION + " contact-table";
  WriteContactTable(out_, table);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << geometry_.Describe(setup) << "\n";
  const ContactTableSide& l = table.side[0];
  std::cout << "  grid: " << l.dy_m.size() << " offsets x " << l.dalpha_rad.size() << " rolls per side, built in "
            << Fmt(secs, 2) << " s\n";
  for (int k = 0; k < 2; ++k) {
    const ContactTableSide& s = table.side[static_cast<std::size_t>(k)];
    const std::size_t mid = s.dalpha_rad.size() / 2;
    std::cout << "  " << (k == 0 ? "left " : "right") << ": ";
    if (s.has_two_point[mid] > 0.5)
      std::cout << "two-point contact at dy* = " << Fmt(s.dy_star_m[mid] * 1e3, 3) << " mm (dalpha = 0), "
                << Fmt((s.scr_scw_m - s.dy_star_m[mid]) * 1e3, 3) << " mm from the central position\n";
    else std::cout << "one-point contact over the grid (dalpha = 0)\n";
  }
  std::cout << "  -> " << out_ << "\n";
  return kExitOk;
}

}  // namespace flange::cli
