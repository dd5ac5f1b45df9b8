// Tests for services/robot/service/robot_file.cpp: the robot file of a real robot.
#include "service/robot_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "petrel/cortex/diagnostic.h"

namespace petrel::services {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr const char* kGood = R"(team: cyan
robot: 3
team_size: 5
goalkeeper: 1
start_pose: [-3.0, 1.5, 0.25]
control_hz: 40
report_s: 0.5
bus:
  domain: 7
  transport: network
  discovery_server: [coach.local:11811, 192.168.1.10:11812]
  security: pki
devices:
  motor_board: {port: /dev/ttyUSB0, baud: 230400}
  kicker_board: {port: /dev/ttyUSB1}
  gyro: motor_board
  camera:
    source: video/field.avi
    loop: true
    fps: 15
    model: {height_m: 0.75, panels: 4, columns: 2, width_px: 320, height_px: 240}
)";

TEST(RobotFileTest, ReadsEveryKey) {
  const RobotFile dut = ParseRobotFile(kGood, "cyan-3.yaml", "/etc/petrel");
  EXPECT_EQ(dut.team, "cyan");
  EXPECT_EQ(dut.robot, 3);
  EXPECT_EQ(dut.goalkeeper, 1);
  EXPECT_DOUBLE_EQ(dut.start_pose.theta, 0.25);
  EXPECT_DOUBLE_EQ(dut.control_hz, 40.0);
  EXPECT_EQ(dut.bus.domain, 7);
  EXPECT_EQ(dut.bus.team, "cyan");
  EXPECT_EQ(dut.bus.robot, 3);
  EXPECT_EQ(dut.bus.transport, "network");
  EXPECT_EQ(dut.bus.discovery_servers, "coach.local:11811;192.168.1.10:11812");
  EXPECT_EQ(dut.bus.security, "/etc/petrel/pki");  // relative to the file
  EXPECT_EQ(dut.bus.identity, "");                 // the robot's own, robot-cyan-3
  EXPECT_EQ(ToParticipantConfig(dut.bus, "r").security.identity, "robot-cyan-3");
  const std::string named = std::string(kGood).replace(
      std::string(kGood).find("  security: pki"), 15, "  security: /opt/pki\n  identity: tools");
  const RobotFile tools = ParseRobotFile(named, "f.yaml", "/etc");
  EXPECT_EQ(tools.bus.security, "/opt/pki");
  EXPECT_EQ(ToParticipantConfig(tools.bus, "r").security.identity, "tools");
  EXPECT_EQ(dut.motor_board.port, "/dev/ttyUSB0");
  EXPECT_EQ(dut.motor_board.baud, 230400);
  EXPECT_EQ(dut.kicker_board.baud, 115200);
  EXPECT_EQ(dut.camera.source, "/etc/petrel/video/field.avi");  // relative to the file
  EXPECT_TRUE(dut.camera.loop);
  EXPECT_DOUBLE_EQ(dut.camera.fps, 15.0);
  EXPECT_DOUBLE_EQ(dut.camera.model.height, 0.75);
  EXPECT_DOUBLE_EQ(dut.camera.model.pitch_down_deg, 38.0);  // the default
  // A device keeps its path.
  const std::string device =
      std::string(kGood).replace(std::string(kGood).find("video/field.avi"), 15, "/dev/video2");
  EXPECT_EQ(ParseRobotFile(device, "f.yaml", "/etc").camera.source, "/dev/video2");
}

TEST(RobotFileTest, ReadsThePassChoice) {
  EXPECT_EQ(ParseRobotFile(kGood, "f.yaml", "/etc").pass_choice, wisdom::PassChoicePolicy::kModel);
  EXPECT_EQ(ParseRobotFile(kGood, "f.yaml", "/etc").pass_table, "");  // the repository's
  const RobotFile dut = ParseRobotFile(
      std::string(kGood) + "pass_choice: long\npass_table: odds.json\n", "f.yaml", "/etc/petrel");
  EXPECT_EQ(dut.pass_choice, wisdom::PassChoicePolicy::kAlwaysLong);
  EXPECT_EQ(dut.pass_table, "/etc/petrel/odds.json");
  EXPECT_THAT(
      [] { (void)ParseRobotFile(std::string(kGood) + "pass_choice: best\n", "f.yaml", ""); },
      ThrowsMessage<cortex::LoadError>(
          HasSubstr("f.yaml:22: error: pass_choice is 'best' (expected model (the "
                    "GSPN's table), short or long)")));
}

TEST(RobotFileTest, ReadsTheStaticPassReceivers) {
  EXPECT_EQ(ParseRobotFile(kGood, "f.yaml", "/etc").static_pass_receivers, 1);
  EXPECT_EQ(ParseRobotFile(std::string(kGood) + "static_pass_receivers: 2\n", "f.yaml", "/etc")
                .static_pass_receivers,
            2);
  EXPECT_THAT(
      [] { (void)ParseRobotFile(std::string(kGood) + "static_pass_receivers: 3\n", "f.yaml", ""); },
      ThrowsMessage<cortex::LoadError>(
          HasSubstr("f.yaml:22: error: static_pass_receivers is '3' (expected receivers of our "
                    "static pass: 1, or 2 for a fallback receiver, an integer in 1..2)")));
}

TEST(RobotFileTest, RefusesEveryProblemWithItsLine) {
  const std::string bad = R"(team: cyan
robot: 300
start_pose: [1, 2]
colour: blue
bus:
  transport: carrier-pigeon
  discovery_server: coach.local
devices:
  motor_board: {port: /dev/ttyUSB0, baud: fast}
  kicker_board: {baud: 115200}
  gyro: imu
  camera: {source: /dev/video0, fps: -1, lens: fisheye}
)";
  EXPECT_THAT(
      [&] { (void)ParseRobotFile(bad, "cyan-3.yaml", ""); },
      ThrowsMessage<cortex::LoadError>(AllOf(
          HasSubstr("cyan-3.yaml:2: error: robot is '300' (expected this robot's number in its "
                    "team, an integer in 0..255)"),
          HasSubstr("cyan-3.yaml:3: error: start_pose is a list (expected [x, y, theta]"),
          HasSubstr("cyan-3.yaml:4: error: unknown key 'colour' in the robot file"),
          HasSubstr("cyan-3.yaml:6: error: transport is 'carrier-pigeon'"),
          HasSubstr("cyan-3.yaml:7: error: discovery_server 'coach.local' (expected host:port"),
          HasSubstr("cyan-3.yaml:9: error: baud is 'fast'"),
          HasSubstr("cyan-3.yaml:10: error: kicker_board has no port"),
          HasSubstr("cyan-3.yaml:11: error: gyro is 'imu' (expected motor_board"),
          HasSubstr("cyan-3.yaml:12: error: fps is '-1'"),
          HasSubstr("cyan-3.yaml:12: error: unknown key 'lens' in camera"))));
}

// Robots are numbered 0..team_size-1 on the bus (a teammate's samples with
// another number are dropped): a file that numbers its robots from 1 is
// refused at the number, not found out on the field.
TEST(RobotFileTest, ARobotOrKeeperNumberOutsideTheTeamIsRefused) {
  const std::string bad = R"(team: cyan
robot: 5
team_size: 5
goalkeeper: 5
start_pose: [1, 2, 0]
devices: {motor_board: {port: /dev/ttyUSB0}, kicker_board: {port: /dev/ttyUSB1}, gyro: motor_board,
          camera: {source: /dev/video0}}
)";
  EXPECT_THAT([&] { (void)ParseRobotFile(bad, "cyan-5.yaml", ""); },
              ThrowsMessage<cortex::LoadError>(AllOf(
                  HasSubstr("cyan-5.yaml:2: error: robot is 5 in a team of 5 (expected a number "
                            "in 0..4 (robots are numbered from 0; team_size counts them))"),
                  HasSubstr("cyan-5.yaml:4: error: goalkeeper is 5 in a team of 5 (expected a "
                            "robot number in 0..4, or -1 for none)"))));
}

TEST(RobotFileTest, NamesWhatIsMissingAndMalformedYaml) {
  EXPECT_THAT([] { (void)ParseRobotFile("team: cyan\n", "f.yaml", ""); },
              ThrowsMessage<cortex::LoadError>(AllOf(HasSubstr("the robot file has no robot"),
                                                     HasSubstr("has no start_pose"),
                                                     HasSubstr("devices is not a mapping"))));
  EXPECT_THAT([] { (void)ParseRobotFile("team: [cyan\n", "f.yaml", ""); },
              ThrowsMessage<cortex::LoadError>(HasSubstr("f.yaml:2: error: malformed YAML")));
  EXPECT_THAT([] { (void)ReadRobotFile("/nonexistent/robot.yaml"); },
              ThrowsMessage<cortex::LoadError>(
                  HasSubstr("/nonexistent/robot.yaml: error: cannot read the robot file")));
}

// Found by tests/fuzz (fuzz_robot_file): an empty file was reported at line 0;
// a key that is not a string (as the manifest's fuzzing found) escaped as
// yaml-cpp's exception.
TEST(RobotFileTest, AnEmptyFileIsReportedAtLineOne) {
  EXPECT_THAT([] { (void)ParseRobotFile("", "f.yaml", ""); },
              ThrowsMessage<cortex::LoadError>(HasSubstr("f.yaml:1: error:")));
  EXPECT_THAT([] { (void)ParseRobotFile("[a]: b\n", "f.yaml", ""); },
              ThrowsMessage<cortex::LoadError>(HasSubstr("f.yaml:1: error: a key in")));
}

// Every example file of deploy/robots is a valid robot file.
TEST(RobotFileTest, TheDeployedExamplesRead) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(PETREL_SOURCE_DIR) + "/deploy/robots")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const RobotFile f = ReadRobotFile(entry.path().string());
    EXPECT_EQ(entry.path().stem().string(), f.team + "-" + std::to_string(f.robot));
    ++files;
  }
  EXPECT_GE(files, 5);
}

}  // namespace
}  // namespace petrel::services
