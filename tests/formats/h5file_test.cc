// Tests for formats/h5file: the HDF5 contract (kind/version attributes,
// units and description on datasets, atomic writes, refusals).
#include "flange/formats/h5file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "flange/formats/error.h"

namespace flange::h5 {
namespace {
namespace fs = std::filesystem;

class H5FileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // one folder per test and process: ctest runs the cases in parallel
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("flange_h5_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  bool OnlyFile(const std::string& name) const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) {
      if (e.path().filename() != name) return false;
      ++n;
    }
    return n == 1;
  }
  fs::path dir_;
};

TEST_F(H5FileTest, WritesAndReadsDatasetsWithUnits) {
  {
    Writer w(dir_ / "t.h5", "test-kind", 2);
    w.WriteDataset("/grid/y", {1.0, 2.0, 3.0, 4.0, 5.0, 6.0}, {2, 3}, "m", "a 2x3 grid");
    w.SetAttribute("/", "seed", 7LL);
    w.SetAttribute("/grid", "method", std::string("fft"));
    w.Commit();
  }
  EXPECT_TRUE(OnlyFile("t.h5"));
  Reader r(dir_ / "t.h5", "test-kind", 2);
  EXPECT_EQ(r.version(), 2);
  const Dataset d = r.ReadDataset("/grid/y");
  EXPECT_EQ(d.shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(d.values[5], 6.0);
  EXPECT_EQ(d.units, "m");
  EXPECT_EQ(d.description, "a 2x3 grid");
  EXPECT_EQ(r.ReadNumberAttribute("/", "seed"), 7.0);
  EXPECT_EQ(r.ReadStringAttribute("/grid", "method"), "fft");
}

TEST_F(H5FileTest, UncommittedWriterLeavesNothing) {
  {
    Writer w(dir_ / "half.h5", "test-kind", 1);
    w.WriteDataset("/x", {1.0}, "m", "x");
    // an exception or early return before Commit()
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

// a file that cannot be created says why (here /proc, where no regular
// file can be made, whoever runs the test)
TEST_F(H5FileTest, CreateFailureSaysWhy) {
  try {
    Writer w("/proc/flange_test.h5", "test-kind", 1);
    FAIL() << "created a file in /proc";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/proc/flange_test.h5: cannot create HDF5 file: "), std::string::npos) << m;
    EXPECT_GT(m.size(), std::string("/proc/flange_test.h5: cannot create HDF5 file: ").size()) << m;
  }
}

TEST_F(H5FileTest, RefusesOtherKindsNewerVersionsAndNonHdf5) {
  {
    Writer w(dir_ / "k.h5", "track", 3);
    w.Commit();
  }
  try {
    Reader r(dir_ / "k.h5", "contact-table", 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a 'track' file (expected 'contact-table')"), std::string::npos);
  }
  try {
    Reader r(dir_ / "k.h5", "track", 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("format version 3 is newer"), std::string::npos);
  }
  {
    std::FILE* f = std::fopen((dir_ / "text.h5").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("not hdf5", f);
    std::fclose(f);
  }
  EXPECT_THROW(Reader(dir_ / "text.h5", "track", 1), InputError);
  EXPECT_THROW(Reader(dir_ / "missing.h5", "track", 1), InputError);
  EXPECT_EQ(PeekFormatKind(dir_ / "k.h5"), "track");
}

// A string attribute as h5py writes it: fixed length without a terminating
// null (numpy bytes, NULLPAD) or variable length in UTF-8 (str).
void WriteStringAttribute(hid_t obj, const char* name, const std::string& value, bool variable) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, variable ? H5T_VARIABLE : value.size());
  H5Tset_cset(type, variable ? H5T_CSET_UTF8 : H5T_CSET_ASCII);
  if (!variable) H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* ptr = value.c_str();
  H5Awrite(attr, type, variable ? static_cast<const void*>(&ptr) : static_cast<const void*>(value.data()));
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

TEST_F(H5FileTest, ReadsStringAttributesAsH5pyWritesThem) {
  // users make files with h5py: a NULLPAD "state" must not lose its last
  // letter, and UTF-8 strings must convert
  const fs::path p = dir_ / "py.h5";
  const hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  WriteStringAttribute(f, "flange_format", "state", false);
  WriteStringAttribute(f, "vehicle", "Vehicle 1 \xc2\xa7", true);
  const long long version = 1;
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(f, "flange_format_version", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, H5T_NATIVE_LLONG, &version);
  H5Aclose(attr);
  H5Sclose(space);
  H5Fclose(f);
  const Reader r(p, "state", 1);
  EXPECT_EQ(r.ReadStringAttribute("/", "vehicle"), "Vehicle 1 \xc2\xa7");
}

TEST_F(H5FileTest, MissingDatasetIsNamed) {
  {
    Writer w(dir_ / "m.h5", "test-kind", 1);
    w.Commit();
  }
  Reader r(dir_ / "m.h5", "test-kind", 1);
  try {
    r.ReadDataset("/nothing");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dataset /nothing: missing"), std::string::npos);
  }
}

}  // namespace
}  // namespace flange::h5
