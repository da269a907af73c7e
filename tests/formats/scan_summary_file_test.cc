// Tests for formats/scan_summary_file: the summary read back equals what
// was written (numbers bit for bit, strings, units, the worst end), and the
// CSV's numbers are the shortest text that reads back as the same double.
#include "flange/formats/scan_summary_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "flange/formats/error.h"

namespace flange {
namespace {

ScanSummaryData Sample() {
  ScanSummaryData d;
  d.cases = {1, 2};
  d.parameters = {{"run.speed_kmh", true, {120, 160}, {"120", "160"}},
                  {"prepare.contact_table.inclination", false, {}, {"1:40", "1:20"}}};
  d.status = {"completed", "stopped at t = 0.34 s: lateral shift beyond the contact table (derailment)"};
  d.ok = {1, 0};
  d.notes = {"", "nmv: shorter than 5 s"};
  d.results = {"cases/case_0001.h5", "cases/case_0002.h5"};
  d.quantities = {{"Y_max", "N", false, {0.1 + 0.2, 773317.1161935098}},
                  {"min_safety_factor", "1", true, {4.05, std::nan("")}}};
  d.scan = "scenario = \"x.toml\"\n";
  d.scenario = "x.toml";
  return d;
}

TEST(ScanSummaryFile, RoundTrip) {
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() / ("scan_summary_test_" + std::to_string(::getpid()) + ".h5");
  const ScanSummaryData a = Sample();
  WriteScanSummaryFile(f, a);
  const ScanSummaryData b = ReadScanSummaryFile(f);
  std::filesystem::remove(f);
  EXPECT_EQ(b.cases, a.cases);
  ASSERT_EQ(b.parameters.size(), 2u);
  EXPECT_EQ(b.parameters[0].key, "run.speed_kmh");  // the scan's order, not HDF5's name order
  EXPECT_TRUE(b.parameters[0].numeric);
  EXPECT_EQ(b.parameters[0].numbers, a.parameters[0].numbers);
  EXPECT_FALSE(b.parameters[1].numeric);
  EXPECT_EQ(b.parameters[1].text, a.parameters[1].text);
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(b.ok, a.ok);
  ASSERT_EQ(b.quantities.size(), 2u);
  EXPECT_EQ(b.quantities[0].values[0], 0.1 + 0.2);  // bit for bit
  EXPECT_EQ(b.quantities[0].units, "N");
  EXPECT_FALSE(b.quantities[0].smallest_worst);
  EXPECT_TRUE(b.quantities[1].smallest_worst);
  EXPECT_TRUE(std::isnan(b.quantities[1].values[1]));
  EXPECT_EQ(b.scan, a.scan);
}

TEST(ScanSummaryFile, CsvNumbersReadBackExactly) {
  const std::string csv = ScanSummaryCsv(Sample());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "case,run.speed_kmh,prepare.contact_table.inclination,status,ok,Y_max (N),min_safety_factor,notes,results");
  // 0.1 + 0.2 is printed with the 17 digits it needs, 4.05 with 3, NaN empty
  EXPECT_NE(csv.find("\n1,120,1:40,completed,1,0.30000000000000004,4.05,,cases/case_0001.h5\n"), std::string::npos);
  EXPECT_NE(csv.find(",0,773317.1161935098,,nmv: shorter than 5 s,"), std::string::npos);
  EXPECT_EQ(std::strtod("0.30000000000000004", nullptr), 0.1 + 0.2);
}

TEST(ScanSummaryFile, RefusesOtherKinds) {
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() / ("scan_summary_missing_" + std::to_string(::getpid()) + ".h5");
  EXPECT_THROW(ReadScanSummaryFile(f), InputError);
}

}  // namespace
}  // namespace flange
