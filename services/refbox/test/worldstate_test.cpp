// Unit tests of the worldstate uplink's builder (refbox/worldstate.h).
#include "petrel/refbox/worldstate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace petrel::refbox {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;

UplinkRobot Robot(int number, milliseconds age) {
  UplinkRobot r;
  r.info.team = "cyan";
  r.info.robot = number;
  r.info.stamp = wisdom::Seconds(10.0);
  r.info.pose = {1.0 * number, 2.0, 0.5};
  r.info.target_pose = r.info.pose;
  r.info.role = "RoleSupporter";
  r.age = age;
  return r;
}

TEST(WorldStateTest, AnEmptyTeamIsStillAValidObject) {
  const json j = BuildWorldState("cyan", {});
  EXPECT_EQ(j["type"], "worldstate");
  EXPECT_EQ(j["teamName"], "cyan");
  EXPECT_EQ(j["intention"], "");
  EXPECT_TRUE(j["robots"].empty() && j["balls"].empty() && j["obstacles"].empty());
  EXPECT_EQ(j["ageMs"], 0);
}

TEST(WorldStateTest, OldRobotsAreLeftOutAndTheRestSortedByNumber) {
  const json j = BuildWorldState("cyan", {Robot(4, milliseconds(20)), Robot(2, milliseconds(1001)),
                                          Robot(1, milliseconds(990))});
  ASSERT_EQ(j["robots"].size(), 2u);
  EXPECT_EQ(j["robots"][0]["id"], 1);
  EXPECT_EQ(j["robots"][1]["id"], 4);
  EXPECT_EQ(j["ageMs"], 990);
  EXPECT_EQ(j["intention"], "RoleSupporter");  // distinct roles
}

TEST(WorldStateTest, UnknownBatteryIsLeftOutAndNonFiniteValuesBecomeNull) {
  UplinkRobot r = Robot(1, milliseconds(0));
  r.info.battery_level = wisdom::kBatteryUnknown;
  r.info.pose.x = std::numeric_limits<double>::quiet_NaN();
  r.info.obstacles = {{{std::numeric_limits<double>::infinity(), 0.0}, {}, 0.25, 0.5},
                      {{5.0, 5.0}, {}, 0.25, 0.5}};
  const json j = BuildWorldState("cyan", {r});
  EXPECT_FALSE(j["robots"][0].contains("batteryLevel"));
  EXPECT_TRUE(j["robots"][0]["pose"][0].is_null());  // the schema allows null there
  ASSERT_EQ(j["obstacles"].size(), 1u);              // radius/confidence must be numbers
  EXPECT_EQ(j["obstacles"][0]["position"], json({5.0, 5.0}));
  r.info.battery_level = 55.5;
  EXPECT_EQ(BuildWorldState("cyan", {r})["robots"][0]["batteryLevel"], 55.5);
}

TEST(WorldStateTest, BallsAreFusedAndTeammatesAreNoObstacles) {
  UplinkRobot a = Robot(1, milliseconds(0)), b = Robot(2, milliseconds(0));
  a.info.ball = {true, {3.0, 1.0}, {}, 0.8, milliseconds(0)};
  b.info.ball = {true, {3.1, 1.0}, {}, 0.8, milliseconds(0)};
  // a sees b (at its pose) and an opponent; b sees the same opponent, closer to
  // certain: one obstacle, the more confident.
  a.info.obstacles = {{b.info.pose.position(), {}, 0.25, 0.9}, {{6.0, 0.0}, {}, 0.25, 0.4}};
  b.info.obstacles = {{{6.2, 0.1}, {}, 0.25, 0.7}};
  const json j = BuildWorldState("cyan", {a, b});
  ASSERT_EQ(j["balls"].size(), 1u);
  EXPECT_NEAR(j["balls"][0]["position"][0].get<double>(), 3.05, 1e-9);
  EXPECT_GT(j["balls"][0]["confidence"].get<double>(), 0.0);
  ASSERT_EQ(j["obstacles"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["obstacles"][0]["confidence"].get<double>(), 0.7);
}

TEST(WorldStateTest, TheFrameEndsWithNulAndSurvivesBytesThatAreNotUtf8) {
  UplinkRobot r = Robot(1, milliseconds(0));
  r.info.role = "Role\xff";
  const std::string frame = FormatWorldStateFrame("cy\xc3", {r});
  ASSERT_EQ(frame.back(), '\0');
  const json j = json::parse(frame.substr(0, frame.size() - 1));
  EXPECT_EQ(j["teamName"], "cy\xef\xbf\xbd");  // U+FFFD
}

}  // namespace
}  // namespace petrel::refbox
