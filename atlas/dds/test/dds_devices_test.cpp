// Tests for atlas/src/dds_devices.cpp over real DDS on loopback (domain 101).
#include "petrel/atlas/dds_devices.h"

#include <gtest/gtest.h>

#include <chrono>

namespace petrel::atlas {
namespace {

using std::chrono::seconds;

// Each test its own domain: ctest may run them in parallel.
std::unique_ptr<comms::Participant> Make(int domain, int robot, const std::string& name) {
  comms::ParticipantConfig c;
  c.domain_id = domain;
  c.team = "cyan";
  c.robot = robot;
  c.name = name;
  c.transport = comms::Transport::kLoopback;
  return comms::Participant::Create(c);
}

TEST(DdsDevicesTest, CommandsOutSensorsIn) {
  auto world = Make(101, 0, "world");
  auto robot = Make(101, 3, "robot3");
  DdsDevices dut(*robot, {});  // the robot's own partition: cyan/3
  auto wheels_in = world->CreateReader<wisdom::WheelVelocityCommand>({"cyan", 3});
  auto kick_in = world->CreateReader<wisdom::KickerCommand>({"cyan", 3});
  auto handler_in = world->CreateReader<wisdom::BallHandlerCommand>({"cyan", 3});
  auto odometry_out = world->CreateWriter<wisdom::OdometryReading>({"cyan", 3});
  auto det_out = world->CreateWriter<wisdom::CameraDetections>({"cyan", 3});
  auto other_robot = world->CreateWriter<wisdom::OdometryReading>({"cyan", 4});
  ASSERT_TRUE(dut.motors.writer().WaitForReaders(1, seconds(10)));
  ASSERT_TRUE(odometry_out->WaitForReaders(1, seconds(10)));
  ASSERT_TRUE(det_out->WaitForReaders(1, seconds(10)));
  ASSERT_TRUE(dut.kicker.writer().WaitForReaders(1, seconds(10)));
  ASSERT_TRUE(dut.ball_handler.writer().WaitForReaders(1, seconds(10)));
  ASSERT_TRUE(kick_in->WaitForWriters(1, seconds(10)));
  ASSERT_TRUE(handler_in->WaitForWriters(1, seconds(10)));

  dut.motors.SetWheelVelocities({1.0, 2.0, 3.0}, wisdom::Seconds(1.5));
  ASSERT_TRUE(wheels_in->WaitForData(std::chrono::milliseconds(2000)));
  const auto w = wheels_in->TakeLatest();
  ASSERT_TRUE(w);
  EXPECT_EQ(w->wheel_rad_s, (std::array<double, 3>{1.0, 2.0, 3.0}));
  EXPECT_EQ(w->stamp, wisdom::Seconds(1.5));

  dut.kicker.Kick(0.4, 0.1, wisdom::Seconds(2.0));
  ASSERT_TRUE(kick_in->WaitForData(std::chrono::milliseconds(2000)));
  EXPECT_DOUBLE_EQ(kick_in->TakeLatest()->strength, 0.4);
  EXPECT_THROW(dut.kicker.Kick(2.0, 0.0, {}), std::invalid_argument);

  dut.ball_handler.SetBallHandler(true, 10.0, wisdom::Seconds(2.0));
  dut.ball_handler.SetBallHandler(true, 10.0, wisdom::Seconds(2.1));  // unchanged: not sent
  ASSERT_TRUE(handler_in->WaitForData(std::chrono::milliseconds(2000)));
  std::vector<wisdom::BallHandlerCommand> hs;
  handler_in->Take(&hs);
  ASSERT_EQ(hs.size(), 1u);
  EXPECT_TRUE(hs[0].engaged);

  wisdom::OdometryReading t;
  t.stamp = wisdom::Seconds(3.0);
  t.ticks = {10, 20, 30};
  t.gyro_rad_s = 0.25;
  t.battery_percent = 91.5;
  odometry_out->Write(t);
  wisdom::OdometryReading foreign = t;
  foreign.ticks = {-1, -1, -1};
  other_robot->Write(foreign);  // robot 4's: never seen here
  wisdom::CameraDetections d;
  d.stamp = wisdom::Seconds(3.0);
  d.detections.push_back({wisdom::DetectionKind::kBall, 2.0, 0.1, 1.0});
  det_out->Write(d);
  ASSERT_TRUE(dut.odometry.reader().WaitForData(std::chrono::milliseconds(2000)));
  ASSERT_TRUE(dut.detections.reader().WaitForData(std::chrono::milliseconds(2000)));
  EXPECT_EQ(dut.odometry.BatteryLevel(), wisdom::kBatteryUnknown);  // none read yet
  std::vector<EncoderSample> enc;
  EXPECT_EQ(dut.odometry.ReadEncoders(&enc), 1u);
  EXPECT_EQ(enc[0].ticks, (std::array<std::int64_t, 3>{10, 20, 30}));
  std::vector<GyroSample> gyro;
  EXPECT_EQ(dut.odometry.ReadGyro(&gyro), 1u);
  EXPECT_DOUBLE_EQ(gyro[0].rate_rad_s, 0.25);
  EXPECT_DOUBLE_EQ(dut.odometry.BatteryLevel(), 91.5);  // carried with the odometry
  const auto seen = dut.detections.Poll();
  ASSERT_TRUE(seen);
  EXPECT_EQ(seen->detections.size(), 1u);
  EXPECT_FALSE(dut.detections.Poll().has_value());
}

TEST(SimClockFollowerTest, FollowsTheWorldsClock) {
  auto world = Make(102, 0, "world");
  auto robot = Make(102, 1, "robot1");
  SimClockFollower dut(*robot);
  auto clock_out = world->CreateWriter<comms::SimClockTick>();
  ASSERT_TRUE(clock_out->WaitForReaders(1, seconds(10)));
  // A reliable reader takes samples only from writers it has matched.
  ASSERT_TRUE(dut.reader().WaitForWriters(1, seconds(10)));
  EXPECT_FALSE(dut.Update());
  for (int i = 1; i <= 3; ++i) {
    comms::SimClockTick tick;
    tick.step = static_cast<std::uint64_t>(i);
    tick.sim_time = wisdom::Seconds(0.01 * i);
    clock_out->Write(tick);
  }
  // Fast DDS delivers to a reader of the same process synchronously on Write.
  EXPECT_TRUE(dut.Update());
  EXPECT_EQ(dut.last_tick().step, 3u);
  EXPECT_EQ(dut.clock().Now(), wisdom::Seconds(0.03));
}

}  // namespace
}  // namespace petrel::atlas
