#include "track_command.h"

#include <cmath>
#include <iostream>
#include <variant>

#include "cli_common.h"
#include "flange/formats/text_fields.h"
#include "flange/formats/track_file.h"
#include "flange/tracks/file_data.h"
#include "flange/tracks/geometry.h"
#include "flange/tracks/layout_file.h"

namespace flange::cli {

TrackCommand::TrackCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("track",
                               "build track macrogeometry (curves, switches, points, vertical profile) into HDF5");
  app_->footer(
      "Examples:\n"
      "  flange track layout.toml -o track.h5\n"
      "  flange track --tangent 100 --curve r=600,h=0.1,p1=80,s=200,p2=80 -o curve.h5\n"
      "  flange track --s-curve l0=10,p11=70,s1=150,r1=300,h1=0.09,p12=60,l=10,p21=50,s2=140,r2=330,h2=0.1,p22=70 -o "
      "s.h5\n"
      "  flange track --switch preset=r65-1/11,facing,left -o switch.h5\n"
      "Quick forms are run through in the order tangents, curves, S-curves, switches; use a layout file for anything "
      "else.");
  app_->add_option("layout", layout_, "TOML layout file (see docs/commands/track.md)");
  app_->add_option("--tangent", tangents_, "a tangent of this length (m)")->check(Within(0.001, 1000000.0));
  app_->add_option(
      "--curve", curves_,
      "a curve: r=, h=, p1=, s=, p2=, side=right|left, dy=auto|m, l0=, l1=, transition=clothoid|cubic, smoothing=");
  app_->add_option("--s-curve", s_curves_,
                   "the S-curve of §1.2.1.2: l0, p11, s1, r1, h1, p12, l, p21, s2, r2, h2, p22, l1, transition");
  app_->add_option(
      "--switch", switches_,
      "a switch: preset=r65-1/11 or q, gauge, beta_n, alpha, r0, r, b_r, m; facing|trailing, left|right, l0, l1");
  app_->add_option("--measured", measured_,
                   "measured track geometry (§1.4.1.3.3, tab-separated N0 X Y Z Mark TW DZ Side)");
  app_->add_option("--gauge", gauge_, "standard track width for --measured (m)")
      ->transform(LengthIn("m"))
      ->capture_default_str()
      ->check(LengthWithin(0.5, 3.0, "m"));
  app_->add_option("--step", step_, "output step along the track (m)")
      ->capture_default_str()
      ->check(Within(0.001, 100.0));
  app_->add_option("--rail-distance", rail_distance_, "distance between rail head centres L_r (m)")
      ->capture_default_str()
      ->check(Within(0.5, 3.0));
  app_->add_option("--name", name_, "track name");
  app_->add_option("-o,--output,--out", out_, "output HDF5 file")->required();
  app_->add_flag("--json", json_, "print the summary as JSON");
}

namespace {

// A linear cant ramp without smoothing steps the cant rate at both of its
// ends: the bodies' roll rate and the dampers' forces step there (legal,
// as specified, but read as a fault by most and seen by P_CT and P_DE).
void WarnUnsmoothedCant(const tracks::TrackLayout& layout, const std::string& where) {
  int n = 0;
  for (const tracks::HorizontalSection& h : layout.horizontal) {
    ++n;
    const auto* c = std::get_if<tracks::CurveSection>(&h);
    if (!c || c->cant == 0.0 || c->smoothing > 0.0 || (c->entry <= 0.0 && c->exit <= 0.0)) continue;
    const double ramp = c->entry > 0.0 ? c->entry : c->exit;
    std::cerr << "flange: warning: " << where << ": section " << n << " (curve R " << Fmt(c->radius, 0) << " m, cant "
              << Fmt(c->cant * 1e3, 0) << " mm): its cant ramps have no smoothing, so the cant rate steps at each "
              << "ramp end (by " << FormatNumber(c->cant / layout.rail_distance / ramp) << " rad per m run, "
              << FormatNumber(c->cant / layout.rail_distance / ramp * 100.0 / 3.6)
              << " rad/s at 100 km/h) and the bodies' roll rate and damper forces step with it; smoothing= rounds "
                 "the kinks (docs/commands/track.md)\n";
  }
}

}  // namespace

int TrackCommand::Run() {
  tracks::TrackLayout layout;
  const bool quick =
      !tangents_.empty() || !curves_.empty() || !s_curves_.empty() || !switches_.empty() || !measured_.empty();
  if (!layout_.empty()) {
    if (quick) throw std::invalid_argument("give a layout file or quick forms, not both");
    layout = tracks::ReadLayoutFile(layout_);
  } else {
    if (!quick)
      throw std::invalid_argument(
          "nothing to build: give a layout file or --tangent/--curve/--s-curve/--switch/--measured");
    layout.step = step_;
    layout.rail_distance = rail_distance_;
    for (double l : tangents_) layout.horizontal.push_back(tracks::TangentSection{l, {}});
    auto append = [&](std::vector<tracks::HorizontalSection> v) {
      layout.horizontal.insert(layout.horizontal.end(), v.begin(), v.end());
    };
    for (const auto& c : curves_) append(tracks::ParseQuickCurve(c));
    for (const auto& c : s_curves_) append(tracks::ParseQuickSCurve(c));
    for (const auto& c : switches_) append(tracks::ParseQuickSwitch(c));
    if (!measured_.empty()) {
      tracks::MeasuredTrack m = tracks::ReadMeasuredTrack(measured_, gauge_);
      layout.horizontal.push_back(m.horizontal);
      layout.vertical.push_back(m.vertical);
    }
    layout.name = "track";
  }
  if (!name_.empty()) layout.name = name_;
  const tracks::TrackGeometry g = tracks::BuildTrack(layout);
  WarnUnsmoothedCant(layout, layout_.empty() ? "<command line>" : layout_);
  TrackFileData f = tracks::ToTrackFile(g);
  f.created_by = std::string("flange ") + FLANGE_VERSION + " track";
  WriteTrackFile(out_, f);
  if (json_) {
    nlohmann::json j;
    j["name"] = g.name;
    j["length_m"] = g.length();
    j["min_radius_m"] = std::isinf(g.min_radius()) ? nlohmann::json(nullptr) : nlohmann::json(g.min_radius());
    j["max_cant_m"] = g.max_cant();
    j["curves"] = nlohmann::json::array();
    for (const auto& c : g.curves)
      j["curves"].push_back({{"start_m", c.start},
                             {"radius_m", c.radius},
                             {"cant_m", c.cant},
                             {"side", c.right ? "right" : "left"},
                             {"balance_speed_kmh", c.balance_speed * 3.6}});
    j["sections"] = nlohmann::json::array();
    for (const auto& s : g.sections)
      j["sections"].push_back({{"type", s.type}, {"start_m", s.start}, {"length_m", s.length}, {"detail", s.detail}});
    PrintJson(j);
    return kExitOk;
  }
  std::cout << g.name << ": " << Fmt(g.length(), 3) << " m, " << g.s.size() << " samples every " << Fmt(layout.step, 3)
            << " m\n";
  std::cout << "  minimum radius "
            << (std::isinf(g.min_radius()) ? std::string("none (straight)") : Fmt(g.min_radius(), 1) + " m")
            << ", maximum cant " << Fmt(g.max_cant() * 1e3, 1) << " mm\n";
  for (const auto& s : g.sections)
    std::cout << "  " << s.type << " at " << Fmt(s.start, 2) << " m, " << Fmt(s.length, 3) << " m"
              << (s.detail.empty() ? "" : " (" + s.detail + ")") << "\n";
  for (const auto& c : g.curves)
    std::cout << "  curve at " << Fmt(c.start, 2) << " m: R " << Fmt(c.radius, 1) << " m "
              << (c.right ? "right" : "left") << ", cant " << Fmt(c.cant * 1e3, 1) << " mm, widening "
              << Fmt(c.widening * 1e3, 1) << " mm, balance speed V' " << Fmt(c.balance_speed * 3.6, 1) << " km/h\n";
  std::cout << "  -> " << out_ << "\n";
  return kExitOk;
}

}  // namespace flange::cli
