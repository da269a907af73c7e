// Rail stiffness and damping programmed as expressions of the position (the
// TrackStiffness function of §1.4.2.4.1.1.1): per rail the vertical and
// lateral stiffness (N/m) and damping (N s/m) of the massless rail's
// support, each an expression (muparser syntax, as rail_motion.h's) of s,
// the wheel's arc length (m), with the constants pi and g. Where a channel
// gives 0 or less (or is not given), the run's constant applies, or the
// stiffness file's (Remark 2). Copies are independent (each compiles its
// own expressions); one object evaluates for one thread at a time.
// Evaluation never allocates.
#pragma once
#include <array>
#include <memory>
#include <string>

namespace flange::runtime {

class ProgrammedTrackStiffness {
 public:
  // stiffness: vertical left, right, lateral left, right; then the same dampings
  static constexpr std::size_t kChannels = 8;
  static constexpr std::array<const char*, kChannels> kNames = {"left_z",         "right_z",        "left_y",
                                                                "right_y",        "damping_left_z", "damping_right_z",
                                                                "damping_left_y", "damping_right_y"};

  // none; a copy compiles its own expressions (a move is a copy)
  ProgrammedTrackStiffness();
  ~ProgrammedTrackStiffness();
  ProgrammedTrackStiffness(const ProgrammedTrackStiffness& o);
  ProgrammedTrackStiffness& operator=(const ProgrammedTrackStiffness& o);

  // "" leaves a channel to the constants. Throws std::invalid_argument
  // naming the channel and what muparser expected, or an expression that is
  // not finite at s = 0.
  static ProgrammedTrackStiffness FromExpressions(const std::array<std::string, kChannels>& expressions);

  bool empty() const { return !parsers_; }
  // each channel's value at arc length s (m): N/m, N s/m; 0 where none is given
  void At(double s, std::array<double, kChannels>* out) const;

 private:
  struct Parsers;
  std::unique_ptr<Parsers> parsers_;
};

}  // namespace flange::runtime
