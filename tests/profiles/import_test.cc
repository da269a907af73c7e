// Tests for profiles/import on the real MiniProf and SIMPACK files of the
// CONTACT repository (tests/data/reference/contact-repo) and on
// malformed input.
#include "flange/profiles/import.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../test_paths.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/profiles/flange_dimensions.h"
#include "flange/profiles/profile.h"
#include "flange/profiles/standard.h"

namespace flange {
namespace {

struct Case {
  const char* file;
  int index;
  ProfileKind kind;
  std::size_t rows;  // data rows in the file (XYPoints where given)
};

// Every sample file, with the row count a reader must see.
const Case kCases[] = {
    {"avg_wheel.whl", 1, ProfileKind::kWheel, 728},
    {"Car7216_0001r.whl", 1, ProfileKind::kWheel, 645},
    {"Car7358_0001r.whl", 1, ProfileKind::kWheel, 656},
    {"MBench_S1002_v3.prw", 1, ProfileKind::kWheel, 399},
    {"avg_HR.BAN", 1, ProfileKind::kRail, 147},
    {"avg_low2.ban", 1, ProfileKind::kRail, 526},  // XYPoints=525 plus one hand-added row
    {"MBench_UIC60_v3.ban", 1, ProfileKind::kRail, 495},
    {"MBench_UIC60_v3.prr", 1, ProfileKind::kRail, 495},
    {"SNX00500.mpt", 1, ProfileKind::kRail, 4285},
    {"SNX00500.mpt", 2, ProfileKind::kRail, 4598},
};

TEST(Import, EverySampleFileImportsInTheFlangeFrame) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::string(c.file) + " #" + std::to_string(c.index));
    ImportOptions o;
    o.index = c.index;
    const ProfileData d = ImportProfile(testing::ContactRepo() + c.file, o);
    EXPECT_EQ(d.kind, c.kind);
    EXPECT_EQ(d.meta.Get("points_read"), std::to_string(c.rows));
    EXPECT_GE(d.y_mm.size(), 80u);
    EXPECT_TRUE(std::is_sorted(d.y_mm.begin(), d.y_mm.end()));
    const Profile p(d);  // validates: finite, increasing, no spikes
    // units: mm (a profile spans tens of mm, not metres or inches)
    EXPECT_GT(p.y_max() - p.y_min(), 20.0);
    EXPECT_LT(p.y_max() - p.y_min(), 200.0);
    if (c.kind == ProfileKind::kWheel) {
      // running circle at the origin, flange hanging down toward +y
      EXPECT_NEAR(p.Z(0.0), 0.0, 1e-9);
      const FlangeDimensions f = ComputeFlangeDimensions(p);
      EXPECT_GT(f.tip_y_mm, 40.0);
      EXPECT_GT(f.sh_mm, 25.0);
      EXPECT_LT(f.sh_mm, 36.0);
      EXPECT_GT(f.sd_mm, 22.0);  // EN 15313 limits are 22..33 mm
      EXPECT_LT(f.sd_mm, 34.0);
    } else {
      // head top at the origin, everything else below it
      const auto top = std::max_element(d.z_mm.begin(), d.z_mm.end()) - d.z_mm.begin();
      EXPECT_NEAR(d.z_mm[static_cast<std::size_t>(top)], 0.0, 0.1);
      EXPECT_LT(std::abs(d.y_mm[static_cast<std::size_t>(top)]), 12.0);
      EXPECT_LT(d.z_mm.front(), -1.0);
      EXPECT_LT(d.z_mm.back(), -1.0);
    }
  }
}

TEST(Import, SimpackWheelIsTheS1002OfTheStandard) {
  // MBench_S1002_v3.prw lists S1002 in SIMPACK's frame (mirrored, z down);
  // converted it must lie on EN 13715's S1002 (0.38 mm point spacing, the
  // spline between them is within 5 um of the definition on the tread and
  // flange, 0.05 mm at the flange back where the slope reaches 10).
  const Profile ref(ImportProfile(testing::ContactRepo() + "MBench_S1002_v3.prw"));
  const PiecewiseProfile s1002 = S1002Definition();
  for (double y = -59.5; y < 62.0; y += 0.1) EXPECT_NEAR(ref.Z(y), s1002.Evaluate(y).f, 5e-3) << y;
  for (double y = 62.0; y < 69.5; y += 0.1) EXPECT_NEAR(ref.Z(y), s1002.Evaluate(y).f, 5e-2) << y;
}

TEST(Import, MiniProfAndSimpackCopiesOfOneRailAgree) {
  // the benchmark ships the same UIC60 as .ban (MiniProf, z down) and .prr
  // (SIMPACK); two readers, two conventions, one rail (to file precision)
  const ProfileData a = ImportProfile(testing::ContactRepo() + "MBench_UIC60_v3.ban");
  const ProfileData b = ImportProfile(testing::ContactRepo() + "MBench_UIC60_v3.prr");
  ASSERT_EQ(a.y_mm.size(), b.y_mm.size());
  for (std::size_t i = 0; i < a.y_mm.size(); ++i) {
    EXPECT_NEAR(a.y_mm[i], b.y_mm[i], 1e-6);
    EXPECT_NEAR(a.z_mm[i], b.z_mm[i], 1e-6);
  }
  EXPECT_NE(a.meta.Get("orientation_fix").find("z reflected"), std::string::npos);
}

TEST(Import, HeaderMetadataIsKept) {
  const ProfileData d = ImportProfile(testing::ContactRepo() + "avg_wheel.whl");
  EXPECT_EQ(d.meta.Get("miniprof_sd_sh_qr_mm").substr(0, 5), "32.58");
  EXPECT_NE(d.meta.Get("source_format").find("old MINIPROF"), std::string::npos);
  const ProfileData n = ImportProfile(testing::ContactRepo() + "Car7216_0001r.whl");
  EXPECT_NE(n.meta.Get("source_format").find("#MINIWHEELPROF"), std::string::npos);
  EXPECT_EQ(n.name, "Car7216_0001_T(R).whl");
  const ProfileData r = ImportProfile(testing::ContactRepo() + "avg_low2.ban");
  EXPECT_EQ(r.meta.Get("miniprof_columndef"), "X,Y,A,C");  // the later of its two ColumnDef lines
  EXPECT_EQ(CountProfiles(testing::ContactRepo() + "SNX00500.mpt"), 2);
}

TEST(Import, TransformationsOfSection_1_4_1_1_7) {
  // reflect and move without alignment: exact on a known .prf
  const std::string text = "# kind: rail\n-2 -1\n-1 -0.25\n0 0\n1 -0.25\n2 -1\n";
  ImportOptions o;
  o.align = false;
  o.move_y_mm = 5;
  o.move_z_mm = 1;
  ProfileData d = ImportProfileText(text, "t.prf", o);
  EXPECT_DOUBLE_EQ(d.y_mm.front(), 3.0);
  EXPECT_DOUBLE_EQ(d.z_mm.front(), 0.0);
  o.move_y_mm = o.move_z_mm = 0;
  o.rotate_rad = M_PI;  // half turn: (y, z) -> (-y, -z), order reversed
  d = ImportProfileText(text, "t.prf", o);
  EXPECT_NEAR(d.y_mm.front(), -2.0, 1e-12);
  EXPECT_NEAR(d.z_mm.front(), 1.0, 1e-12);
}

std::string ImportError(const std::string& text, const std::string& name, const ImportOptions& o = {}) {
  try {
    ImportProfileText(text, name, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Import, MalformedInputNamesFileLineAndProblem) {
  const std::string whl = ReadTextFile(testing::ContactRepo() + "avg_wheel.whl");
  const std::string ban = ReadTextFile(testing::ContactRepo() + "MBench_UIC60_v3.ban");
  // truncated file: fewer rows than XYPoints
  EXPECT_NE(ImportError(ban.substr(0, ban.size() / 2), "cut.ban").find("truncated: XYPoints=495"), std::string::npos);
  // text in a number column
  std::string bad = whl;
  bad.replace(bad.find("1.60 15.59"), 10, "1.60 abcde");
  EXPECT_NE(ImportError(bad, "bad.whl").find("bad.whl:line 10: 'abcde' in column 2 is not a finite number"),
            std::string::npos);
  // unknown MiniProf variant
  EXPECT_NE(ImportError("PROFILEMASTER 3\nx\n\n1 2\n", "v.whl").find("v.whl:line 1: unknown MiniProf wheel variant"),
            std::string::npos);
  // NaN
  std::string nan = whl;
  nan.replace(nan.find("1.60 15.59"), 10, "1.60 nan  ");
  EXPECT_NE(ImportError(nan, "nan.whl").find("nan.whl:line 10:"), std::string::npos);
  // descending y in a .prf
  EXPECT_NE(ImportError("# kind: wheel\n0 0\n2 0\n1 0\n3 0\n", "d.prf").find("d.prf:line 4"), std::string::npos);
  // plain text without a kind
  EXPECT_NE(ImportError("0 0\n1 0\n2 0\n3 0\n", "p.txt").find("pass --kind"), std::string::npos);
  // empty and header-only files
  EXPECT_NE(ImportError("", "e.whl").find("empty file"), std::string::npos);
  EXPECT_NE(ImportError("#MINIWHEELPROF\nname\n", "h.whl").find("no data rows"), std::string::npos);
  EXPECT_NE(ImportError("  header.begin\n  type = 1\n  header.end\n", "s.prw").find("truncated"), std::string::npos);
  EXPECT_NE(ImportError("[FileInfo]\nA=1\n", "m.mpt").find("has 0 profiles"), std::string::npos);
  // all messages are single lines
  EXPECT_EQ(ImportError(bad, "bad.whl").find('\n'), std::string::npos);
}

}  // namespace
}  // namespace flange
