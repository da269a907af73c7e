// Tests for formats/atomic_file: interrupted writes never touch the target.
#include "flange/formats/atomic_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "flange/formats/error.h"

namespace flange {
namespace {
namespace fs = std::filesystem;

TEST(AtomicFile, FailedWriteKeepsOldTargetAndNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / ("flange_atomic_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  WriteTextAtomically(dir / "out.txt", "old");
  EXPECT_THROW(WriteAtomically(dir / "out.txt",
                               [](const fs::path& tmp) {
                                 std::ofstream(tmp) << "half";
                                 throw std::runtime_error("interrupted");
                               }),
               std::runtime_error);
  EXPECT_EQ(ReadTextFile(dir / "out.txt"), "old");
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  EXPECT_EQ(n, 1u);
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingDirectoryAndFileAreInputErrors) {
  EXPECT_THROW(WriteTextAtomically("/nonexistent-dir-flange/x.txt", "x"), InputError);
  EXPECT_THROW(ReadTextFile("/nonexistent-dir-flange/x.txt"), InputError);
}

}  // namespace
}  // namespace flange
