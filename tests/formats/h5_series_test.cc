// Tests for formats/h5file's time series (Writer::Append): blocks appended
// read back as one dataset, the shuffle + deflate filters, float32 storage,
// the mantissa rounding and its error bound, and the selection.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "flange/formats/error.h"
#include "flange/formats/h5file.h"

namespace flange::h5 {
namespace {
namespace fs = std::filesystem;

fs::path File(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("flange_series_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// a smooth signal with noise at every scale: what a run records
std::vector<double> Signal(std::size_t n, double scale) {
  std::mt19937 gen(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = scale * (std::sin(0.01 * static_cast<double>(i)) + 1e-3 * noise(gen));
  return v;
}

// `n` values appended in blocks of `block`, read back
std::vector<double> RoundTrip(const fs::path& file, const SeriesOptions& o, const std::vector<double>& v,
                              std::size_t block, bool precise = false) {
  {
    Writer w(file, "test-kind", 1);
    w.SetSeriesOptions(o);
    for (std::size_t i = 0; i < v.size(); i += block)
      w.Append("/g/y", v.data() + i, std::min(block, v.size() - i), "m", "a series", precise);
    w.Commit();
  }
  const Reader r(file, "test-kind", 1);
  const Dataset d = r.ReadDataset("/g/y");
  EXPECT_EQ(d.units, "m");
  EXPECT_EQ(d.description, "a series");
  return d.values;
}

TEST(Series, BlocksAppendToOneDatasetExactlyWithAllBits) {
  SeriesOptions o;
  o.chunk = 64;
  const std::vector<double> v = Signal(1000, 3.0);
  // blocks of a chunk, of less and of more: the same values, bit for bit
  // (a block starting a chunk is shuffled and deflated by flange itself,
  // chunk_compressor.h; the others go through HDF5's filters, which with
  // blocks of 50 also read back and rewrite the chunks flange wrote)
  for (std::size_t block : {64, 50, 130, 1000}) EXPECT_EQ(RoundTrip(File("exact.h5"), o, v, block), v) << block;
  o.deflate = 0;
  EXPECT_EQ(RoundTrip(File("raw.h5"), o, v, 64), v);
}

TEST(Series, RoundingStaysWithinItsBoundAndDeflatesBetter) {
  // 16 kept bits: each value within 2^-17 of itself relative, ties to even
  const std::vector<double> v = Signal(8192, 0.02);
  SeriesOptions o;
  o.mantissa_bits = 16;
  const std::vector<double> got = RoundTrip(File("rounded.h5"), o, v, 1024);
  ASSERT_EQ(got.size(), v.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) worst = std::max(worst, std::abs(got[i] - v[i]) / std::abs(v[i]));
  EXPECT_LE(worst, std::ldexp(1.0, -17));
  EXPECT_GT(worst, std::ldexp(1.0, -19));  // rounded, not stored whole
  const auto rounded_size = fs::file_size(File("rounded.h5"));
  RoundTrip(File("whole.h5"), SeriesOptions{}, v, 1024);
  EXPECT_LT(rounded_size, 0.6 * static_cast<double>(fs::file_size(File("whole.h5"))));
  // a precise series (time, distance) keeps every bit
  EXPECT_EQ(RoundTrip(File("precise.h5"), o, v, 1024, true), v);
  // exact halves round to even: 1 + 2^-17 (between 1 and 1 + 2^-16) goes to 1
  const std::vector<double> tie = {1.0 + std::ldexp(1.0, -17), 1.0 + 3.0 * std::ldexp(1.0, -17)};
  const std::vector<double> tie_got = RoundTrip(File("tie.h5"), o, tie, 2);
  EXPECT_EQ(tie_got[0], 1.0);
  EXPECT_EQ(tie_got[1], 1.0 + 2.0 * std::ldexp(1.0, -16));
}

TEST(Series, Float32StorageHalvesTheBytesAndKeepsSevenDigits) {
  const std::vector<double> v = Signal(4096, 50.0);
  SeriesOptions o;
  o.float32 = true;
  o.deflate = 0;
  const std::vector<double> got = RoundTrip(File("single.h5"), o, v, 1024);
  for (std::size_t i = 0; i < v.size(); ++i) ASSERT_NEAR(got[i], v[i], std::abs(v[i]) * std::ldexp(1.0, -24)) << i;
  SeriesOptions d = o;
  d.float32 = false;
  RoundTrip(File("double.h5"), d, v, 1024);
  EXPECT_LT(static_cast<double>(fs::file_size(File("single.h5"))),
            0.6 * static_cast<double>(fs::file_size(File("double.h5"))));
  EXPECT_EQ(RoundTrip(File("single_precise.h5"), o, v, 1024, true), v);  // precise stays float64
}

TEST(Series, BitsForDigitsAndForATolerance) {
  EXPECT_EQ(MantissaBits(0), 52);
  EXPECT_EQ(MantissaBits(5), 17);  // ceil(5 log2 10) = ceil(16.6)
  EXPECT_EQ(MantissaBits(16), 52);
  // rtol 1e-4: 2^-(b+1) <= 1e-5 first at b = 16 (2^-17 = 7.6e-6; 2^-16 = 1.5e-5 is too coarse)
  EXPECT_EQ(MantissaBitsFor(1e-4), 16);
  EXPECT_LE(std::ldexp(1.0, -(MantissaBitsFor(1e-6) + 1)), 1e-7);
  EXPECT_GT(std::ldexp(1.0, -MantissaBitsFor(1e-6)), 1e-7);
  EXPECT_EQ(MantissaBitsFor(1e-20), 52);
}

TEST(Series, SeriesOutsideTheSelectionAreNotWritten) {
  SeriesOptions o;
  o.selection = PathSelection({"keep"}, {});
  {
    Writer w(File("selected.h5"), "test-kind", 1);
    w.SetSeriesOptions(o);
    const std::vector<double> v = {1.0, 2.0};
    w.Append("/keep/a", v, "m", "kept");
    w.Append("/drop/a", v, "m", "dropped");
    w.SetAttribute("/drop", "note", std::string("groups for attributes are made even so"));
    w.Commit();
  }
  const Reader r(File("selected.h5"), "test-kind", 1);
  EXPECT_TRUE(r.HasObject("/keep/a"));
  EXPECT_FALSE(r.HasObject("/drop/a"));
  EXPECT_EQ(r.ReadStringAttribute("/drop", "note"), "groups for attributes are made even so");
  // a series the selection left out is "not recorded", its own error type
  // (flange report leaves out the figures that need one); in a file that
  // keeps everything a missing dataset is an ordinary input error
  EXPECT_THROW(r.ReadDataset("/drop/a"), NotRecordedError);
  const std::vector<double> v = {1.0, 2.0};
  EXPECT_EQ(RoundTrip(File("full.h5"), SeriesOptions{}, v, 2), v);
  const Reader full(File("full.h5"), "test-kind", 1);
  try {
    full.ReadDataset("/drop/a");
    ADD_FAILURE() << "a missing dataset was read";
  } catch (const NotRecordedError&) {
    ADD_FAILURE() << "a file that keeps everything has no unrecorded series";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
  }
}

TEST(Series, AFlushedFileIsReadableBeforeItIsCommitted) {
  // what a run killed outright leaves beside its target
  const fs::path target = File("killed.h5");
  Writer w(target, "test-kind", 1);
  const std::vector<double> v = Signal(2048, 1.0);
  w.Append("/y", v.data(), 1024, "m", "first block");
  w.Flush();
  const fs::path part = fs::path(target.string() + ".part-" + std::to_string(::getpid()));
  ASSERT_TRUE(fs::exists(part));
  const Reader r(part, "test-kind", 1);
  EXPECT_EQ(r.ReadDataset("/y").values, std::vector<double>(v.begin(), v.begin() + 1024));
}

}  // namespace
}  // namespace flange::h5
