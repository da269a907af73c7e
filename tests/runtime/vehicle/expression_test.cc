// Tests for runtime/expression: precedence, functions, names and errors.
#include "flange/runtime/vehicle/expression.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

namespace flange::runtime {
namespace {

double Eval(const std::string& e, const std::map<std::string, double>& vars = {}) {
  return EvaluateExpression(e, [&](const std::string& n, double* v) {
    const auto it = vars.find(n);
    if (it == vars.end()) return false;
    *v = it->second;
    return true;
  });
}

TEST(Expression, ArithmeticAndPrecedence) {
  EXPECT_DOUBLE_EQ(Eval("1 + 2 * 3"), 7.0);
  EXPECT_DOUBLE_EQ(Eval("(1 + 2) * 3"), 9.0);
  EXPECT_DOUBLE_EQ(Eval("2 ^ 3 ^ 2"), 512.0);  // right-associative
  EXPECT_DOUBLE_EQ(Eval("-2 ^ 2"), -4.0);
  EXPECT_DOUBLE_EQ(Eval("10 / 4 - 1.5e-1"), 2.35);
  EXPECT_DOUBLE_EQ(Eval("sqrt(16) + max(2, 3) * min(1, -1)"), 1.0);
  EXPECT_DOUBLE_EQ(Eval("pi"), std::numbers::pi);
  EXPECT_DOUBLE_EQ(Eval("m * g / 4", {{"m", 32000.0}}), 32000.0 * 9.81 / 4.0);
}

TEST(Expression, ErrorsSayWhereAndWhat) {
  EXPECT_THROW(Eval("1 +"), std::invalid_argument);
  EXPECT_THROW(Eval("(1 + 2"), std::invalid_argument);
  EXPECT_THROW(Eval("1 / 0"), std::invalid_argument);
  EXPECT_THROW(Eval("sqrt(-1)"), std::invalid_argument);
  EXPECT_THROW(Eval("foo(1)"), std::invalid_argument);
  try {
    Eval("2 * mass");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown name 'mass'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flange::runtime
