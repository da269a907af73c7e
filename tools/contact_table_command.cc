#include "contact_table_command.h"

#include <unistd.h>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli_common.h"
#include "flange/contact/roller_table.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/text_fields.h"

namespace flange::cli {

ContactTableCommand::ContactTableCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("contact-table", "build the wheel-rail contact table (HDF5) the runtime interpolates");
  app_->footer("Example: flange contact-table --wheel s1002 --rail 60e1 --inclination 1:40 -o s1002_60e1.h5");
  geometry_.Add(app_);
  app_->add_option("--dy-min", grid_.dy_min_mm,
                   "lowest offset relative to the SCR-SCW distance (mm, toward the flange)")
      ->transform(LengthIn("mm"))
      ->capture_default_str()
      ->check(Within(-100.0, 100.0));
  app_->add_option("--dy-max", grid_.dy_max_mm, "highest offset relative to the SCR-SCW distance (mm)")
      ->transform(LengthIn("mm"))
      ->capture_default_str()
      ->check(Within(-100.0, 100.0));
  app_->add_option("--dy-step", grid_.dy_step_mm, "offset step (mm)")
      ->transform(LengthIn("mm"))
      ->capture_default_str()
      ->check(Within(0.001, 10.0));
  app_->add_option("--dalpha-max", grid_.dalpha_max_rad, "roll range +- (rad)")
      ->capture_default_str()
      ->check(Within(0.0, 0.2));
  app_->add_option("--dalpha-count", grid_.dalpha_count, "number of roll values (odd)")
      ->capture_default_str()
      ->check(Within(1.0, 1001.0));
  app_->add_option("--roller-radius", roller_radius_mm_,
                   "a roller rig's table (§1.1.8): the rail profile is the rollers' cross-section and this their "
                   "radius at its origin (mm); the patch takes the roller's curvature along the rolling direction")
      ->transform(LengthIn("mm"))
      ->check(Within(50.0, 5000.0));
  app_->add_option("--multipoint", grid_.multipoint.points,
                   "also store up to N potential contact points per entry with their profiles' separation along "
                   "each point's normal (§1.3.2), for the inertial rail's multi-point contact")
      ->check(Within(1.0, kMultipointMaxPoints));
  app_->add_option("--multipoint-gap", grid_.multipoint.gap_max_mm,
                   "leave out points further than this above the lowest (mm)")
      ->transform(LengthIn("mm"))
      ->capture_default_str()
      ->check(Within(0.01, 10.0));
  app_->add_option("--multipoint-width", grid_.multipoint.half_width_mm,
                   "the separation's offsets along each point's tangent run over +- this (mm)")
      ->transform(LengthIn("mm"))
      ->capture_default_str()
      ->check(Within(1.0, 50.0));
  app_->add_option("--multipoint-step", grid_.multipoint.step_mm, "and this apart (mm)")
      ->transform(LengthIn("mm"))
      ->capture_default_str()
      ->check(Within(0.05, 5.0));
  app_->add_option("--rail-at", rail_at_,
                   "S:PROFILE, repeated: both rails' profile from S m along the track on (rail profiles changing "
                   "along the track; -o is then the rail-tables file, .toml, with a table per profile beside it)");
  app_->add_option("--left-rail-at", left_rail_at_, "S:PROFILE, repeated: the left rail's alone");
  app_->add_option("--right-rail-at", right_rail_at_, "S:PROFILE, repeated: the right rail's alone");
  app_->add_option("-o,--output,--out", out_, "output HDF5 file (with --rail-at: the rail-tables file)")->required();
  app_->add_flag("-q,--quiet", quiet_, "no progress on stderr");
  app_->add_flag("--json", json_, "print the summary as JSON");
}

namespace {

struct RailStation {
  double s = 0;
  std::string profile;
};

// "S:PROFILE" stations in the order given, s increasing
std::vector<RailStation> ParseStations(const std::vector<std::string>& items, const char* option) {
  std::vector<RailStation> out;
  for (const std::string& item : items) {
    const std::size_t colon = item.find(':');
    RailStation st;
    char* end = nullptr;
    const std::string number = colon == std::string::npos ? "" : item.substr(0, colon);
    st.s = std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size() || !std::isfinite(st.s) || colon + 1 >= item.size())
      throw std::invalid_argument(std::string(option) + ": expected S:PROFILE (metres, a profile file or name), got '" +
                                  item + "'");
    st.profile = item.substr(colon + 1);
    if (!out.empty() && !(st.s > out.back().s))
      throw std::invalid_argument(std::string(option) + ": the stations must follow each other along the track (" +
                                  item + " after " + FormatNumber(out.back().s) + " m)");
    out.push_back(st);
  }
  return out;
}

}  // namespace

int ContactTableCommand::Run() {
  if (!rail_at_.empty() || !left_rail_at_.empty() || !right_rail_at_.empty()) {
    if (roller_radius_mm_ > 0.0)
      throw std::invalid_argument("--roller-radius: a roller rig's rollers keep their profile (no --rail-at)");
    if (grid_.multipoint.points > 0)
      throw std::invalid_argument("--multipoint: the rail tables along the track are two-point tables (no --rail-at)");
    return RunRailTables();
  }
  if (roller_radius_mm_ > 0.0 && grid_.multipoint.points > 0)
    throw std::invalid_argument("--multipoint: not for a roller rig's table (--roller-radius)");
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
  if (roller_radius_mm_ > 0.0) contact::FitToRollers(roller_radius_mm_ * 1e-3, &table);
  table.created_by = std::string("flange ") + FLANGE_VERSION + " contact-table";
  WriteContactTable(out_, table);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const ContactTableSide& l = table.side[0];
  if (json_) {
    nlohmann::json j;
    j["setup"] = geometry_.Describe(setup);
    j["output"] = out_;
    j["offsets"] = l.dy_m.size();
    j["rolls"] = l.dalpha_rad.size();
    if (table.roller_radius_m > 0.0) j["roller_radius_m"] = table.roller_radius_m;
    j["build_time_s"] = secs;
    for (int k = 0; k < 2; ++k) {
      const ContactTableSide& s = table.side[static_cast<std::size_t>(k)];
      const std::size_t mid = s.dalpha_rad.size() / 2;
      nlohmann::json side;
      side["two_point"] = s.has_two_point[mid] > 0.5;
      if (s.has_two_point[mid] > 0.5) {
        side["dy_star_m"] = s.dy_star_m[mid];
        side["flange_clearance_m"] = s.scr_scw_m - s.dy_star_m[mid];
      }
      j[k == 0 ? "left" : "right"] = side;
    }
    PrintJson(j);
    return kExitOk;
  }
  std::cout << geometry_.Describe(setup) << "\n";
  std::cout << "  grid: " << l.dy_m.size() << " offsets x " << l.dalpha_rad.size() << " rolls per side, built in "
            << Fmt(secs, 2) << " s\n";
  if (l.multipoint.points > 0)
    std::cout << "  multi-point: up to " << l.multipoint.points << " potential points per entry, separations over +-"
              << Fmt(l.multipoint.s_m.back() * 1e3, 1) << " mm\n";
  if (table.roller_radius_m > 0.0)
    std::cout << "  roller rig: rollers of radius " << Fmt(table.roller_radius_m * 1e3, 1)
              << " mm at the rail profile's origin\n";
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

// A table per distinct rail profile (the wheels and wheelset of the other
// options, that rail on both sides) and the rail-tables file listing each
// rail's stations (runtime/rail_tables.h), all written beside, then renamed.
int ContactTableCommand::RunRailTables() {
  const std::vector<RailStation> both = ParseStations(rail_at_, "--rail-at");
  std::array<std::vector<RailStation>, 2> side = {ParseStations(left_rail_at_, "--left-rail-at"),
                                                  ParseStations(right_rail_at_, "--right-rail-at")};
  for (std::vector<RailStation>& st : side)
    if (st.empty()) st = both;
  for (std::size_t k = 0; k < 2; ++k)
    if (side[k].empty())
      throw std::invalid_argument(std::string("no station for the ") + (k == 0 ? "left" : "right") +
                                  " rail: give --rail-at or --" + (k == 0 ? "left" : "right") + "-rail-at");
  const std::filesystem::path out(out_);
  if (out.extension() != ".toml")
    throw std::invalid_argument("-o " + out_ + ": with --rail-at the output is the rail-tables file, name.toml");
  std::vector<std::string> profiles;
  for (const std::vector<RailStation>& st : side)
    for (const RailStation& r : st)
      if (std::find(profiles.begin(), profiles.end(), r.profile) == profiles.end()) profiles.push_back(r.profile);
  auto table_name = [&](const std::string& profile) {
    const std::size_t i =
        static_cast<std::size_t>(std::find(profiles.begin(), profiles.end(), profile) - profiles.begin());
    return out.stem().string() + "_" + std::to_string(i + 1) + ".h5";
  };
  std::vector<std::filesystem::path> tables;
  for (const std::string& profile : profiles) tables.push_back(out.parent_path() / table_name(profile));
  std::vector<std::filesystem::path> outputs = tables;
  outputs.push_back(out);
  CheckOutputPaths(outputs, {});
  std::string text = "# rail profiles along the track: flange " + std::string(FLANGE_VERSION) +
                     " contact-table --rail-at (tables relative to this file)\n";
  for (std::size_t k = 0; k < 2; ++k)
    for (const RailStation& r : side[k])
      text += std::string("[[") + (k == 0 ? "left" : "right") + "]]\ns = " + FormatNumber(r.s, 17) + "\ntable = \"" +
              table_name(r.profile) + "\"  # " + r.profile + "\n";
  for (std::size_t i = 0; i < profiles.size(); ++i) {
    const contact::WheelsetSetup setup = geometry_.Setup(nullptr, profiles[i]);
    const auto t0 = std::chrono::steady_clock::now();
    ContactTableData table = contact::BuildContactTable(setup, geometry_.Criteria(), grid_);
    table.created_by = std::string("flange ") + FLANGE_VERSION + " contact-table --rail-at";
    WriteAtomically(tables[i], [&](const std::filesystem::path& tmp) { WriteContactTable(tmp, table); });
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet_)
      std::cerr << "rail table " << i + 1 << " of " << profiles.size() << ": " << profiles[i] << " in " << Fmt(secs, 2)
                << " s\n";
    if (!json_) std::cout << "  " << geometry_.Describe(setup) << " -> " << tables[i].string() << "\n";
  }
  WriteTextAtomically(out, text);
  if (json_) {
    nlohmann::json j;
    j["output"] = out_;
    j["tables"] = nlohmann::json::array();
    for (std::size_t i = 0; i < profiles.size(); ++i)
      j["tables"].push_back({{"rail", profiles[i]}, {"file", tables[i].string()}});
    j["left_stations"] = side[0].size();
    j["right_stations"] = side[1].size();
    PrintJson(j);
    return kExitOk;
  }
  std::cout << "  " << side[0].size() << " left and " << side[1].size() << " right stations -> " << out_ << "\n";
  return kExitOk;
}

}  // namespace flange::cli
