// State files (HDF5 kind "state", version 1): a vehicle's state saved at the
// end of a run, typically the v = 0 equilibrium, so that later runs start
// from it without settling again (§1.4.2.2.4).
//
//   /state  [12 x bodies]: per body x, y, z, roll, pitch, yaw (m, rad) and
//           their rates (m/s, rad/s), relative to the moving track frames
//   attributes: vehicle (the model's name), bodies, time (s), scenario
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace flange::runtime {

struct SavedState {
  std::string vehicle;    // the model's name
  double time = 0;        // s, when it was saved
  std::vector<double> x;  // 12 per body, then the internal states (series dampers)
  int bodies = 0;         // how many bodies x holds
};

// Writes beside and renames (atomic); scenario is stored with it.
void WriteStateFile(const std::filesystem::path& file, const SavedState& s, const std::string& scenario);
// Throws InputError naming the file and what is wrong.
SavedState ReadStateFile(const std::filesystem::path& file);

}  // namespace flange::runtime
