// Irregularity files.
//
// HDF5 "irregularities" version 1, one dataset per channel, all [n], SI:
//   /s /vertical_left /vertical_right /lateral_left /lateral_right
//   /spectrum/{omega,psd_sum,psd_difference}   optional: a tabulated user spectrum
// Root attributes record how the file was made (string or number), e.g.
// spectrum, spectrum_formula, method, seed, harmonics, lmin_m, lmax_m,
// step_m, length_m, fra_k, scale_vertical, scale_lateral, ramp_zero_m,
// ramp_length_m, deterministic, source.
//
// Legacy .way (§1.4.1.2.1): float32 little-endian values in metres with a
// 0.1 m step, one rail and direction per file. Two-column text: distance in
// m and irregularity in mm per line (§1.4.1.2.1.4).
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace flange {

inline constexpr const char* kIrregularityKind = "irregularities";
inline constexpr int kIrregularityVersion = 1;
inline constexpr double kWayStep = 0.1;  // m
// The largest irregularity a file may hold (m): ten times the worst of a
// track due for closure; beyond it a value is a typing or unit error
// (1e300, metres written as millimetres)
inline constexpr double kMaxIrregularity = 0.1;

struct IrregularityFileData {
  std::vector<double> s, vertical_left, vertical_right, lateral_left, lateral_right;  // m
  std::vector<double> spectrum_omega, spectrum_psd_sum, spectrum_psd_difference;      // optional
  std::map<std::string, std::string> text;                                            // string attributes
  std::map<std::string, double> numbers;                                              // number attributes
};

// The start ramp of §1.2.1.5 (ramp_zero_m, ramp_length_m): the factor on
// the irregularities at `distance` m past their start, 0 up to `zero` m,
// then rising linearly to 1 over `length` m (m >= 0).
double StartRampWeight(double distance, double zero, double length);

void WriteIrregularityFile(const std::filesystem::path& path, const IrregularityFileData& d);
// Throws InputError naming the dataset on missing channels, different
// lengths, non-finite values or a non-uniform s.
IrregularityFileData ReadIrregularityFile(const std::filesystem::path& path);

// .way: values in m at 0.1 m. Throws InputError unless the size is a
// multiple of 4 and every value is finite and within kMaxIrregularity.
std::vector<double> ReadWayFile(const std::filesystem::path& path);
void WriteWayFile(const std::filesystem::path& path, const std::vector<double>& values_m);

// Two-column text (m, mm): returns distance (m) and value (m). Distances
// must increase. Throws InputError naming the line.
void ReadTwoColumnText(const std::filesystem::path& path, std::vector<double>* s_m, std::vector<double>* v_m);
void WriteTwoColumnText(const std::filesystem::path& path, const std::vector<double>& s_m,
                        const std::vector<double>& v_m);

}  // namespace flange
