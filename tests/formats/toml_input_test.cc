// Tests for formats/toml_input: the strict TOML layer every input file is
// read through. Each refusal is one InputError line naming the file, the
// line and the key's full name.
#include "flange/formats/toml_input.h"

#include <gtest/gtest.h>

#include "flange/formats/error.h"

namespace flange::toml_input {
namespace {

// the error message reading `text` with `read`, or "" when it reads
template <class F>
std::string ErrorOf(const std::string& text, F read) {
  try {
    Document doc("in.toml", text);
    Table root = doc.Root();
    read(root);
    root.Done();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool Says(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

TEST(TomlInput, NumbersAreFiniteAndInRange) {
  auto speed = [](Table& r) { (void)r.Section("run").NumberIn("speed", 1.0, 0.0, 200.0); };
  EXPECT_EQ(ErrorOf("[run]\nspeed = 20\n", speed), "");
  EXPECT_EQ(ErrorOf("[run]\nspeed = 2.5e1\n", speed), "");
  EXPECT_EQ(ErrorOf("[run]\nspeed = nan\n", speed), "in.toml:line 2: run.speed must be a finite number, got nan");
  EXPECT_TRUE(Says(ErrorOf("[run]\nspeed = inf\n", speed), "run.speed must be a finite number"));
  EXPECT_EQ(ErrorOf("[run]\nspeed = 1e9\n", speed), "in.toml:line 2: run.speed must be in [0, 200], got 1e+09");
  EXPECT_EQ(ErrorOf("[run]\nspeed = \"fast\"\n", speed), "in.toml:line 2: run.speed must be a number, got a string");
  EXPECT_TRUE(Says(ErrorOf("[run]\nspeed = [1]\n", speed), "run.speed must be a number, got an array"));
}

TEST(TomlInput, IntegersBooleansAndChoicesAreStrict) {
  auto passes = [](Table& r) { (void)r.Integer("passes", 4, 1, 64); };
  EXPECT_EQ(ErrorOf("passes = 8\n", passes), "");
  EXPECT_EQ(ErrorOf("passes = 8.0\n", passes), "in.toml:line 1: passes must be an integer, got a number");
  EXPECT_EQ(ErrorOf("passes = \"8\"\n", passes), "in.toml:line 1: passes must be an integer, got a string");
  EXPECT_EQ(ErrorOf("passes = 0\n", passes), "in.toml:line 1: passes must be in 1 .. 64, got 0");
  // a quoted "true" is not true: it was read as false by a lax reader
  auto flag = [](Table& r) { (void)r.Bool("wheelset", false); };
  EXPECT_EQ(ErrorOf("wheelset = true\n", flag), "");
  EXPECT_EQ(ErrorOf("wheelset = \"true\"\n", flag),
            "in.toml:line 1: wheelset must be true or false (unquoted), got a string");
  EXPECT_TRUE(Says(ErrorOf("wheelset = 1\n", flag), "must be true or false"));
  auto mode = [](Table& r) { (void)r.Choice("mode", "a", {"a", "b"}); };
  EXPECT_EQ(ErrorOf("mode = \"c\"\n", mode), "in.toml:line 1: mode: expected one of a, b, got 'c'");
  enum class E { kA, kB };
  auto e = [](Table& r) { EXPECT_EQ(r.Enum("e", E::kA, {{"a", E::kA}, {"b", E::kB}}), E::kB); };
  EXPECT_EQ(ErrorOf("e = \"b\"\n", e), "");
}

TEST(TomlInput, SectionsOfTheWrongShapeAreRefused) {
  auto run = [](Table& r) { (void)r.Section("run").Number("speed", 1.0); };
  EXPECT_EQ(ErrorOf("[[run]]\nspeed = 3\n", run), "in.toml:line 1: run must be a table [run], got an array");
  EXPECT_TRUE(Says(ErrorOf("run = 5\n", run), "run must be a table [run], got an integer"));
  auto elements = [](Table& r) { (void)r.Sections("element"); };
  EXPECT_EQ(ErrorOf("[[element]]\n[[element]]\n", elements), "");
  EXPECT_EQ(ErrorOf("element = 5\n", elements),
            "in.toml:line 1: element must be a list of tables [[element]], got an integer");
  EXPECT_TRUE(Says(ErrorOf("element = [1, 2]\n", elements),
                   "element must be a list of tables [[element]], but holds an integer"));
  EXPECT_TRUE(Says(ErrorOf("[element]\n", elements), "element must be a list of tables"));
}

TEST(TomlInput, UnknownKeysAndSectionsAreNamed) {
  auto curve = [](Table& r) {
    Table c = r.Section("curve");
    (void)c.Number("cant", 0.0);
    (void)c.Number("radius", 0.0);
    c.Done();
  };
  // a misspelt key was read as cant 0 by a lax reader
  EXPECT_EQ(ErrorOf("[curve]\nradius = 600\ncnat = 0.1\n", curve),
            "in.toml:line 3: unknown key curve.cnat; did you mean curve.cant? (known: cant, radius)");
  // nothing close enough: no guess
  EXPECT_EQ(ErrorOf("[wagon]\nx = 1\n", curve), "in.toml:line 1: unknown section [wagon] (known: curve)");
}

// a value or key a --set override gave is named as the command line's, not
// as the line of its section in the file
TEST(TomlInput, OverridesAreNamedAsTheCommandLine) {
  auto read = [](const std::vector<std::string>& sets, auto body) -> std::string {
    try {
      Document doc("in.toml", "[run]\nspeed = 30\n");
      (void)ApplyOverrides(&doc, sets);
      Table root = doc.Root();
      Table run = root.Section("run");
      body(run);
      run.Done();
      root.Done();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  auto speed = [](Table& r) { (void)r.NumberIn("speed", 1.0, 0.0, 200.0); };
  EXPECT_EQ(read({"run.speed=abc"}, speed), "<command line>:--set run.speed: run.speed must be a number, got a string");
  EXPECT_EQ(read({"run.sped=3"}, speed),
            "<command line>:--set run.sped: unknown key run.sped; did you mean run.speed? (known: speed)");
  // the file's own value still names its line
  EXPECT_EQ(read({}, [](Table& r) { (void)r.NumberIn("speed", 1.0, 0.0, 10.0); }).substr(0, 15), "in.toml:line 2:");
  // a warning's place is the same
  EXPECT_EQ(read({"run.speed=160"},
                 [](Table& r) {
                   (void)r.NumberIn("speed", 1.0, 0.0, 200.0);
                   throw InputError(r.Place("speed"));
                 }),
            "<command line>: --set run.speed");
}

TEST(TomlInput, ArraysAndRowsAreChecked) {
  auto point = [](Table& r) {
    const auto p = r.Triple("point");
    ASSERT_TRUE(p);
    EXPECT_EQ((*p)[2], 3.0);
  };
  EXPECT_EQ(ErrorOf("point = [1, 2, 3]\n", point), "");
  EXPECT_TRUE(Says(ErrorOf("point = [1, 2]\n", point), "point must be [x, y, z]"));
  EXPECT_TRUE(Says(ErrorOf("point = [1, nan, 3]\n", point), "three finite numbers"));
  auto rows = [](Table& r) { (void)r.Rows("xy", 2); };
  EXPECT_EQ(ErrorOf("xy = [[0, 1], [2, 3]]\n", rows), "");
  EXPECT_TRUE(Says(ErrorOf("xy = [[0, 1], [2]]\n", rows), "xy[1] must hold 2 finite numbers"));
  EXPECT_TRUE(Says(ErrorOf("xy = [[0, 1], [\"a\", 3]]\n", rows), "xy[1] must hold 2 finite numbers"));
  auto numbers = [](Table& r) { (void)r.Numbers("f", 2); };
  EXPECT_TRUE(Says(ErrorOf("f = [1]\n", numbers), "f needs at least 2 values, got 1"));
  EXPECT_TRUE(Says(ErrorOf("f = [1, \"x\"]\n", numbers), "f[1] must be a finite number, got a string"));
}

TEST(TomlInput, SyntaxErrorsNameTheLine) {
  EXPECT_TRUE(Says(ErrorOf("a = 1\nb = \n", [](Table&) {}), "in.toml:line 2:"));
}

TEST(TomlInput, OverridesKeepIntegersAndRefuseMalformedOnes) {
  Document doc("in.toml", "[run]\nspeed = 3\n");
  const auto keys =
      ApplyOverrides(&doc, {"run.speed=5", "solver.every=20", "run.point=[0, 0, 2]", "run.mode=rest", "run.on=true"});
  EXPECT_EQ(keys.size(), 5u);
  Table run = doc.Root().Section("run");
  EXPECT_EQ(run.Number("speed"), 5.0);
  EXPECT_EQ(run.String("mode", ""), "rest");
  EXPECT_TRUE(run.Bool("on", false));
  EXPECT_EQ((*run.Triple("point"))[2], 2.0);
  EXPECT_EQ(doc.Root().Section("solver").Integer("every", 0), 20);
  Document other("in.toml", "[[coupler]]\nname = \"a\"\n");
  for (const char* bad : {"run", "run.=3", ".x=1", "coupler.name=b", "run.p=[1,"}) {
    try {
      ApplyOverrides(&other, {bad});
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_TRUE(Says(e.what(), "<command line>")) << e.what();
    }
  }
}

}  // namespace
}  // namespace flange::toml_input
