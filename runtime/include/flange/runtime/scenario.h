// Scenario files for flange-run (TOML) and the run they describe.
//
// A run of one vehicle, or of one wheelset (the Manchester Vehicle 1
// wheelset by default, carrying an axle load, tangent track only), at a
// reference speed on massless rails, with the contact from a prebuilt table:
//
//   [vehicle]  type = "wheelset": mass, ixx, iyy, izz (kg, kg m^2), axle_load (N);
//              type = "manchester-vehicle1": the built-in Manchester Vehicle 1
//              (vehicle.h); type = "file": file = "vehicle.toml" (vehicle_file.h),
//              every other key overrides a parameter of that file;
//              for vehicles initial_lateral applies to the front wheelset
//   [contact]  table = "file.h5"; creep_model = "kalker" | "fastsim" | "polach" | "mueller"
//              | "minov"; mueller_m (Mueller's exponent, 3);
//              friction (running surface), friction_side, friction_angle_from_deg,
//              friction_angle_to_deg, friction_preset (Table 1.3, e.g. "typical-dry");
//              rail_vertical_stiffness (N/m); rail_vertical_damping (N s/m);
//              rail_lateral_stiffness (N/m; massless rail per wheel, Figure 1.174);
//              rail_stiffness_file, friction_file (vehicles; five columns:
//              s (m) or t (s) as friction_axis = "distance" | "time" says,
//              running left, running right, side left, side right);
//              rail_outer_passes (creep-force updates of the rail deflection, 4);
//              jacobian_outer_passes (the same in the vehicle's Jacobians, 1);
//              fastsim_strips; fastsim_elements; creep_speed_min (m/s);
//              jump_limit (m, the contact jump limit of the table lookup; default blends across jumps)
//   [track]    file = "track.h5" (flange track; friction = true takes the
//              friction it carries along the track), or an inline curve: radius (m),
//              cant (m), transition (m), curve_length (m), lead_in (m), lead_out (m),
//              direction = "left" | "right", rail_distance (m); start (m, the
//              vehicle frame's arc length at t = 0). Tangent when absent.
//   [irregularities] file = "irregularities.h5" (flange irregularities); scale
//   [run]      speed (m/s) or speed_kmh; duration (s, the longest a rest run may take);
//              output_step (s); initial_lateral (m);
//              speed_mode = "neutral" | "controller" | "profile" | "rest" (v = 0, §1.4.2.2.4);
//              speed_profile = "profile.txt" (two columns: time s or distance m, speed),
//              speed_profile_axis = "time" | "distance", speed_profile_units = "m/s" | "km/h";
//              controller_gain (N s/m, default twice the vehicle's mass per second);
//              controller_body (name, default the first body); controller_point
//              ([x, y, z] m in the vehicle frame, default that body's CG);
//              block_wheelsets (wheelsets' x and spin held, default in rest mode);
//              settle_energy (J; finish once the kinetic energy stays below it for
//              settle_time s; default 1e-3 in rest mode, else 0: off); settle_time (0.2);
//              save_state = "state.h5" (the final state); initial_state = "state.h5"
//              (start from a saved state of the same vehicle)
//   [[coupler]] in-train force (§1.4.2.6): name ("front coupler"), body ("car body"),
//              point = [x, y, z] (vehicle frame), axis = "time" | "distance",
//              fx, fy, fz = two-column files (s or m, N; body axes; linear, held
//              beyond the ends), change_sign
//   [[wheel_form]] out-of-roundness (§1.4.2.7): wheelset (from 1), side = "left" |
//              "right" | "both", type = "round" | "flat" (depth_mm) | "rounded_flat"
//              (depth_mm, length_mm) | "ellipse" (da_mm, db_mm) | "harmonic"
//              (amplitude_mm, humps) | "points" (file: degrees, mm); phase_deg;
//              radius_difference_mm (§1.4.2.7.2)
//   [solver]   method = "bdf" | "adams" | "explicit"; rtol; atol (displacements,
//              m and rad); atol_rate (velocities, m/s and rad/s; default atol);
//              max_step (s); max_order; jacobian_every (steps, 20);
//              jacobian = "dense" | "banded" | "block-diagonal" (the Newton
//              matrix, integrator.h)
// Paths are relative to the scenario file. Unknown keys are errors.
#pragma once
#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flange/runtime/integrator.h"
#include "flange/runtime/speed_profile.h"
#include "flange/runtime/track_geometry.h"
#include "flange/runtime/wheelset_dynamics.h"

namespace flange::runtime {

struct CouplerInput {
  std::string name, body;
  Eigen::Vector3d point{0, 0, 0};
  bool of_distance = false;
  double sign = 1.0;
  std::array<std::array<std::vector<double>, 2>, 3> history;  // per component: abscissae, forces
};

struct WheelFormInput {
  int line = 0;
  int wheelset = 1;                   // counted from the front, from 1
  std::string side = "both", type = "round";
  double depth = 0, length = 0, da = 0, db = 0, amplitude = 0, phase = 0, radius_difference = 0;  // m, rad
  int humps = 1;
  std::vector<double> phi, dr;        // points: rad, m
};

struct Scenario {
  std::filesystem::path file;
  std::string text;                 // the scenario as read (stored with the results)
  std::filesystem::path table;
  std::string vehicle = "wheelset";  // or "manchester-vehicle1", "file"
  std::filesystem::path vehicle_file;                      // type "file"
  std::map<std::string, std::string> vehicle_parameters;  // overrides for the file
  WheelsetParameters wheelset;       // the wheelset; its contact settings serve every vehicle
  double duration = 10.0;           // s
  double output_step = 0.005;       // s
  double initial_lateral = 0.0;     // m
  double jump_limit = kBlendAcrossJumps;  // m, table lookup (contact_table.h)
  IntegratorOptions solver;
  double atol_rate = 1e-9;                   // absolute tolerance on velocities (solver.atol_rate, default atol)
  std::filesystem::path track_file;          // empty: tangent or the inline curve
  bool track_friction = false;               // the track file's friction along the track replaces the law's
  bool inline_curve = false;
  SimpleCurve curve;
  double track_start = 0.0;                  // m
  std::filesystem::path irregularity_file;   // empty: none
  std::string wheel_profile, rail_profile;   // vehicles: instead of those the vehicle names (empty: its own)
  std::filesystem::path rail_stiffness_file; // empty: the contact's constants (vehicles)
  std::filesystem::path friction_file;       // empty: the friction law's f_r, f_s (vehicles)
  bool friction_of_time = false;             // the friction file's first column is t (s), else s (m)
  double irregularity_scale = 1.0;
  bool speed_controller = false;
  double controller_gain = -1.0;             // N s/m; < 0: twice the vehicle's mass per second
  std::string controller_body;               // the body the controller drives; empty: the first
  std::optional<Eigen::Vector3d> controller_point;  // vehicle frame (m); none: that body's CG
  std::optional<SpeedProfile> profile;       // speed_mode = "profile"
  bool rest = false;                         // speed_mode = "rest": v = 0
  bool block_wheelsets = false;              // hold the wheelsets' x and spin
  double settle_energy = 0.0;                // J; 0: run the full duration
  double settle_time = 0.2;                  // s below settle_energy before finishing
  std::filesystem::path save_state, initial_state;  // empty: none
  std::vector<CouplerInput> couplers;
  std::vector<WheelFormInput> wheel_forms;
};

// Throws InputError naming the file, the line and the key.
Scenario ReadScenario(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

struct RunSummary {
  std::string status;          // "completed", "settled ..." or why it stopped
  bool ok = false;             // completed or settled
  double simulated = 0;        // s
  double wall = 0;             // s
  IntegratorStats stats;
  double max_lateral = 0;      // m
  double max_q = 0, max_y = 0, max_l_over_v = 0;  // wheel forces (N) and Nadal ratio
};

// Two summary lines (status, real-time factor, solver counts, peak values).
std::string FormatRunSummary(const std::string& scenario, const RunSummary& r, const std::string& results);

// Where a run is, for progress reports: simulated time and duration (s), the
// frame's distance travelled (m) and speed (m/s), the wall time so far (s);
// last: the run has ended (completed or stopped), the final report.
struct RunProgress {
  double t = 0, duration = 0, distance = 0, speed = 0, wall = 0;
  bool last = false;
};
using ProgressFunction = std::function<void(const RunProgress&)>;
// "t 5.20 / 20.00 s, s 260.0 m, v 50.00 m/s, 9.8x real time"
std::string FormatRunProgress(const RunProgress& p);
// The command lines' report: that line on stderr, rewritten in place about
// twice a second, when stderr is a terminal (nothing otherwise), ended by a
// newline at the end of the run.
ProgressFunction TerminalProgress();

// Runs the scenario and writes the results file (results format, see
// docs/formats.md), also when the run stops early; progress, when given,
// sees every output step and then once more the end (last).
RunSummary RunScenario(const Scenario& s, const std::filesystem::path& results, const ProgressFunction& progress = {});

}  // namespace flange::runtime
