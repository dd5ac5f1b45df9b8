// The simworld executable as its own process, and a robot in this one talking
// to it only through the bus (DDS on loopback, domain 125): the world's clock,
// the robot's device topics and the ground truth.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "petrel/atlas/dds_devices.h"
#include "petrel/atlas/omni_kinematics.h"

extern char** environ;

namespace petrel::atlas {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

class SimworldProcess {
 public:
  explicit SimworldProcess(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    const std::string exe = std::string(PETREL_BIN_DIR) + "/simworld";
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  }
  ~SimworldProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }

 private:
  pid_t pid_ = -1;
};

TEST(SimworldProcessTest, ServesARobotsDevicesOverTheBus) {
  comms::ParticipantConfig config;
  config.domain_id = 125;
  config.team = "cyan";
  config.robot = 0;
  config.name = "petrel/cyan/0/test";
  auto participant = comms::Participant::Create(config);
  DdsDevices devices(*participant, {});
  SimClockFollower clock(*participant);
  auto truth = participant->CreateReader<comms::GroundTruth>();
  SimworldProcess world({"--per-team", "1", "--camera", "synthetic", "--rtf", "4", "--seconds",
                         "60", "--domain", "125"});

  // Discovery (real time): the world's writers and readers for robot cyan/0.
  ASSERT_TRUE(clock.reader().WaitForWriters(1, seconds(20)));
  ASSERT_TRUE(devices.odometry.reader().WaitForWriters(1, seconds(20)));
  ASSERT_TRUE(devices.detections.reader().WaitForWriters(1, seconds(20)));
  ASSERT_TRUE(devices.motors.writer().WaitForReaders(1, seconds(20)));
  ASSERT_TRUE(truth->WaitForWriters(1, seconds(20)));

  // Drive forward at 1 m/s for 3 s of sim time, following the world's clock.
  const OmniKinematics kinematics;
  const Eigen::Vector3d forward = kinematics.WheelSpeeds({1.0, 0.0, 0.0});
  while (!clock.Update()) ASSERT_TRUE(clock.reader().WaitForData(milliseconds(5000)));
  const wisdom::Time start = clock.clock().Now();
  std::optional<comms::GroundTruth> first;
  std::vector<EncoderSample> encoders;
  int detection_frames = 0, line_points = 0;
  wisdom::Time last = start;
  while (clock.clock().Now() - start < wisdom::Seconds(3.0)) {
    ASSERT_TRUE(clock.reader().WaitForData(milliseconds(5000))) << "the world's clock stopped";
    clock.Update();
    EXPECT_GE(clock.clock().Now(), last);  // never backwards
    last = clock.clock().Now();
    devices.motors.SetWheelVelocities({forward[0], forward[1], forward[2]}, last);
    devices.odometry.ReadEncoders(&encoders);
    if (auto d = devices.detections.Poll()) {
      ++detection_frames;
      for (const wisdom::Detection& x : d->detections) {
        line_points += x.kind == wisdom::DetectionKind::kLinePoint;
      }
    }
    if (auto t = truth->TakeLatest(); t && !first) first = t;
  }
  ASSERT_TRUE(first.has_value());
  ASSERT_TRUE(truth->WaitForData(milliseconds(5000)));
  const auto now = truth->TakeLatest();
  ASSERT_TRUE(now.has_value());
  ASSERT_EQ(now->robots.size(), 2u);
  EXPECT_EQ(now->robots[0].team, "cyan");
  // Cyan's keeper starts at (-8.4, 0) facing +x: it drove about 3 m forward.
  const double moved = now->robots[0].pose.x - first->robots[0].pose.x;
  EXPECT_GT(moved, 2.0);
  EXPECT_LT(moved, 3.5);
  EXPECT_NEAR(now->robots[0].pose.y, 0.0, 0.1);
  // Encoders counted it: the front wheels turn, the back one (180 deg) does not.
  ASSERT_GT(encoders.size(), 50u);
  const auto& e0 = encoders.front().ticks;
  const auto& e1 = encoders.back().ticks;
  EXPECT_GT(std::abs(e1[0] - e0[0]), 10000);
  EXPECT_LT(std::abs(e1[1] - e0[1]), 2000);
  // The synthetic camera: ~30 frames per second with line points.
  EXPECT_GT(detection_frames, 30);
  EXPECT_GT(line_points, 100);
}

}  // namespace
}  // namespace petrel::atlas
