#include "render_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "cli_common.h"
#include "flange/formats/contact_table_file.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/results_schema.h"
#include "flange/renders/mode_scenes.h"
#include "flange/renders/run_scenes.h"
#include "flange/renders/snapshot.h"

namespace flange::cli {

void RenderCommand::AddCommon(CLI::App* a) {
  a->add_option("file", file_, "results HDF5 file (flange run)")->required();
  a->add_option("--camera", camera_, "side, front, bird or follow (default side)")
      ->check(CLI::IsMember({"side", "front", "bird", "follow"}));
  a->add_option("--body", focus_, "body the camera looks at, e.g. 'front bogie' (default the car body)");
  a->add_option("--eye", eye_, "explicit camera: eye x,y,z (m) in the body's track frame (x ahead, y left, z up)")
      ->delimiter(',')
      ->expected(3);
  a->add_option("--target", target_, "explicit camera: the point looked at, x,y,z (m, default 0,0,1)")
      ->delimiter(',')
      ->expected(3);
  a->add_option("--table", table_, "contact table of the run (default: the one the results name)");
  a->add_option("--width", width_, "pixels, default 1920")->check(Within(16.0, 16384.0));
  a->add_option("--height", height_, "pixels, default 1080")->check(Within(16.0, 16384.0));
  a->add_option("--antialias", antialias_, "samples per pixel side, 1 .. 4 (default 1)")->check(CLI::Range(1, 4));
  a->add_flag("--forces", forces_, "draw the contact forces on the wheels: normal (orange) and creep (blue)");
  a->add_option("--force-scale", force_scale_, "arrow length in m per 100 kN (default 1; implies --forces)")
      ->check(Within(1e-06, 1000.0));
  a->add_option("--exaggerate", exaggerate_,
                "factor on the rails' irregularities as the wheels ran over them (default 1; 0 draws ideal rails)")
      ->check(CLI::NonNegativeNumber)
      ->check(Within(0.0, 10000.0));
  a->add_flag("--no-overlay", no_overlay_, "leave out the time and speed line");
  a->add_flag("--json", json_, "print what was drawn as JSON");
}

RenderCommand::RenderCommand(CLI::App& parent) {
  app_ = parent.add_subcommand("render", "off-screen 3D snapshots of a run (OSMesa, no display needed)");
  app_->require_subcommand(1);
  snapshot_ = app_->add_subcommand("snapshot", "one PNG at a time of the run");
  AddCommon(snapshot_);
  snapshot_->add_option("--time", time_, "time of the run (s)")->required()->check(Within(0.0, 10000000.0));
  snapshot_->add_option("-o,--output,--out", out_, "PNG file")->required();
  snapshot_->footer("Example: flange render snapshot results.h5 --time 5.0 --camera side -o shot.png");
  sequence_ = app_->add_subcommand("sequence", "numbered PNG frames over an interval (an animation to assemble)");
  AddCommon(sequence_);
  sequence_->add_option("--from", from_, "first time (s, default the run's start)")->check(Within(0.0, 10000000.0));
  sequence_->add_option("--to", to_, "last time (s, default the run's end)")->check(Within(0.0, 10000000.0));
  sequence_->add_option("--step", step_, "time between frames (s, default 0.1)")->check(Within(0.0001, 1000000.0));
  sequence_->add_option("-o,--output,--out", out_, "folder for frame_00000.png, frame_00001.png, ...")->required();
  mode_ = app_->add_subcommand("mode", "frames of one cycle of a linear mode, exaggerated (a flange modes -o file)");
  mode_->add_option("file", file_, "modes HDF5 file (flange modes -o)")->required();
  mode_->add_option("--mode", mode_number_, "the mode's number at the speed, as flange modes lists it")
      ->required()
      ->check(CLI::Range(1, 100000));
  mode_->add_option("--speed", mode_speed_, "the speed (m/s) of a root locus's modes (default the first)")
      ->check(Within(1e-6, 1e4));
  mode_->add_option("--amplitude", amplitude_, "the largest coordinate's amplitude (m or rad), default 0.03")
      ->check(Within(1e-6, 10.0));
  mode_->add_option("--frames", frames_, "frames per cycle, default 24")->check(CLI::Range(1, 10000));
  mode_->add_option("--camera", camera_, "side, front, bird or follow (default side)")
      ->check(CLI::IsMember({"side", "front", "bird", "follow"}));
  mode_->add_option("--body", focus_, "body the camera looks at (default the car body)");
  mode_->add_option("--table", table_, "contact table for the profiles (default the one the file names)");
  mode_->add_option("--width", width_, "pixels, default 1920")->check(Within(16.0, 16384.0));
  mode_->add_option("--height", height_, "pixels, default 1080")->check(Within(16.0, 16384.0));
  mode_->add_option("--antialias", antialias_, "samples per pixel side, 1 .. 4 (default 1)")->check(CLI::Range(1, 4));
  mode_->add_option("-o,--output,--out", out_, "folder for frame_00000.png, ...")->required();
  mode_->add_flag("--json", json_, "print what was drawn as JSON");
  mode_->footer(
      "Example: flange modes scenario.toml --speed 40 -o modes.h5; flange render mode modes.h5 --mode 3 -o frames/");
}

int RenderCommand::Run() {
  if (mode_->parsed()) return RunMode();
  renders::RunScenes run(file_, table_);
  renders::SnapshotOptions o;
  o.width = width_;
  o.height = height_;
  o.camera = eye_.empty() ? renders::CameraFromName(camera_) : renders::Camera::kExplicit;
  if (!eye_.empty()) o.eye = {eye_[0], eye_[1], eye_[2]};
  if (!target_.empty()) {
    if (eye_.empty()) throw std::invalid_argument("--target needs --eye (an explicit camera)");
    o.target = {target_[0], target_[1], target_[2]};
  }
  o.overlay = !no_overlay_;
  o.focus = focus_;
  std::replace(o.focus.begin(), o.focus.end(), ' ', '_');  // the results' group names
  if (!o.focus.empty() && !run.HasBody(o.focus))
    throw InputError(file_, "/bodies", "no body '" + o.focus + "' (the names are the groups under /bodies)");
  o.exaggerate = exaggerate_;
  if (force_scale_ < 0.0) throw std::invalid_argument("--force-scale must be positive");
  if (forces_ || force_scale_ > 0.0) {
    o.force_scale = (force_scale_ > 0.0 ? force_scale_ : 1.0) / 1e5;
    run.ReadContacts();
  }
  renders::SnapshotRenderer renderer(width_, height_, antialias_);
  if (snapshot_->parsed()) {
    const renders::SnapshotScene scene = run.At(time_);
    renderer.Render(scene, o, out_);
    if (json_) PrintJson({{"file", file_}, {"time_s", scene.time}, {"camera", camera_}, {"output", out_}});
    else std::printf("%s: t = %.3f s, %s camera -> %s\n", file_.c_str(), scene.time, camera_.c_str(), out_.c_str());
    return kExitOk;
  }
  if (!(step_ > 0.0)) throw std::invalid_argument("--step must be positive");
  const double to = to_ < 0.0 ? run.last() : to_;
  const int frames = static_cast<int>(std::floor((to - from_) / step_ + 1e-9)) + 1;
  if (frames < 1) throw std::invalid_argument("--to must not be before --from");
  run.At(from_);  // both ends inside the run before anything is written
  run.At(from_ + (frames - 1) * step_);
  std::filesystem::create_directories(out_);
  for (int i = 0; i < frames; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    renderer.Render(run.At(from_ + i * step_), o, std::filesystem::path(out_) / name);
    if (i % 10 == 9 || i + 1 == frames) std::fprintf(stderr, "\rframe %d / %d", i + 1, frames);
  }
  std::fprintf(stderr, "\n");
  if (json_) PrintJson({{"file", file_}, {"frames", frames}, {"from_s", from_}, {"step_s", step_}, {"output", out_}});
  else std::printf("%s: %d frames from %.3f s every %.3f s -> %s\n", file_.c_str(), frames, from_, step_, out_.c_str());
  return kExitOk;
}

int RenderCommand::RunMode() {
  const renders::ModeScenes mode(file_, table_, mode_number_, mode_speed_ > 0.0 ? mode_speed_ : std::nan(""),
                                 amplitude_);
  renders::SnapshotOptions o;
  o.width = width_;
  o.height = height_;
  o.camera = renders::CameraFromName(camera_);
  o.focus = focus_;
  std::replace(o.focus.begin(), o.focus.end(), ' ', '_');
  if (!o.focus.empty() && !mode.HasBody(o.focus))
    throw InputError(file_, "attribute bodies", "no body '" + focus_ + "'");
  o.exaggerate = 0.0;
  renders::SnapshotRenderer renderer(width_, height_, antialias_);
  std::filesystem::create_directories(out_);
  for (int i = 0; i < frames_; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    renderer.Render(mode.At(2.0 * 3.14159265358979323846 * i / frames_), o, std::filesystem::path(out_) / name);
  }
  if (json_)
    PrintJson({{"file", file_},
               {"mode", mode_number_},
               {"description", mode.Describe()},
               {"frames", frames_},
               {"amplitude", amplitude_},
               {"output", out_}});
  else
    std::printf("%s: mode %d (%s), %d frames of one cycle, amplitude %g -> %s\n", file_.c_str(), mode_number_,
                mode.Describe().c_str(), frames_, amplitude_, out_.c_str());
  return kExitOk;
}

}  // namespace flange::cli
