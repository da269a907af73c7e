// Tests for rail profiles changing along the track (runtime/rail_tables):
// Vehicle 1's front wheelset over a stretch where both rails change from
// 60E1 to 54E1 (another head, standing in for a worn rail) between
// s = 0 and s = 10 m, the same S1002 wheels on both tables.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "flange/contact/table.h"
#include "flange/formats/error.h"
#include "flange/runtime/vehicle/manchester_vehicle1.h"
#include "flange/runtime/vehicle/vehicle.h"
#include "profiles/contact/fixtures.h"
#include "runtime/runtime_table.h"

namespace flange::runtime {
namespace {

std::filesystem::path Dir() {
  const auto d = std::filesystem::temp_directory_path() / ("flange_rails_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

// the two tables on disk and the rail-tables file joining them, once
const std::filesystem::path& RailsFile() {
  static const std::filesystem::path file = [] {
    contact::TableGrid g;
    g.dalpha_count = 11;
    g.dalpha_max_rad = 0.01;
    WriteContactTable(Dir() / "new.h5", contact::testing::S1002On60E1Table());
    WriteContactTable(Dir() / "worn.h5", contact::BuildContactTable(
                                             contact::testing::Pair("s1002", "54e1", std::atan(1.0 / 40.0)), {}, g));
    const auto p = Dir() / "rails.toml";
    std::ofstream(p) << "[[left]]\ns = 0.0\ntable = \"new.h5\"\n[[left]]\ns = 10.0\ntable = \"worn.h5\"\n"
                        "[[right]]\ns = 0.0\ntable = \"new.h5\"\n[[right]]\ns = 10.0\ntable = \"worn.h5\"\n";
    return p;
  }();
  return file;
}

TEST(RailTables, BlendTheStationsNeighbouringAPlace) {
  const RailTables r = RailTables::Read(RailsFile());
  for (int side : {0, 1}) {
    const RailTables::Here before = r.At(side, -3.0), mid = r.At(side, 2.5), after = r.At(side, 12.0);
    EXPECT_EQ(before.next, nullptr);
    EXPECT_EQ(after.next, nullptr);
    EXPECT_NE(before.table, after.table);
    EXPECT_EQ(mid.table, before.table);
    EXPECT_EQ(mid.next, after.table);
    EXPECT_DOUBLE_EQ(mid.weight, 0.25);
  }
  const std::string mismatch = r.Mismatch(ContactTable(contact::BuildContactTable(
      contact::testing::Pair("cone20", "60e1", std::atan(1.0 / 40.0)), {}, contact::TableGrid{})));
  EXPECT_NE(mismatch.find("has the wheel"), std::string::npos) << mismatch;
}

TEST(RailTables, TheContactMovesContinuouslyAsTheRailChanges) {
  // The front wheelset 3 mm to the left, placed every 0.25 m from s = -2 to
  // 12 m: its left tread contact lies on the 60E1 table's point before the
  // change and on the 54E1 table's after it (to round-off, against
  // vehicles on either table alone), and in between it moves from one to
  // the other in steps no larger than twice the even share of the whole
  // move (the blend is linear in the geometry; the rail's deflection
  // follows it smoothly): no jump where the stations change
  ContactSettings c;
  c.creep_model = CreepModel::kLinearKalker;
  const VehicleModel m = ManchesterVehicle1();
  RunConditions conditions = RunConditions::AtSpeed(30.0, c);
  const double front = m.bodies[static_cast<std::size_t>(m.Wheelsets().front())].position.x();
  const ContactTable& table = testing::S1002On60E1RuntimeTable();
  const ContactTable worn = ContactTable::Load(RailsFile().parent_path() / "worn.h5");
  // one state for every place and table
  std::vector<double> x = VehicleDynamics(m, conditions, table).InitialState();
  x[StateLayout::Index(static_cast<std::size_t>(m.Wheelsets().front()), Coordinate::kY)] += 0.003;
  auto contact_at = [&](double s, const ContactTable& on, bool rails) {
    TrackInput track;
    track.start = s - front;
    if (rails) track.rail_tables = RailTables::Read(RailsFile());
    const VehicleDynamics v(m, conditions, on, track);
    WheelsetContacts w;
    v.Contacts(0.0, x.data(), 0, &w);
    return w[0][0];
  };
  const double y_new = contact_at(-2.0, table, false).y_rail, y_worn = contact_at(-2.0, worn, false).y_rail;
  const double move = y_worn - y_new;
  ASSERT_GT(std::abs(move), 1e-4) << "the two rails put the contact at the same place";
  double last = 0.0;
  for (int i = 0; i <= 56; ++i) {
    const double s = -2.0 + 0.25 * i;
    const ContactResult r = contact_at(s, table, true);
    ASSERT_TRUE(r.active) << s;
    if (s <= 0.0) {
      EXPECT_NEAR(r.y_rail, y_new, 1e-12) << s;
    }
    if (s >= 10.0) {
      EXPECT_NEAR(r.y_rail, y_worn, 1e-12) << s;
    }
    if (i > 0) {
      EXPECT_LE(std::abs(r.y_rail - last), 2.0 * std::abs(move) * 0.25 / 10.0 + 1e-9) << s;
    }
    last = r.y_rail;
  }
  std::printf("rail change: left tread contact on the rail %.2f mm (60E1) to %.2f mm (54E1)\n", 1e3 * y_new,
              1e3 * y_worn);
}

TEST(RailTables, BadFilesAreRefusedNamingTheStation) {
  auto error = [&](const std::string& text) -> std::string {
    RailsFile();
    std::ofstream(Dir() / "bad.toml") << text;
    try {
      RailTables::Read(Dir() / "bad.toml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error("[[left]]\ns = 0.0\ntable = \"new.h5\"\n").find("no [[right]] station"), std::string::npos);
  EXPECT_NE(error("[[left]]\ns = 5.0\ntable = \"new.h5\"\n[[left]]\ns = 1.0\ntable = \"worn.h5\"\n"
                  "[[right]]\ns = 0.0\ntable = \"new.h5\"\n")
                .find("s increasing"),
            std::string::npos);
  EXPECT_NE(
      error("[[left]]\ns = 0.0\ntable = \"gone.h5\"\n[[right]]\ns = 0.0\ntable = \"new.h5\"\n").find("no such file"),
      std::string::npos);
  EXPECT_NE(error("[[left]]\ns = 0.0\ntable = \"new.h5\"\nside = 1\n[[right]]\ns = 0.0\ntable = \"new.h5\"\n")
                .find("unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace flange::runtime
