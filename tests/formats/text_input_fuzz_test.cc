// Fuzz-style robustness of the plain-text and binary readers that are not
// profiles or TOML: CSV tables (measured records for flange comfort and
// flange stats, rolling-radius curves), headerless column files (speed
// profiles, in-train forces, rail stiffness and friction along the track),
// two-column irregularity text and .way files. Valid files truncated at
// every line and within lines, byte-flipped, with rows swapped or repeated,
// numbers replaced by NaN, infinities, overflows and words, and random
// bytes: each must read or be refused with one InputError line that names
// the file; never a crash or another exception. Fixed seeds.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "../input_outcomes.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/column_file.h"
#include "flange/formats/csv_table.h"
#include "flange/formats/irregularity_file.h"

namespace flange {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  return fs::temp_directory_path() / ("flange_text_fuzz_" + std::to_string(::getpid()) + "_" + name);
}

// Writes `text` to `file` and reads it.
void Try(const fs::path& file, const std::string& text, const std::string& what,
         const std::function<void(const fs::path&)>& read, testing::InputOutcomes* o) {
  WriteTextAtomically(file, text);
  testing::ExpectReadOrRefused(what, file.string(), o, [&] { read(file); });
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t from = 0;
  while (from < text.size()) {
    const std::size_t end = text.find('\n', from);
    lines.push_back(text.substr(from, end == std::string::npos ? std::string::npos : end - from));
    if (end == std::string::npos) break;
    from = end + 1;
  }
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// every way of breaking `text` this test knows, each a whole file's text
std::vector<std::string> Mutations(const std::string& text, unsigned seed) {
  std::vector<std::string> out = {"", "\n", "#\n", std::string(1, '\0'), "\xff\xfe"};
  std::mt19937 rng(seed);
  const std::vector<std::string> lines = Lines(text);
  // cut after each line, and in the middle of each
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<std::string> head(lines.begin(), lines.begin() + static_cast<long>(i));
    out.push_back(Join(head));
    head.push_back(lines[i].substr(0, lines[i].size() / 2));
    out.push_back(Join(head));
  }
  // rows swapped with the next, repeated, dropped
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    std::vector<std::string> l = lines;
    std::swap(l[i], l[i + 1]);
    out.push_back(Join(l));
    l = lines;
    l.insert(l.begin() + static_cast<long>(i), lines[i]);
    out.push_back(Join(l));
    l = lines;
    l.erase(l.begin() + static_cast<long>(i));
    out.push_back(Join(l));
  }
  // each number in turn replaced by a bad token
  const std::vector<std::string> tokens = {"nan", "inf", "-inf", "1e400", "-1e400", "x", "", "1,2", "0x10", "--1"};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const std::size_t at = l.find_first_of("0123456789");
    if (at == std::string::npos) continue;
    const std::size_t end = l.find_first_of(",; \t", at);
    for (const std::string& t : tokens) {
      std::vector<std::string> m = lines;
      m[i] = l.substr(0, at) + t + (end == std::string::npos ? "" : l.substr(end));
      out.push_back(Join(m));
    }
  }
  // random byte flips and random bytes
  for (int t = 0; t < 60 && !text.empty(); ++t) {
    std::string m = text;
    const int edits = std::uniform_int_distribution<int>(1, 8)(rng);
    for (int e = 0; e < edits; ++e)
      m[std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng)] =
          static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    out.push_back(m);
  }
  for (int t = 0; t < 30; ++t) {
    std::string m(std::uniform_int_distribution<std::size_t>(0, 300)(rng), '\0');
    for (char& c : m) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    out.push_back(m);
  }
  return out;
}

testing::InputOutcomes FuzzText(const std::string& name, const std::string& valid,
                                const std::function<void(const fs::path&)>& read, unsigned seed) {
  testing::InputOutcomes o;
  const fs::path file = Scratch(name);
  Try(file, valid, name + " as given", read, &o);
  EXPECT_EQ(o.read, 1) << name << ": the valid file is refused";
  const std::vector<std::string> variants = Mutations(valid, seed);
  for (std::size_t i = 0; i < variants.size(); ++i)
    Try(file, variants[i], name + " variant " + std::to_string(i), read, &o);
  fs::remove(file);
  return o;
}

TEST(TextInputFuzz, CsvTableOfAMeasuredRecord) {
  std::string csv = "# a measured record\ntime_s,ay_m_s2,az_m_s2\n";
  for (int i = 0; i < 12; ++i)
    csv += std::to_string(0.005 * i) + "," + std::to_string(0.1 * std::sin(i)) + "," + std::to_string(0.01 * i) + "\n";
  const testing::InputOutcomes o = FuzzText(
      "record.csv", csv,
      [](const fs::path& f) {
        (void)ReadCsvTable(f, {"time_s", "ay_m_s2"});
      },
      1);
  EXPECT_GT(o.refused, 100);
}

TEST(TextInputFuzz, ColumnFileOfASpeedProfile) {
  const std::string text = "# time (s), speed (m/s)\n0 10\n5 12\n10 15.5\n20 15.5\n30 12\n";
  const testing::InputOutcomes o = FuzzText(
      "speed.txt", text, [](const fs::path& f) { (void)ReadColumnFile(f, 2); }, 2);
  EXPECT_GT(o.refused, 60);
}

TEST(TextInputFuzz, ColumnFileOfRailStiffnessAlongTheTrack) {
  const std::string text = "0;1e8;0;3e7;0\n100;2e8;1.5e8;3e7;0\n200;0;0;0;0\n";
  const testing::InputOutcomes o = FuzzText(
      "stiffness.txt", text, [](const fs::path& f) { (void)ReadColumnFile(f, 5); }, 3);
  EXPECT_GT(o.refused, 50);
}

TEST(TextInputFuzz, TwoColumnIrregularityText) {
  const std::string text = "0 0\n0.25 0.4\n0.5 -0.3\n0.75 1.2\n1.0 0\n";
  const testing::InputOutcomes o = FuzzText(
      "left.txt", text,
      [](const fs::path& f) {
        std::vector<double> s, v;
        ReadTwoColumnText(f, &s, &v);
      },
      4);
  EXPECT_GT(o.refused, 40);
}

TEST(TextInputFuzz, WayFile) {
  const fs::path valid = Scratch("valid.way");
  WriteWayFile(valid, {0.0, 1e-3, -2e-3, 5e-4, 0.0, 1e-4, 2e-4, -1e-4});
  const std::string bytes = ReadTextFile(valid);
  fs::remove(valid);
  const testing::InputOutcomes o = FuzzText(
      "channel.way", bytes, [](const fs::path& f) { (void)ReadWayFile(f); }, 5);
  EXPECT_GT(o.refused, 10);
}

}  // namespace
}  // namespace flange
