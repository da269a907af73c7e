#include "flange/formats/irregularity_file.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/formats/finite_values.h"
#include "flange/formats/h5file.h"
#include "flange/formats/text_fields.h"

namespace flange {
namespace {

struct Channel {
  const char* path;
  const char* description;
  std::vector<double> IrregularityFileData::*member;
};

const Channel kChannels[] = {
    {"/s", "distance along the track", &IrregularityFileData::s},
    {"/vertical_left", "vertical irregularity of the left rail, up", &IrregularityFileData::vertical_left},
    {"/vertical_right", "vertical irregularity of the right rail, up", &IrregularityFileData::vertical_right},
    {"/lateral_left", "lateral irregularity of the left rail, to the left", &IrregularityFileData::lateral_left},
    {"/lateral_right", "lateral irregularity of the right rail, to the left", &IrregularityFileData::lateral_right},
};

}  // namespace

double StartRampWeight(double distance, double zero, double length) {
  if (distance <= zero) return 0.0;
  if (length > 0.0 && distance < zero + length) return (distance - zero) / length;
  return 1.0;
}

void WriteIrregularityFile(const std::filesystem::path& path, const IrregularityFileData& d) {
  // what the reader refuses the writer does not write: irregularities
  // beyond kMaxIrregularity (a spectrum far too strong, or a unit error)
  for (const Channel& c : kChannels) {
    if (c.member == &IrregularityFileData::s) continue;
    const std::vector<double>& v = d.*c.member;
    RequireFinite(v.data(), v.size(), path.string(), "dataset " + std::string(c.path), false, kMaxIrregularity);
  }
  h5::Writer w(path, kIrregularityKind, kIrregularityVersion);
  for (const Channel& c : kChannels) w.WriteDataset(c.path, d.*c.member, "m", c.description);
  if (!d.spectrum_omega.empty()) {
    w.WriteDataset("/spectrum/omega", d.spectrum_omega, "rad/m", "frequencies of the tabulated spectrum");
    w.WriteDataset("/spectrum/psd_sum", d.spectrum_psd_sum, "m^2/(rad/m)", "one-sided PSD of the half-sums");
    if (!d.spectrum_psd_difference.empty())
      w.WriteDataset("/spectrum/psd_difference", d.spectrum_psd_difference, "m^2/(rad/m)",
                     "one-sided PSD of the half-differences");
  }
  for (const auto& [k, v] : d.text) w.SetAttribute("/", k, v);
  for (const auto& [k, v] : d.numbers) w.SetAttribute("/", k, v);
  w.Commit();
}

IrregularityFileData ReadIrregularityFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  h5::Reader r(path, kIrregularityKind, kIrregularityVersion);
  IrregularityFileData d;
  for (const Channel& c : kChannels) {
    // every channel as long as /s
    d.*c.member = r.ReadVector(c.path, 0, c.member == &IrregularityFileData::s ? h5::Reader::kAnySize : d.s.size());
  }
  if (d.s.size() < 2) throw InputError(file, "dataset /s", "expected at least 2 samples");
  for (const Channel& c : kChannels) {
    if (c.member == &IrregularityFileData::s) continue;
    for (std::size_t i = 0; i < d.s.size(); ++i)
      if (!(std::abs((d.*c.member)[i]) <= kMaxIrregularity))
        throw InputError(file, "dataset " + std::string(c.path),
                         "entry " + std::to_string(i + 1) + ": " + FormatNumber((d.*c.member)[i]) +
                             " m is beyond the largest irregularity, " + FormatNumber(kMaxIrregularity) + " m");
  }
  const double step = d.s[1] - d.s[0];
  for (std::size_t i = 1; i < d.s.size(); ++i)
    if (!(std::abs(d.s[i] - d.s[i - 1] - step) <= 1e-6 * std::max(1.0, step) && step > 0.0))
      throw InputError(file, "dataset /s", "expected a uniform increasing step (entry " + std::to_string(i + 1) + ")");
  if (r.HasObject("/spectrum/omega")) {
    d.spectrum_omega = r.ReadVector("/spectrum/omega", 1);
    d.spectrum_psd_sum = r.ReadVector("/spectrum/psd_sum", 1, d.spectrum_omega.size());
    if (r.HasObject("/spectrum/psd_difference"))
      d.spectrum_psd_difference = r.ReadVector("/spectrum/psd_difference", 1, d.spectrum_omega.size());
  }
  for (const char* k :
       {"spectrum", "class", "spectrum_formula", "difference", "method", "source", "deterministic", "created_by"})
    if (r.HasAttribute("/", k)) d.text[k] = r.ReadStringAttribute("/", k);
  for (const char* k : {"seed", "harmonics", "lmin_m", "lmax_m", "step_m", "length_m", "fra_k", "scale_vertical",
                        "scale_lateral", "ramp_zero_m", "ramp_length_m", "circular"})
    if (r.HasAttribute("/", k)) d.numbers[k] = r.ReadNumberAttribute("/", k);
  return d;
}

std::vector<double> ReadWayFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string bytes = ReadTextFile(path);
  if (bytes.size() % 4 != 0)
    throw InputError(
        file, "", "size " + std::to_string(bytes.size()) + " bytes is not a multiple of 4 (expected float32 values)");
  if (bytes.empty()) throw InputError(file, "", "empty .way file");
  std::vector<double> v(bytes.size() / 4);
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::uint32_t u;
    std::memcpy(&u, bytes.data() + 4 * i, 4);
    if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
    float f;
    std::memcpy(&f, &u, 4);
    if (!std::isfinite(f)) throw InputError(file, "value " + std::to_string(i + 1), "non-finite value");
    if (!(std::abs(f) <= kMaxIrregularity))
      throw InputError(
          file, "value " + std::to_string(i + 1),
          FormatNumber(f) + " m is beyond the largest irregularity, " + FormatNumber(kMaxIrregularity) + " m");
    v[i] = f;
  }
  return v;
}

void WriteWayFile(const std::filesystem::path& path, const std::vector<double>& values) {
  RequireFinite(values.data(), values.size(), path.string(), "value", false, kMaxIrregularity);
  std::string bytes(values.size() * 4, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float f = static_cast<float>(values[i]);
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    if constexpr (std::endian::native == std::endian::big) u = __builtin_bswap32(u);
    std::memcpy(bytes.data() + 4 * i, &u, 4);
  }
  WriteTextAtomically(path, bytes);
}

void ReadTwoColumnText(const std::filesystem::path& path, std::vector<double>* s, std::vector<double>* v) {
  const std::string file = path.string();
  s->clear();
  v->clear();
  std::size_t line_no = 0;
  const std::string text = ReadTextFile(path);  // the lines below view into it
  for (std::string_view raw : SplitLines(text)) {
    ++line_no;
    const std::string_view line = Trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const auto f = SplitFields(line);
    if (f.size() != 2) throw InputError(file, AtLine(line_no), "expected 2 columns (distance m, irregularity mm)");
    const auto a = ParseNumber(f[0]), b = ParseNumber(f[1]);
    if (!a || !b) throw InputError(file, AtLine(line_no), "expected two numbers");
    if (!std::isfinite(*a) || !std::isfinite(*b))
      throw InputError(file, AtLine(line_no), "expected finite numbers (distance m, irregularity mm)");
    if (!(std::abs(*b) * 1e-3 <= kMaxIrregularity))
      throw InputError(
          file, AtLine(line_no),
          FormatNumber(*b) + " mm is beyond the largest irregularity, " + FormatNumber(kMaxIrregularity * 1e3) + " mm");
    if (!s->empty() && !(*a > s->back())) throw InputError(file, AtLine(line_no), "distances must increase");
    s->push_back(*a);
    v->push_back(*b * 1e-3);
  }
  if (s->size() < 2) throw InputError(file, "", "need at least 2 rows");
}

void WriteTwoColumnText(const std::filesystem::path& path, const std::vector<double>& s, const std::vector<double>& v) {
  RequireFinite(s, path.string(), "distance");
  RequireFinite(v.data(), v.size(), path.string(), "irregularity", false, kMaxIrregularity);
  std::string out = "# distance (m)  irregularity (mm)\n";
  char buf[64];
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.4f %.6f\n", s[i], v[i] * 1e3);
    out += buf;
  }
  WriteTextAtomically(path, out);
}

}  // namespace flange
