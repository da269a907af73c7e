// Linear modes of a vehicle at one or more speeds (flange modes -o): HDF5
// "modes" version 1, SI:
//   /speed                        [s]  the speeds (m/s)
//   /eigenvalues/real, /imag      [s x n] every eigenvalue of the linear
//                                 model's n states at each speed (1/s)
//   /modes/speed                  [M]  each mode's speed (m/s): one mode per
//                                 complex pair (Im > 0) or real eigenvalue
//   /modes/real, /modes/imag      [M]  its eigenvalue (1/s)
//   /modes/damped_frequency       [M]  |Im| / 2 pi (Hz)
//   /modes/natural_frequency      [M]  |lambda| / 2 pi (Hz)
//   /modes/damping_ratio          [M]  -Re / |lambda| (1)
//   /modes/rigid                  [M]  1 for a rigid-body (cyclic) mode
//   /modes/shape_real, shape_imag [M x bodies x 6] the shape over each body's
//                                 dx, dy, dz (m), roll, pitch, yaw (rad),
//                                 the largest share's amplitude 1
//   /modes/share                  [M x bodies x 6] kinetic-energy shares (1)
//   /modes/description            [M]  the mode in words (strings)
//   /bodies/position, /bodies/size [bodies x 3] each body's nominal centre
//                                 (vehicle frame) and box (m, 0: a default),
//   /bodies/wheelset              [bodies] 1 for a wheelset (for renders)
// Root attributes: vehicle, scenario (its text), hold, bodies (one per
// line), contact_table (its path), and where found critical_speed_m_s,
// critical_low_m_s, critical_high_m_s, critical_mode.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace flange {

inline constexpr const char* kModesKind = "modes";
inline constexpr int kModesVersion = 1;

struct ModesData {
  std::string vehicle, scenario, hold, contact_table;
  std::vector<std::string> bodies;
  std::vector<double> body_position, body_size, body_wheelset;  // [bodies x 3], [bodies x 3], [bodies]
  std::vector<double> speeds;                                   // [s]
  std::size_t states = 0;                                       // n
  std::vector<double> eigen_real, eigen_imag;                   // [s x n]
  std::vector<double> mode_speed, real, imag, damped_hz, natural_hz, damping, rigid;  // [M]
  std::vector<double> shape_real, shape_imag, share;                                  // [M x bodies x 6]
  std::vector<std::string> descriptions;                                              // [M]
  bool critical_found = false;
  double critical = 0, critical_low = 0, critical_high = 0;  // m/s
  std::string critical_mode;
  std::size_t modes() const { return mode_speed.size(); }
};

void WriteModesFile(const std::filesystem::path& path, const ModesData& d);
// Throws InputError naming the dataset or attribute on a missing one, a
// wrong shape or a non-finite value.
ModesData ReadModesFile(const std::filesystem::path& path);

}  // namespace flange
