#include "plot_command.h"

#include <cstdio>
#include <filesystem>

#include "cli_common.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/scan_summary_file.h"
#include "flange/renders/figures.h"
#include "flange/renders/report.h"

namespace flange::cli {
namespace {

void AddCommon(CLI::App* a, std::string* file, std::string* out, int* width, int* height, std::string* title,
               bool* json) {
  a->add_option("file", *file, "input HDF5 file")->required();
  a->add_flag("--json", *json, "print what was drawn as JSON");
  a->add_option("-o,--output,--out", *out, "figure: .png, .svg or .pdf")->required();
  a->add_option("--width", *width, "width in pixels (PNG) or points (SVG, PDF), default 1200")
      ->check(Within(16.0, 20000.0));
  a->add_option("--height", *height, "height, default 800")->check(Within(16.0, 20000.0));
  a->add_option("--title", *title, "title above the figure (default: the file's name)");
}

}  // namespace

PlotCommand::PlotCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("plot", "report figures of results, tracks and irregularities (PNG, SVG, PDF)");
  app_->require_subcommand(1);
  results_ = app_->add_subcommand("results", "time histories of results variables");
  AddCommon(results_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  results_
      ->add_option("--var", job_.vars,
                   "dataset names, e.g. wheelset1/left/Q,wheelset1/right/Q (same units share a panel)")
      ->required()
      ->delimiter(',');
  results_->add_option("--vs", job_.vs, "abscissa: time or distance")->check(CLI::IsMember({"time", "distance"}));
  results_->add_option("--mark-ramps", job_.ramp_track,
                       "a track file (flange track): dashed lines where its cant ramps end (with --vs distance)");
  results_->footer(
      "Example: flange plot results results.h5 --var wheelset1/left/Q,wheelset1/right/Q --vs distance -o q.png");
  track_ = app_->add_subcommand("track", "plan view, curvature and cant against distance");
  AddCommon(track_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  irregularities_ =
      app_->add_subcommand("irregularities", "irregularities of both rails and their PSD against the target spectrum");
  AddCommon(irregularities_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  derailment_ = app_->add_subcommand("derailment", "derailment quotients of a wheelset with their limits (§1.4.3.1.4)");
  AddCommon(derailment_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  derailment_->add_option("--wheelset", job_.wheelset, "wheelset, counted from the front from 1 (default 1)")
      ->check(Within(1.0, 1000.0));
  derailment_->add_option("--vs", job_.vs, "abscissa: time or distance")->check(CLI::IsMember({"time", "distance"}));
  gangway_ = app_->add_subcommand("gangway", "a wheelset's lateral motion inside the flangeway (Figure 1.245)");
  AddCommon(gangway_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  gangway_->add_option("--wheelset", job_.wheelset, "wheelset, counted from the front from 1 (default 1)")
      ->check(Within(1.0, 1000.0));
  gangway_->add_option("--vs", job_.vs, "abscissa: time or distance")->check(CLI::IsMember({"time", "distance"}));
  pair_ = app_->add_subcommand("pair",
                               "a profile pair: contact points, rolling radius difference, contact angles, conicity");
  AddCommon(pair_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  contact_ = app_->add_subcommand("contact", "cross-section of a wheel on its rail at a time, with the contact forces");
  AddCommon(contact_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  contact_->add_option("--time", job_.time, "time of the run (s)")->required()->check(Within(0.0, 10000000.0));
  contact_->add_option("--wheel", job_.wheel, "wheelset number and side, e.g. 1L or 3R (default 1L)");
  contact_->add_option("--table", job_.table, "contact table of the run (default: the one the results name)");
  profile_ = app_->add_subcommand("profile", "wheel and rail profiles drawn to scale, with their curvature");
  profile_
      ->add_option("profiles", job_.profiles,
                   "profile files (.prf, MiniProf, SIMPACK, text) or standard names (s1002, 60e1, ...)")
      ->required();
  profile_->add_option("-o,--output,--out", job_.out, "figure: .png, .svg or .pdf")->required();
  profile_->add_option("--width", job_.width, "width in pixels (PNG) or points (SVG, PDF), default 1200")
      ->check(Within(16.0, 20000.0));
  profile_->add_option("--height", job_.height, "height, default 800")->check(Within(16.0, 20000.0));
  profile_->add_option("--title", job_.title, "title above the figure (default: the profiles' names)");
  profile_->add_flag("--json", json_, "print what was drawn as JSON");
  profile_->footer("Example: flange plot profile s1002 worn.whl 60e1 -o profiles.png");
  patch_ = app_->add_subcommand("patch", "a contact patch at a time: adhesion and slip zones, traction (FASTSIM)");
  AddCommon(patch_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  patch_->add_option("--time", job_.time, "time of the run (s)")->required()->check(Within(0.0, 10000000.0));
  patch_->add_option("--wheel", job_.wheel, "wheelset number and side, e.g. 1L or 3R (default 1L)");
  patch_->add_option("--contact", job_.slot, "tread or flange (default the one carrying more load)")
      ->check(CLI::IsMember({"tread", "flange"}));
  patch_->footer("Example: flange plot patch results.h5 --time 5.0 --wheel 1L -o patch.png");
  comfort_ = app_->add_subcommand("comfort", "ride comfort time series of a flange comfort -o file, with the classes");
  AddCommon(comfort_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  comfort_->footer(
      "Example: flange comfort results.h5 --sensor \"car body centre\" -o comfort.h5\n"
      "         flange plot comfort comfort.h5 -o comfort.png");
  creep_ = app_->add_subcommand("creep", "creep curves of a flange creep sweep, models side by side, and one patch");
  AddCommon(creep_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  creep_->add_option("--at", job_.at, "swept value whose patch is drawn (default: the middle point)")
      ->check(Within(-1e12, 1e12));
  creep_->footer(
      "Example: flange creep --curvatures 1.09,1.67 --load 8e4 --sweep xi_y=0:0.01:101 -o curves.h5\n"
      "         flange plot creep curves.h5 --at 0.002 -o creep.png");
  modes_ = app_->add_subcommand("modes", "root locus, damping and frequency against speed of a flange modes file");
  AddCommon(modes_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  modes_->footer(
      "Example: flange modes scenario.toml --speeds 5:80:2.5 -o modes.h5\n"
      "         flange plot modes modes.h5 -o root_locus.png");
  critical_ = app_->add_subcommand("critical-speed", "bifurcation diagram of a flange critical-speed file");
  AddCommon(critical_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  critical_->footer(
      "Example: flange critical-speed scenario.toml --speeds 40:110:5 --linear -o cs.h5\n"
      "         flange plot critical-speed cs.h5 -o bifurcation.png");
  scan_ = app_->add_subcommand("scan", "quantities of a flange scan against a parameter, a line per other level");
  AddCommon(scan_, &job_.file, &job_.out, &job_.width, &job_.height, &job_.title, &json_);
  scan_->get_option("file")->description("the scan's folder or its summary.h5");
  scan_->add_option("--quantity", job_.vars, "quantities of the summary, one panel each (comma-separated)")
      ->required()
      ->delimiter(',');
  scan_->add_option("--x", job_.x, "the parameter along x (default: the first numeric one)");
  scan_->add_option("--where", job_.where, "KEY=VALUE: only the cases with this value (repeatable)");
  scan_->footer(
      "Example: flange scan speeds.toml -o speeds\n"
      "         flange plot scan speeds --quantity Y_max,max_L_over_V --x run.speed_kmh -o y_max.png");
}

int PlotCommand::Run() {
  const auto figure = results_->parsed()      ? renders::ResultsFigure
                      : track_->parsed()      ? renders::TrackFigure
                      : derailment_->parsed() ? renders::DerailmentFigure
                      : contact_->parsed()    ? renders::ContactFigure
                      : patch_->parsed()      ? renders::PatchFigure
                      : creep_->parsed()      ? renders::CreepFigure
                      : comfort_->parsed()    ? renders::ComfortFigure
                      : modes_->parsed()      ? renders::ModesFigure
                      : critical_->parsed()   ? renders::CriticalSpeedFigure
                      : scan_->parsed()       ? renders::ScanFigure
                      : profile_->parsed()    ? renders::ProfilesFigure
                      : pair_->parsed()       ? renders::PairFigure
                      : gangway_->parsed()    ? renders::GangwayFigure
                                              : renders::IrregularitiesFigure;
  const std::string drawn = figure(job_);
  if (json_) {
    PrintJson({{"output", job_.out}, {"drawn", drawn}});
    return kExitOk;
  }
  std::printf("%s\n", drawn.c_str());
  return kExitOk;
}

ReportCommand::ReportCommand(CLI::App& parent) {
  app_ =
      parent.add_subcommand("report", "a folder of standard figures of a results file (or a scan) with an index page");
  app_->add_option("file", file_, "results HDF5 file (flange run), or a scan's folder (flange scan)")->required();
  app_->add_option("-o,--output,--out", out_, "report folder (created)")->required();
  app_->add_option("--table", table_, "contact table of the run (default: the one the results name)");
  app_->add_flag("--json", json_, "print what was written as JSON");
  app_->footer("Example: flange report results.h5 -o report/\n         flange report speeds/ -o speeds_report/");
}

int ReportCommand::Run() {
  const std::filesystem::path in(file_);
  const bool scan = std::filesystem::is_directory(in) || h5::PeekFormatKind(in) == kScanSummaryKind;
  if (scan && !table_.empty()) throw std::invalid_argument("--table is for a run's report, not a scan's");
  const std::string written = scan ? renders::WriteScanReport(file_, out_) : renders::WriteReport(file_, out_, table_);
  if (json_) {
    PrintJson({{"output", out_}, {"written", written}});
    return kExitOk;
  }
  std::printf("%s\n", written.c_str());
  return kExitOk;
}

}  // namespace flange::cli
