// What a run measures at each output step (§1.4.3.1, Tables 1.4-1.7), in
// physical terms: per contact, per wheel, per wheelset, per body, per
// sensor and for the vehicle, with the run summary's peaks, buffered until
// the results file takes them (Flush: results_layout.cc names and stores
// them). Internal to the runtime (results_file.h).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "element_recorder.h"
#include "flange/formats/h5file.h"
#include "flange/runtime/contact/contact_table.h"
#include "flange/runtime/contact/wheel_variables.h"
#include "flange/runtime/run/run_summary.h"
#include "flange/runtime/vehicle/vehicle.h"

namespace flange::runtime {

// One wheel: its forces, derailment criteria, wear and its two contacts.
class WheelRecorder {
 public:
  // static_load: the wheel's static vertical load (N), for the dynamic factor
  WheelRecorder(int side, double static_load, const DerailmentLimits& limits, const ContactSettings& settings)
      : side_(side), static_load_(static_load), limits_(limits), settings_(&settings) {}
  // dt and ds: time and distance since the previous record (wear work)
  void Record(const WheelsetContacts& c, double vref, double dt, double distance, RunSummary* sum);
  // appends what was recorded since the last flush and forgets it; base ends with '/'
  void Flush(h5::Writer& out, const std::string& base);
  // the last record's Nadal quotient, Q, Y and rail lateral force
  double nadal() const { return Last(kNadal); }
  double q() const { return Last(kQ); }
  double y() const { return Last(kY); }
  double rail_lateral() const { return Last(kRailLateral); }
  // the patch summaries (adhesion_area, traction_max: FASTSIM once more
  // per contact and record) computed only when `out` keeps one of this
  // wheel's under base (ends with '/'); otherwise they record 0
  void SummariseOnlyIfKept(const h5::Writer& out, const std::string& base);

  enum Channel {
    kQ,
    kY,
    kFx,
    kNadal,
    kSafety,
    kSafetyRefined,
    kMuY,
    kDynamicFactor,
    kRailLateral,
    kRailVertical,
    kWearPower,
    kWearWork,
    kSpecificWear,
    kLift,
    kLiftFactor,
    kSafetyCombined,
    kAdhesionUse,
    kChannelCount
  };
  enum ContactChannel {
    kActive,
    kNormal,
    kAngle,
    kXi,
    kEta,
    kSpin,
    kCreepage,
    kFx1,
    kFy1,
    kA,
    kB,
    kArea,
    kPressure,
    kTgamma,
    kWearIndex,
    kApproach,
    kFriction,
    kYRail,
    kZRail,
    kYWheel,
    kZWheel,
    kFatigue,
    kAdhesionArea,
    kTractionMax,
    kXContact,
    kContactChannelCount
  };

 private:
  int side_;
  double static_load_;
  DerailmentLimits limits_;
  const ContactSettings* settings_;
  double work_ = 0.0, last_power_ = 0.0;
  bool summaries_ = true;
  // the records since the last flush, one row each: the wheel's channels,
  // then the tread's and the flange's contact channels (a row per record
  // writes one stretch of memory; a vector per channel touched 67 cache
  // lines a record, which a train's hundreds of wheels pushed out of cache)
  static constexpr std::size_t kRow = kChannelCount + 2 * kContactChannelCount;
  std::vector<double> rows_;
  std::vector<double> column_;  // one channel's records, for the flush
  double Last(int channel) const { return rows_[rows_.size() - kRow + static_cast<std::size_t>(channel)]; }
  // channel c's records since the last flush into column_ (c: an index into a row)
  const std::vector<double>& Column(std::size_t c);
};

// A vehicle run: bodies, wheelsets with their wheels, vehicle variables.
class VehicleRecorder {
 public:
  // limits per wheelset (Wheelsets() order) and side [left, right]
  VehicleRecorder(const VehicleDynamics& v, const std::vector<std::array<DerailmentLimits, 2>>& limits);
  void Record(double t, const double* x, RunSummary* sum);
  // output steps recorded since the last flush
  std::size_t Pending() const { return time_.size(); }
  // every wheel's patch summaries only where `out` keeps them
  // (WheelRecorder::SummariseOnlyIfKept)
  void SummariseOnlyIfKept(const h5::Writer& out);
  // appends them to the file's series and forgets them (the first flush
  // also writes the groups' attributes)
  void Flush(h5::Writer& out);
  // the last recorded offset of wheelset k (Wheelsets() order) over its rail on side 0 left / 1 right (m)
  double OffsetOnRail(std::size_t k, int side) const {
    return wheelsets_[k].last_offset[static_cast<std::size_t>(side)];
  }

 private:
  struct WheelsetOut {
    WheelsetOut(std::array<WheelRecorder, 2> w, const std::array<DerailmentLimits, 2>& l)
        : wheel(std::move(w)), limits(l) {}
    std::array<WheelRecorder, 2> wheel;
    std::array<DerailmentLimits, 2> limits;  // [left, right]
    std::vector<double> s, curvature, cant, grade, vertical_curvature, yaw, weinstock, load_ratio, track_shift,
        gauge_widening, frame_force;
    std::array<std::vector<double>, 2> lateral, vertical, offset;               // irregularities, wheel over rail
    std::array<std::vector<double>, 2> lateral_slope, vertical_slope, leading;  // their d/ds; N_y per wheel
    std::array<std::vector<double>, 2> roller_torque, roller_spin;              // on a roller rig
    std::array<double, 2> last_offset{0.0, 0.0};
    // inertial rail: per side, per RailDof its displacement, rate and support force
    std::array<std::array<std::array<std::vector<double>, 3>, kRailDofs>, 2> rail_body;
  };
  // one rail body's series under base (ends with '/'), then forgets them
  // wheelset k's wheel `side`'s series: its recorder's and the irregularities, leading force, roller torque, rail body
  void FlushWheel(h5::Writer& out, std::size_t k, std::size_t side, WheelsetOut& o) const;
  void FlushRailBody(h5::Writer& out, const std::string& base,
                     std::array<std::array<std::vector<double>, 3>, kRailDofs>& body) const;
  const VehicleDynamics& v_;
  std::vector<int> ws_;
  std::vector<double> time_, distance_, speed_, control_, resistance_, xdot_;
  std::vector<double> expanded_;  // the state with the jointed bodies' coordinates (VehicleDynamics::Expand)
  std::vector<double> braking_, effort_, throttle_;  // brakes and traction, when the run has them
  std::size_t records_ = 0;                          // output times recorded so far
  std::vector<WheelsetContacts> contacts_;
  std::vector<std::array<std::vector<double>, 3>> external_;  // per external force, body axes
  // per record, per body its 6 displacements, 6 rates and 6 accelerations
  // (a row per record, as WheelRecorder's)
  static constexpr std::size_t kBodyChannels = 18;
  std::vector<double> body_rows_, column_;
  std::vector<std::array<std::vector<double>, 9>> sensor_;  // displacement, acceleration, accelerometer (x y z each)
  std::vector<WheelsetOut> wheelsets_;
  ElementRecorder elements_;
  double last_t_ = 0.0;
  bool described_ = false;
};

}  // namespace flange::runtime
