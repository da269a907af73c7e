// No writer of the project stores a non-finite number: each is fed NaN and
// infinities through its public entry point and refuses in one line naming
// the file and the dataset, column or field, leaving no file behind (and an
// existing file as it was). NaN is let through only where a format defines
// it as "not available" (the scan summary's quantities; an empty CSV field).
#include "flange/formats/finite_values.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include "flange/formats/atomic_file.h"
#include "flange/formats/contact_table_file.h"
#include "flange/formats/csv_table.h"
#include "flange/formats/error.h"
#include "flange/formats/h5file.h"
#include "flange/formats/irregularity_file.h"
#include "flange/formats/profile_file.h"
#include "flange/formats/scan_summary_file.h"
#include "flange/formats/track_file.h"

namespace flange {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::nan("");

fs::path Temp(const std::string& name) {
  return fs::temp_directory_path() / ("flange_finite_" + std::to_string(::getpid()) + "_" + name);
}

// write() must refuse with one line naming `file` and `where`, and leave no
// file at `file` (none was there before).
void ExpectRefused(const fs::path& file, const std::string& where, const std::function<void()>& write) {
  fs::remove(file);
  try {
    write();
    ADD_FAILURE() << file << ": written, expected a refusal naming " << where;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(where), std::string::npos) << "expected '" << where << "' in: " << msg;
  }
  EXPECT_FALSE(fs::exists(file)) << file << " was left behind";
  // nor a temporary beside it
  for (const auto& e : fs::directory_iterator(file.parent_path())) {
    EXPECT_EQ(e.path().filename().string().rfind(file.filename().string() + ".", 0), std::string::npos)
        << e.path() << " was left behind";
  }
}

TEST(FiniteValues, TheHdf5WriterRefusesEveryPathIn) {
  const fs::path f = Temp("w.h5");
  for (const double bad : {kNaN, kInf, -kInf}) {
    ExpectRefused(f, "dataset /a/y: value 2 of 3", [&] {
      h5::Writer w(f, "test", 1);
      w.WriteDataset("/a/y", {1.0, bad, 3.0}, "m", "");
      w.Commit();
    });
    ExpectRefused(f, "dataset /t: value 1 of 2", [&] {
      h5::Writer w(f, "test", 1);
      w.Append("/t", {bad, 1.0}, "s", "");
      w.Commit();
    });
    ExpectRefused(f, "attribute speed of /", [&] {
      h5::Writer w(f, "test", 1);
      w.SetAttribute("/", "speed", bad);
      w.Commit();
    });
  }
  // a float32 series cannot hold 1e300: it would become an infinity
  ExpectRefused(f, "dataset /x: 1e+300 is beyond ±3.40282e+38", [&] {
    h5::Writer w(f, "test", 1);
    h5::SeriesOptions o;
    o.float32 = true;
    w.SetSeriesOptions(o);
    w.Append("/x", {1e300}, "m", "");
    w.Commit();
  });
  // NaN as "not available" where the format says so, never an infinity
  {
    h5::Writer w(f, "test", 1);
    w.WriteDatasetWithGaps("/q", {1.0, kNaN}, "N", "");
    w.Commit();
    const h5::Reader r(f, "test", 1);
    EXPECT_EQ(r.ReadStringAttribute("/q", "missing"), "NaN: not available");
  }
  ExpectRefused(f, "dataset /q: value 2 of 2: inf", [&] {
    h5::Writer w(f, "test", 1);
    w.WriteDatasetWithGaps("/q", {1.0, kInf}, "N", "");
    w.Commit();
  });
}

TEST(FiniteValues, AnExistingFileIsLeftAsItWas) {
  const fs::path f = Temp("keep.prf");
  ProfileData p{"p", ProfileKind::kWheel, {}, {0, 1, 2, 3}, {0, 0.1, 0.2, 0.3}};
  WriteProfileFile(f, p);
  const std::string before = ReadTextFile(f);
  p.z_mm[2] = kNaN;
  EXPECT_THROW(WriteProfileFile(f, p), InputError);
  EXPECT_EQ(ReadTextFile(f), before);
  fs::remove(f);
}

TEST(FiniteValues, TextWritersRefuse) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    ProfileData p{"p", ProfileKind::kWheel, {}, {0, 1, 2, 3}, {0, 0.1, bad, 0.3}};
    ExpectRefused(Temp("p.prf"), "z: value 3 of 4", [&] { WriteProfileFile(Temp("p.prf"), p); });
    CsvTable t;
    t.names = {"y_mm", "dr_mm"};
    t.columns = {{0.0, 1.0}, {0.0, bad}};
    ExpectRefused(Temp("t.csv"), "column dr_mm row 2", [&] { WriteCsvTable(Temp("t.csv"), t); });
    ExpectRefused(Temp("a.way"), "value: value 2 of 2", [&] { WriteWayFile(Temp("a.way"), {0.001, bad}); });
    ExpectRefused(Temp("a.txt"), "irregularity: value 1 of 2", [&] {
      WriteTwoColumnText(Temp("a.txt"), {0.0, 0.1}, {bad, 0.0});
    });
  }
  // a CSV field: NaN is an empty field (not available), an infinity refused
  EXPECT_EQ(CsvNumber(kNaN, "x.csv", "fy_n"), "");
  EXPECT_EQ(CsvFixed(0.25, 3, "x.csv", "fy_n"), "0.250");
  try {
    CsvNumber(-kInf, "x.csv", "fy_n");
    ADD_FAILURE() << "an infinity became a CSV field";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv:fy_n: -inf"), std::string::npos) << e.what();
  }
}

TEST(FiniteValues, Hdf5FormatWritersRefuse) {
  for (const double bad : {kNaN, kInf}) {
    IrregularityFileData irr;
    irr.s = {0.0, 0.25};
    irr.vertical_left = irr.vertical_right = irr.lateral_left = irr.lateral_right = {0.0, 0.0};
    irr.vertical_right[1] = bad;
    ExpectRefused(Temp("i.h5"), "dataset /vertical_right", [&] { WriteIrregularityFile(Temp("i.h5"), irr); });

    TrackFileData track;
    track.s = {0.0, 1.0};
    track.x = {0.0, 1.0};
    track.y = track.z = track.heading = track.curvature = track.cant_left = track.cant_right = track.widening =
        track.grade = {0.0, 0.0};
    track.curvature[0] = bad;
    ExpectRefused(Temp("t.h5"), "dataset /curvature", [&] { WriteTrackFile(Temp("t.h5"), track); });

    ContactTableData table;
    table.r0_m = bad;
    ExpectRefused(Temp("c.h5"), "r0", [&] { WriteContactTable(Temp("c.h5"), table); });

    ScanSummaryData scan;
    scan.cases = {1};
    scan.status = {"completed"};
    scan.ok = {1};
    scan.notes = {""};
    scan.results = {"cases/case_0001.h5"};
    scan.quantities = {{"Y_max", "N", false, {-kInf}}};
    ExpectRefused(Temp("s.h5"), "dataset /quantities/Y_max", [&] { WriteScanSummaryFile(Temp("s.h5"), scan); });
  }
}

}  // namespace
}  // namespace flange
