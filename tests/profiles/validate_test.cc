// Tests for profiles/validate.
#include "flange/profiles/validate.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flange/formats/error.h"

namespace flange {
namespace {

std::string Why(const std::vector<double>& y, const std::vector<double>& z) {
  try {
    ValidateProfilePoints(y, z, "w.prf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Validate, NamesThePointAndTheProblem) {
  EXPECT_EQ(Why({0, 1, 2, 3}, {0, 0, 0, 0}), "");
  EXPECT_NE(Why({0, 1, NAN, 3}, {0, 0, 0, 0}).find("w.prf:point 3: non-finite"), std::string::npos);
  EXPECT_NE(Why({0, 1, 1, 3}, {0, 0, 0, 0}).find("w.prf:point 3: duplicate y = 1"), std::string::npos);
  EXPECT_NE(Why({0, 2, 1, 3}, {0, 0, 0, 0}).find("w.prf:point 3: y = 1 after 2"), std::string::npos);
  EXPECT_NE(Why({0, 1}, {0, 0}).find("expected at least 4"), std::string::npos);
  EXPECT_NE(Why({0, 1, 2, 3, 4}, {0, 0, 3, 0, 0}).find("w.prf:point 3: spike of"), std::string::npos);
}

TEST(Validate, SteepSmoothFlankIsNotASpike) {
  // a 1:20 rail flank sampled every 0.5 mm of arc length
  std::vector<double> y, z;
  for (int i = 0; i < 50; ++i) {
    y.push_back(36.0 + 0.025 * i);
    z.push_back(-14.0 - 0.5 * i);
  }
  EXPECT_EQ(Why(y, z), "");
}

}  // namespace
}  // namespace flange
