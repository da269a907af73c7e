// Fuzz-style robustness of the track layout reader: the shipped layout and
// one of every section type, malformed in every way tests/toml_mutations.h
// knows, must either read and build (ReadLayoutFile, BuildTrack) or be
// refused in one line (InputError, or std::invalid_argument for a geometry
// that cannot be built, both exit code 2 in `flange track`): never crash,
// hang or throw anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <typeinfo>

#include "../toml_mutations.h"
#include "flange/formats/atomic_file.h"
#include "flange/formats/error.h"
#include "flange/tracks/geometry.h"
#include "flange/tracks/layout_file.h"

namespace flange::tracks {
namespace {

const char* kEverySection = R"(name = "every section"
step = 0.5
rail_distance = 1.5
[[horizontal]]
type = "tangent"
length = 50
friction = 0.3
[[horizontal]]
type = "curve"
side = "left"
radius = 600
entry = 60
steady = 100
exit = 60
cant = 0.1
widening = "auto"
transition = "cubic"
friction = { outer = 0.3, inner = 0.25, flange = 0.2 }
[[horizontal]]
type = "switch"
preset = "r65-1/11"
facing = true
[[horizontal]]
type = "points"
xy = [[0, 0], [10, 0.1], [20, 0.4], [30, 0.9]]
cant = [[0, 0, 0], [30, 0.05, 0]]
[[vertical]]
type = "slope"
length = 100
grade_ppt = 10
radius = 2000
)";

TEST(LayoutFuzz, ShippedAndEverySectionMalformed) {
  const auto dir = std::filesystem::temp_directory_path() / ("flange_layout_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::vector<std::string> bases = {
      ReadTextFile(std::filesystem::path(FLANGE_SOURCE_DIR) / "tracks/data/samples/curve_600.toml"), kEverySection};
  int built = 0, refused = 0;
  for (const std::string& base : bases)
    for (const std::string& m : flange::testing::TomlMutations(base, 3)) {
      const auto file = dir / "layout.toml";
      std::ofstream(file, std::ios::trunc) << m;
      try {
        (void)BuildTrack(ReadLayoutFile(file));
        ++built;
      } catch (const InputError& e) {
        ++refused;
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      } catch (const std::invalid_argument&) {
        ++refused;
      } catch (const std::exception& e) {
        ADD_FAILURE() << typeid(e).name() << ": " << e.what() << "\n" << m;
      }
    }
  EXPECT_GT(built, 20);
  EXPECT_GT(refused, 400);
}

}  // namespace
}  // namespace flange::tracks
