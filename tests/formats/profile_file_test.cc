// Tests for formats/profile_file: the .prf text format.
#include "flange/formats/profile_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "flange/formats/error.h"

namespace flange {
namespace {

std::string Message(const std::string& text) {
  try {
    ParseProfileText(text, "p.prf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProfileFile, RoundTripKeepsPointsAndHeader) {
  ProfileData p;
  p.name = "test wheel";
  p.kind = ProfileKind::kWheel;
  p.meta.Set("source", "unit test");
  p.y_mm = {-1.0, 0.0, 1.5, 2.25};
  p.z_mm = {0.1, 0.0, -0.2, -1.0};
  const ProfileData q = ParseProfileText(FormatProfileText(p), "x.prf");
  EXPECT_EQ(q.name, "test wheel");
  EXPECT_EQ(q.kind, ProfileKind::kWheel);
  EXPECT_EQ(q.meta.Get("source"), "unit test");
  ASSERT_EQ(q.y_mm.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(q.y_mm[i], p.y_mm[i]);  // 6 decimals written, values exact
    EXPECT_DOUBLE_EQ(q.z_mm[i], p.z_mm[i]);
  }
}

TEST(ProfileFile, AwkwardMetadataStillReadsBack) {
  // imported headers may hold line breaks, spaces or colons in keys
  ProfileData p;
  p.name = "two\nlines";
  p.kind = ProfileKind::kRail;
  p.meta.Set("Wheel ID", "a\nb");
  p.meta.Set("kind", "wheel");  // must not override the real kind
  p.y_mm = {0, 1, 2, 3};
  p.z_mm = {0, 0, 0, 0};
  const ProfileData q = ParseProfileText(FormatProfileText(p), "m.prf");
  EXPECT_EQ(q.name, "two lines");
  EXPECT_EQ(q.kind, ProfileKind::kRail);
  EXPECT_EQ(q.meta.Get("wheel_id"), "a b");
  EXPECT_EQ(q.y_mm.size(), 4u);
}

TEST(ProfileFile, WriteIsAtomicAndReadable) {
  const auto dir = std::filesystem::temp_directory_path() / ("flange_prf_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ProfileData p;
  p.name = "r";
  p.kind = ProfileKind::kRail;
  p.y_mm = {-2, -1, 0, 1, 2};
  p.z_mm = {-1, -0.2, 0, -0.2, -1};
  WriteProfileFile(dir / "r.prf", p);
  EXPECT_EQ(ReadProfileFile(dir / "r.prf").kind, ProfileKind::kRail);
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".part-"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

const char* kHeader = "# kind: wheel\n# units: mm\n";

TEST(ProfileFile, ErrorsNameFileLineAndProblem) {
  EXPECT_EQ(Message(std::string(kHeader) + "0 0\n1 x\n2 0\n3 0\n"),
            "p.prf:line 4: 'x' is not a number (expected y z in mm)");
  EXPECT_NE(Message(std::string(kHeader) + "0 0\n2 0\n1 0\n3 0\n").find("p.prf:line 5: y = 1 does not increase"),
            std::string::npos);
  EXPECT_NE(Message(std::string(kHeader) + "0 0\n1 nan\n2 0\n3 0\n").find("p.prf:line 4: non-finite"),
            std::string::npos);
  EXPECT_NE(Message(std::string(kHeader) + "0 0 0\n").find("p.prf:line 3: expected 2 columns"), std::string::npos);
  EXPECT_NE(Message("0 0\n1 0\n2 0\n3 0\n").find("missing '# kind"), std::string::npos);
  EXPECT_NE(Message("# kind: axle\n").find("kind 'axle'"), std::string::npos);
  EXPECT_NE(Message("# kind: rail\n# units: m\n").find("units 'm' not supported"), std::string::npos);
  EXPECT_NE(Message(std::string(kHeader) + "0 0\n1 0\n").find("has 2 points (expected at least 4)"), std::string::npos);
  EXPECT_NE(Message("").find("missing '# kind"), std::string::npos);
}

TEST(ProfileFile, MessagesAreOneLine) {
  const std::string m = Message("# kind: wh\neel\n");
  EXPECT_FALSE(m.empty());
  EXPECT_EQ(m.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace flange
