// A run as a scenario file describes it (scenario_file.h reads it; the
// keys are listed once, in docs/commands/run.md): which vehicle, on which
// contact table, track and irregularities, in which speed mode, for how
// long, with which solver. Typed: every choice is an enum, every path
// resolved against the scenario's folder, every number checked on read.
//
// The run pipeline (run_scenario.h) takes it through run_setup.h (model,
// track, initial state, solver), simulation_loop.h (steps and stop
// criteria) and results_file.h (the results file).
#pragma once
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "flange/runtime/contact/contact_table.h"
#include "flange/runtime/contact/wheel_rail_contact.h"
#include "flange/runtime/integrator/integrator.h"
#include "flange/runtime/track/rack_sections.h"
#include "flange/runtime/track/rail_motion.h"
#include "flange/runtime/track/track_geometry.h"
#include "flange/runtime/track/track_stiffness.h"
#include "flange/runtime/vehicle/speed_profile.h"
#include "flange/runtime/vehicle/state_layout.h"

namespace flange::runtime {

// vehicle.type
enum class VehicleKind {
  kWheelset,            // one free wheelset carrying an axle load (a one-body vehicle)
  kManchesterVehicle1,  // the built-in Manchester Vehicle 1 (vehicle.h)
  kFile,                // a vehicle file (vehicle_file.h)
  kTrain,               // several vehicles coupled ([[train]], [[coupling]]; train_model.h)
};
const char* VehicleKindName(VehicleKind k);  // "wheelset", "manchester-vehicle1", "file", "train"

// run.speed_mode (§1.4.2)
enum class SpeedMode {
  kNeutral,     // the vehicle coasts
  kController,  // a speed controller holds the reference speed
  kProfile,     // the controller follows a speed profile over time or distance
  kRest,        // v = 0 (§1.4.2.2.4)
};

// vehicle.type = "wheelset": the wheelset (Manchester Vehicle 1's by default)
struct WheelsetInput {
  double mass = 1813.0;                            // kg
  double ixx = 1120.0, iyy = 112.0, izz = 1120.0;  // kg m^2
  double axle_load = 0.0;                          // N, carried at the centre
};

// [[coupler]]: an in-train force history on a body point (§1.4.2.6)
struct CouplerInput {
  std::string name, body;
  Eigen::Vector3d point{0, 0, 0};  // vehicle frame (m)
  bool of_distance = false;        // abscissae are distance (m), else time (s)
  double sign = 1.0;
  std::array<std::array<std::vector<double>, 2>, 3> history;  // per component: abscissae, forces (N)
};

// [[train]]: a vehicle of a train, in order from the front (§1.4.2.2.5)
struct TrainVehicleInput {
  std::string name;                               // its bodies are "<name>.<body>"
  VehicleKind kind = VehicleKind::kFile;          // kFile or kManchesterVehicle1
  std::filesystem::path file;                     // kFile
  std::map<std::string, std::string> parameters;  // overrides of its file's parameters
  double spacing = 0;                             // m, its origin behind the previous vehicle's (the first: 0)
  std::filesystem::path table;                    // its wheelsets' contact table (empty: contact.table)
  std::optional<double> speed;                    // m/s at the start (none: run.speed)
};

// [[coupling]]: buffers and draw gear between two neighbouring vehicles
// of the train (coupling.h)
struct CouplingInput {
  std::string name, front, rear;  // the vehicles by name
  std::string front_body = "car body", rear_body = "car body";
  Eigen::Vector3d front_point{0, 0, 0}, rear_point{0, 0, 0};  // pivots, each in its vehicle's frame (m)
  std::vector<std::vector<double>> buffer, draw;              // rows of (stroke m, force N) from (0, 0)
  double slack = 0, preload = 0;                              // m; N (a tightened screw coupling)
  double friction = 0, friction_velocity = 0.01;              // 1; m/s
};

// [brakes] (§1.1.7.3): the total braking force, constant or against time,
// shared by the braked wheelsets (brakes.h)
struct BrakesInput {
  bool present = false;
  std::string type = "disc";
  double force = 0.0;                             // N, when no history is given
  std::array<std::vector<double>, 2> history;     // braking_force_file: times (s), forces (N)
  double block_friction = 0.3, rest_rate = 0.05;  // k_friction_brake_block; rad/s
  std::vector<std::string> wheelsets, frames;     // by name; empty: every wheelset, each its own frame
};

// [traction] (§1.1.7.1): the tractive effort characteristics by throttle
// position and the throttle schedule (traction.h)
struct TractionInput {
  bool present = false;
  std::vector<std::vector<double>> columns;     // speed (m/s), then one effort column (N) per position
  std::vector<double> throttle_times{0.0};      // s
  std::vector<int> throttle_positions;          // from each time on
  double speed_scale = 1.0, force_scale = 1.0;  // the manual's X and Y scale factors
  double direction = 1.0;
  bool of_wheel_speed = true;
  std::vector<std::string> wheelsets, frames;  // by name; empty: every wheelset, each its own frame
  // control = "pi" (§1.5.2): gains K (N m per m/s), K_I (N m per m) and M0
  // (N m; NaN: the grade's balance at the start) instead of characteristics
  bool pi_control = false;
  double gain = 0, integral_gain = 0, start_torque = NAN;
};

// [[wheel_form]]: out-of-roundness of a wheel (§1.4.2.7)
enum class WheelFormKind { kRound, kFlat, kRoundedFlat, kEllipse, kHarmonic, kPoints };
enum class WheelSideChoice { kLeft, kRight, kBoth };
struct WheelFormInput {
  int line = 0;      // in the scenario file, for messages
  int wheelset = 1;  // counted from the front, from 1
  WheelSideChoice side = WheelSideChoice::kBoth;
  WheelFormKind type = WheelFormKind::kRound;
  double depth = 0, length = 0, da = 0, db = 0, amplitude = 0, phase = 0, radius_difference = 0;  // m, rad
  int humps = 1;
  std::vector<double> phi, dr;  // points: rad, m
};

// A coordinate of a body named in [initial]: held (initial.fixed) or set
// at the start, its displacement (m, rad) or its rate (m/s, rad/s)
// (or, as "JOINT.coordinate", a joint's coordinate: rad or m, rad/s or m/s)
struct InitialValue {
  std::string body;  // or the joint's name
  Coordinate coordinate = Coordinate::kX;
  bool joint = false;
  bool rate = false;
  double value = 0;
};

struct Scenario {
  std::filesystem::path file;
  std::string text;  // the scenario as read (stored with the results)
  // legal values that are most likely a unit mistake, one line each with the
  // place and the likely intent ("run.speed = 160 m/s is 576 km/h; ..."),
  // for the command to print
  std::vector<std::string> warnings;
  // [vehicle]
  VehicleKind vehicle = VehicleKind::kWheelset;
  std::filesystem::path vehicle_file;                     // kFile
  std::map<std::string, std::string> vehicle_parameters;  // kFile: overrides of its parameters
  WheelsetInput wheelset;                                 // kWheelset
  std::string wheel_profile, rail_profile;                // instead of those the vehicle names (empty: its own)
  std::vector<TrainVehicleInput> train;                   // kTrain, from the front
  std::vector<CouplingInput> couplings;                   // kTrain
  // [contact]
  std::filesystem::path table;
  // the wheelsets' own tables from the front (empty entries and wheelsets
  // past the list: `table`)
  std::vector<std::filesystem::path> wheelset_tables;
  ContactSettings contact;
  double jump_limit = kBlendAcrossJumps;      // m, table lookup (contact_table.h)
  std::filesystem::path rail_stiffness_file;  // empty: the contact's constants
  std::filesystem::path friction_file;        // empty: the friction law's f_r, f_s
  bool friction_of_time = false;              // the friction file's first column is t (s), else s (m)
  // [track]
  std::filesystem::path track_file;   // empty: tangent or the inline curve
  bool track_friction = false;        // the track file's friction replaces the law's
  std::filesystem::path rail_tables;  // rail profiles along the track (rail_tables.h); empty: none
  bool inline_curve = false;
  SimpleCurve curve;
  bool inline_grade = false;  // grade_ppt, grade_lead_in, grade_transition, grade_length
  SimpleGrade grade;
  double track_start = 0.0;  // m
  // track.rig = "rollers": a roller rig (§1.1.8), the rollers from the
  // contact table (flange contact-table --roller-radius)
  bool roller_rig = false;
  double roller_inertia = 0.0;  // track.roller_inertia, kg m^2 per roller; 0: held at speed
  // track.rack = [[from, to], ...] (m) and track.rack_entry (m): where a cog
  // railway's rack lies; none: the whole length
  RackSections rack;
  // [irregularities]
  std::filesystem::path irregularity_file;  // empty: none
  double irregularity_scale = 1.0;
  // the start ramp applied at run time from the file's first sample
  // (§1.2.1.5): zero over ramp_zero m, then linear to full over ramp_length
  bool irregularity_ramp = false;
  double irregularity_ramp_zero = 10.0, irregularity_ramp_length = 20.0;  // m
  // [initial]: held coordinates and initial values, by body name (resolved
  // against the vehicle when the run is set up)
  std::vector<InitialValue> fixed;           // value unused
  std::vector<InitialValue> initial_values;  // replace the rest state's
  // [rail_motion]: rails moved by expressions or a point file, added to the
  // irregularities (programmed irregularities, a shaker rig)
  RailMotion rail_motion;
  // [track_stiffness]: the rails' stiffness and damping as expressions of s
  // (the TrackStiffness function), over the constants and the stiffness file
  ProgrammedTrackStiffness track_stiffness;
  // [run]
  double speed = 10.0;           // m/s, reference (0 at rest, the profile's first value)
  double duration = 10.0;        // s; the last output is at exactly this time
  double output_step = 0.005;    // s
  double initial_lateral = 0.0;  // m, front wheelset
  SpeedMode speed_mode = SpeedMode::kNeutral;
  std::optional<SpeedProfile> profile;  // kProfile
  double controller_gain = -1.0;        // N s/m; < 0: twice the vehicle's mass per second
  // N/m: the controller's spring on the body's displacement (a roller
  // rig's tie); < 0: 0 on track, on a rig ten times the weight over R + r0
  double controller_stiffness = -1.0;
  std::string controller_body;                      // the body the controller drives; empty: the first
  std::optional<Eigen::Vector3d> controller_point;  // vehicle frame (m); none: that body's CG
  bool block_wheelsets = false;                     // hold the wheelsets' x and spin
  double settle_energy = 0.0;                       // J; 0: run the full duration
  double settle_time = 0.2;                         // s below settle_energy before finishing
  std::filesystem::path save_state, initial_state;  // empty: none
  std::vector<CouplerInput> couplers;
  BrakesInput brakes;
  TractionInput traction;
  std::vector<WheelFormInput> wheel_forms;
  // [output]: what the results file records and how (h5file.h SeriesOptions)
  std::vector<std::string> output_variables;  // patterns of the series kept; empty: all
  std::vector<std::string> output_exclude;    // patterns of the series left out
  // storage: "float64", "float32", or "auto": float32 when the digits kept
  // fit its 23-bit mantissa (time and distances stay float64)
  std::string output_precision = "auto";
  int output_deflate = 4;  // zlib level with shuffle, 0: uncompressed
  // significant decimal digits kept (0: all); -1: what the solver's rtol
  // resolves (rounding at most rtol / 10)
  int output_digits = -1;
  // a folder for the in-train forces as the [[coupler]] files a run of
  // one of the train's vehicles reads (§1.4.2.6); empty: none
  std::filesystem::path in_train_forces;
  // [solver]
  IntegratorOptions solver;
  // the Newton matrix in one block per vehicle of a train (solver.jacobian
  // = "per-vehicle", the default of a train on one solver): the couplings
  // are left to the Newton iteration, so the cost grows with the number of
  // vehicles
  bool vehicle_blocks = false;
  // a train's vehicles each on its own integrator, at its own steps
  // (solver.partition = "vehicles"; partitioned_integrator.h)
  bool partition_vehicles = false;
  double atol_rate = 1e-9;  // absolute tolerance on velocities (default atol)
  // the inertial rail's bodies' absolute tolerances (m or rad, and per s;
  // default the smaller of atol and kRailAtol, of atol_rate and kRailAtolRate)
  static constexpr double kRailAtol = 1e-8, kRailAtolRate = 1e-5;
  double atol_rail = kRailAtol, atol_rail_rate = kRailAtolRate;

  bool speed_controlled() const { return speed_mode == SpeedMode::kController || speed_mode == SpeedMode::kProfile; }
  bool rest() const { return speed_mode == SpeedMode::kRest; }
  // every file the run reads (for the output-clobbering check)
  std::vector<std::filesystem::path> Inputs() const;
};

}  // namespace flange::runtime
