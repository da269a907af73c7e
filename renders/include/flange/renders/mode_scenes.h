// The scenes of a linear mode for snapshots (snapshot.h): one mode of a
// flange modes file, its shape exaggerated, at any phase of its cycle on
// ideal tangent track. Each body's displacement is
// amplitude * Re(shape e^(i phase)), the shape scaled so that its largest
// share has amplitude 1 (m or rad).
#pragma once
#include <memory>
#include <string>

#include "flange/renders/snapshot.h"

namespace flange::renders {

class ModeScenes {
 public:
  // mode: 1-based among the file's modes at `speed` (m/s; NaN: the only or
  // first speed), as flange modes numbers them; table: the contact table
  // for the profiles (empty: the one the file names). Throws InputError.
  ModeScenes(const std::string& modes, const std::string& table, int mode, double speed, double amplitude);
  ~ModeScenes();
  ModeScenes(const ModeScenes&) = delete;
  ModeScenes& operator=(const ModeScenes&) = delete;
  bool HasBody(const std::string& name) const;  // spaces as '_'
  std::string Describe() const;                 // "2.31 Hz, 4.5 %: car body lower sway"
  SnapshotScene At(double phase) const;         // phase in rad

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flange::renders
