// Tests for scans/case_record and scans/summary: a record survives its
// journal line exactly (NaN as null), a line cut short by a kill is
// ignored and the next record starts a line of its own, and the summary's
// numbers are the shortest text that reads back as the same double.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "flange/scans/case_record.h"

namespace flange::scans {
namespace {

namespace fs = std::filesystem;

CaseRecord Sample(int id) {
  CaseRecord r;
  r.id = id;
  r.key = "00112233aabbccdd";
  r.status = "stopped at t = 0.34 s: lateral shift beyond the contact table (derailment)";
  r.values = {0.1 + 0.2, 773317.1161935098, std::numeric_limits<double>::quiet_NaN(), 1e-300};
  r.units = {"m", "N", "1", "s"};
  r.notes = "nmv: the record is shorter than 5 s";
  r.results = "cases/case_0008.h5";
  r.wall = 0.25;
  return r;
}

TEST(CaseRecord, RoundTripsExactly) {
  const CaseRecord a = Sample(8);
  const std::string line = RecordLine(a);
  EXPECT_EQ(line.find('\n'), std::string::npos);    // one line
  EXPECT_NE(line.find("null"), std::string::npos);  // NaN
  const std::optional<CaseRecord> b = ParseRecordLine(line);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->id, 8);
  EXPECT_EQ(b->status, a.status);
  EXPECT_EQ(b->values[0], 0.1 + 0.2);  // bit for bit, not to a tolerance
  EXPECT_EQ(b->values[1], a.values[1]);
  EXPECT_TRUE(std::isnan(b->values[2]));
  EXPECT_EQ(b->values[3], 1e-300);
  EXPECT_EQ(b->units, a.units);
}

TEST(Journal, TornLineIgnoredAndRepaired) {
  const fs::path file = fs::temp_directory_path() / ("journal_test_" + std::to_string(::getpid()) + ".jsonl");
  fs::remove(file);
  const Journal j(file);
  j.Append(Sample(1));
  // a kill while the second record was being written
  const std::string torn = RecordLine(Sample(2)).substr(0, 40);
  std::ofstream(file, std::ios::app) << torn;
  EXPECT_EQ(j.Read().size(), 1u);
  j.Repair();
  j.Append(Sample(3));
  const std::map<int, CaseRecord> r = j.Read();
  EXPECT_EQ(r.size(), 2u);
  EXPECT_TRUE(r.count(1) && r.count(3));
  EXPECT_FALSE(ParseRecordLine("{\"case\": 1}"));  // not a whole record
  fs::remove(file);
}

}  // namespace
}  // namespace flange::scans
