// Tests for sim/src/{mjcf_builder,model,simulation,ball_devices}.cpp: the world's
// physics and devices, in the real MuJoCo.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "petrel/sim/mjcf.h"
#include "petrel/sim/model.h"
#include "petrel/sim/sim_error.h"
#include "petrel/sim/simulation.h"
#include "petrel/sim/state.h"

namespace petrel::sim {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = 3.14159265358979323846;

// One cyan robot at the centre facing +x, the ball 3 m ahead.
WorldSpec OneRobot() {
  WorldSpec spec;
  TeamSpec cyan;
  cyan.name = "cyan";
  cyan.start_poses = {{0.0, 0.0, 0.0}};
  spec.teams = {cyan};
  spec.ball_start = {3.0, 0.0};
  spec.render_support = false;
  return spec;
}

// Wheel set points for a body twist (robot frame).
std::array<double, 3> Wheels(const RobotSpec& r, double vx, double vy, double wz) {
  std::array<double, 3> w{};
  for (int i = 0; i < 3; ++i) {
    const double a = r.wheel_angles_deg[i] * kPi / 180.0;
    w[static_cast<std::size_t>(i)] =
        (-std::sin(a) * vx + std::cos(a) * vy + r.wheel_base * wz) / r.wheel_radius;
  }
  return w;
}

void Simulate(const Model& m, double seconds, State* s) {
  const int n = static_cast<int>(std::lround(seconds / m.timestep()));
  for (int i = 0; i < n; ++i) Step(m, s);
}

double BallSpeed(const BallTruth& b) {
  return std::hypot(b.velocity[0], b.velocity[1]);
}

TEST(ModelTest, MatchHasTwoTeamsOfFive) {
  const auto dut = Model::Create(WorldSpec::Match(5));
  EXPECT_EQ(dut->num_robots(), 10);
  EXPECT_EQ(dut->robot(7).team, "magenta");
  EXPECT_EQ(dut->robot(7).number, 2);
  EXPECT_EQ(dut->FindRobot("magenta", 2), 7);
  EXPECT_EQ(dut->FindRobot("magenta", 5), -1);
  EXPECT_DOUBLE_EQ(dut->timestep(), 0.005);
}

TEST(ModelTest, BrokenMjcfNamesFileAndLine) {
  const std::string broken =
      "<mujoco>\n  <worldbody>\n    <geom type=\"sphere\" size=\"1\">\n"
      "  </worldbody>\n</mujoco>\n";
  EXPECT_THAT([&] { Model::FromMjcf(broken, OneRobot(), "broken.xml"); },
              ::testing::ThrowsMessage<SimError>(
                  ::testing::AllOf(HasSubstr("broken.xml:3:"), HasSubstr("geom"))));
}

TEST(ModelTest, MjcfWithoutTheBallIsRefusedByName) {
  WorldSpec spec = OneRobot();
  std::string mjcf = BuildMjcf(spec);
  const auto at = mjcf.find("<body name=\"ball\"");
  mjcf.replace(at, std::string("<body name=\"ball\"").size(), "<body name=\"bal\"");
  EXPECT_THAT([&] { Model::FromMjcf(mjcf, spec, "w.xml"); },
              ::testing::ThrowsMessage<SimError>(HasSubstr("no body named 'ball'")));
}

TEST(ModelTest, InvalidSpecsAreRefused) {
  WorldSpec spec = WorldSpec::Match(5);
  spec.teams[0].start_poses.push_back({});
  EXPECT_THAT([&] { Model::Create(spec); },
              ::testing::ThrowsMessage<SimError>(HasSubstr("at most 5")));
  spec = OneRobot();
  spec.timestep = 0.0;
  EXPECT_THROW(Model::Create(spec), SimError);
  EXPECT_THROW(WorldSpec::Match(6), SimError);
}

TEST(SimulationTest, DriveTracksWheelCommands) {
  const auto m = Model::Create(OneRobot());
  State s(*m);
  SetWheelVelocities(*m, 0, Wheels(m->spec().robot, 1.0, 0.5, 0.0), &s);
  Simulate(*m, 2.0, &s);
  RobotTruth t = GetRobotTruth(*m, s, 0);
  EXPECT_NEAR(t.velocity.x, 1.0, 0.02);
  EXPECT_NEAR(t.velocity.y, 0.5, 0.02);
  EXPECT_NEAR(t.pose.theta, 0.0, 1e-3);
  // 2 s at the set point minus the force-limited start (1 m/s at 4 m/s^2: 0.125 m).
  EXPECT_NEAR(t.pose.x, 2.0 - 0.125, 0.03);
  SetWheelVelocities(*m, 0, Wheels(m->spec().robot, 0.0, 0.0, 3.0), &s);
  Simulate(*m, 1.0, &s);
  t = GetRobotTruth(*m, s, 0);
  EXPECT_NEAR(t.angular_velocity, 3.0, 0.05);
  EXPECT_NEAR(std::hypot(t.velocity.x, t.velocity.y), 0.0, 0.02);
}

TEST(SimulationTest, BatteriesDrainAtRestAndMoreWithTheDrivesWork) {
  WorldSpec spec = OneRobot();
  spec.teams[0].start_poses = {{0.0, 0.0, 0.0}, {-3.0, 2.0, 0.0}};
  const auto m = Model::Create(spec);
  State s(*m);
  const double start[2] = {ReadBattery(*m, s, 0), ReadBattery(*m, s, 1)};
  for (const double b : start) {
    EXPECT_GE(b, spec.robot.battery_start_min);
    EXPECT_LE(b, 100.0);
  }
  EXPECT_NE(start[0], start[1]);  // drawn per robot
  // Robot 0 drives to and fro, robot 1 stands.
  for (int i = 0; i < 4; ++i) {
    SetWheelVelocities(*m, 0, Wheels(m->spec().robot, i % 2 ? -2.0 : 2.0, 0.0, 1.0), &s);
    Simulate(*m, 1.0, &s);
  }
  const double full_j = spec.robot.battery_capacity_wh * 3600.0;
  const double idle = 100.0 * spec.robot.battery_idle_w * 4.0 / full_j;
  EXPECT_NEAR(start[1] - ReadBattery(*m, s, 1), idle, 0.05 * idle);
  EXPECT_GT(start[0] - ReadBattery(*m, s, 0), 1.5 * idle);
  // The same seed, the same batteries.
  State again(*m);
  EXPECT_EQ(ReadBattery(*m, again, 0), start[0]);
}

TEST(SimulationTest, AccelerationIsForceLimited) {
  const auto m = Model::Create(OneRobot());
  State s(*m);
  SetWheelVelocities(*m, 0, Wheels(m->spec().robot, 3.5, 0.0, 0.0), &s);
  Simulate(*m, 0.25, &s);
  // 4 m/s^2 for 0.25 s: about 1 m/s, not the set point.
  EXPECT_NEAR(GetRobotTruth(*m, s, 0).velocity.x, 1.0, 0.1);
}

TEST(SimulationTest, EncodersCountWheelRotation) {
  const auto m = Model::Create(OneRobot());
  State s(*m);
  const RobotSpec& r = m->spec().robot;
  SetWheelVelocities(*m, 0, Wheels(r, 0.0, 0.0, 2.0), &s);
  Simulate(*m, 1.0, &s);
  const auto ticks = ReadEncoders(*m, s, 0);
  // A pure rotation turns every wheel by yaw * wheel_base / wheel_radius.
  const double yaw = GetRobotTruth(*m, s, 0).pose.theta;
  for (const auto t : ticks) {
    EXPECT_NEAR(t / r.ticks_per_wheel_rad(), yaw * r.wheel_base / r.wheel_radius, 0.05);
  }
  EXPECT_NEAR(r.ticks_per_wheel_rad(), 4.0 * 500 * 21 / (2 * kPi), 1e-9);
}

TEST(SimulationTest, GyroHasBiasAndNoiseOnly) {
  const auto m = Model::Create(OneRobot());
  State s(*m);
  double sum = 0.0, sum2 = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double g = ReadGyro(*m, 0, &s);
    sum += g;
    sum2 += g * g;
  }
  const double mean = sum / n;
  EXPECT_LT(std::abs(mean), 5 * m->spec().robot.gyro_bias_stddev + 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), m->spec().robot.gyro_noise_stddev, 0.002);
}

TEST(SimulationTest, RollingBallSlowsAndStops) {
  const auto m = Model::Create(OneRobot());
  State s(*m);
  PlaceBall(*m, {-6.0, 2.0}, {3.0, 0.0}, &s);
  Simulate(*m, 1.0, &s);
  const BallTruth after1 = GetBallTruth(*m, s);
  EXPECT_LT(BallSpeed(after1), 3.0);
  EXPECT_GT(BallSpeed(after1), 2.0);
  Simulate(*m, 14.0, &s);
  const BallTruth end = GetBallTruth(*m, s);
  EXPECT_LT(BallSpeed(end), 0.02);
  // A 3 m/s pass on carpet rolls on the order of ten metres.
  EXPECT_GT(end.position[0] + 6.0, 6.0);
  EXPECT_LT(end.position[0] + 6.0, 16.0);
  EXPECT_NEAR(end.position[2], m->spec().ball.radius, 0.01);
}

TEST(SimulationTest, KickLaunchesBallScaledByStrength) {
  const auto m = Model::Create(OneRobot());
  State s(*m);
  const double front = m->spec().robot.hold_distance(m->spec().ball.radius);
  PlaceBall(*m, {front, 0.0}, {0.0, 0.0}, &s);
  Step(*m, &s);
  EXPECT_EQ(Kick(*m, 0, 0.5, 0.0, &s), KickResult::kKicked);
  EXPECT_EQ(Kick(*m, 0, 0.5, 0.0, &s), KickResult::kRecharging);
  Step(*m, &s);
  BallTruth b = GetBallTruth(*m, s);
  EXPECT_NEAR(b.velocity[0], 0.5 * m->spec().robot.kick_max_speed, 0.2);
  EXPECT_NEAR(b.velocity[1], 0.0, 0.05);
  // A kick with no ball in front misses.
  Simulate(*m, 1.0, &s);
  EXPECT_EQ(Kick(*m, 0, 1.0, 0.0, &s), KickResult::kMissed);
}

// Two robots face each other with the ball between them, both in their
// kicker zones (a duel): kicked together the changes add, whatever the order
// of the orders, so the lower index does not decide where the ball goes.
TEST(SimulationTest, KicksInOneStepAddUpWhateverTheirOrder) {
  WorldSpec spec = OneRobot();
  const double rb = spec.ball.radius;
  const double gap = 2 * (spec.robot.body_radius + rb + 0.04);
  spec.teams[0].start_poses = {{0.0, 0.0, 0.0}, {gap, 0.0, kPi}};
  const auto m = Model::Create(spec);
  auto duel = [&](const std::vector<KickOrder>& orders) {
    State s(*m);
    PlaceBall(*m, {gap / 2, 0.0}, {0.0, 0.0}, &s);
    Step(*m, &s);
    const std::vector<KickResult> r = KickTogether(*m, orders, &s);
    Step(*m, &s);
    return std::make_pair(r, GetBallTruth(*m, s));
  };
  // Equal kicks cancel, in either order.
  for (const auto& orders : {std::vector<KickOrder>{{0, 0.8, 0.0}, {1, 0.8, 0.0}},
                             std::vector<KickOrder>{{1, 0.8, 0.0}, {0, 0.8, 0.0}}}) {
    const auto [results, ball] = duel(orders);
    EXPECT_EQ(results, (std::vector<KickResult>{KickResult::kKicked, KickResult::kKicked}));
    EXPECT_NEAR(ball.velocity[0], 0.0, 0.05);
  }
  // The stronger kick wins by the difference, in either order.
  const double v = 0.4 * spec.robot.kick_max_speed;
  for (const auto& orders : {std::vector<KickOrder>{{0, 0.9, 0.0}, {1, 0.5, 0.0}},
                             std::vector<KickOrder>{{1, 0.5, 0.0}, {0, 0.9, 0.0}}}) {
    EXPECT_NEAR(duel(orders).second.velocity[0], v, 0.2);
  }
  // One kick alone is Kick(); a robot named twice kicks once.
  const auto [results, ball] = duel({{1, 0.5, 0.0}, {1, 0.5, 0.0}});
  EXPECT_EQ(results, (std::vector<KickResult>{KickResult::kKicked, KickResult::kRecharging}));
  EXPECT_NEAR(ball.velocity[0], -0.5 * spec.robot.kick_max_speed, 0.2);
  State s(*m);
  EXPECT_THROW(KickTogether(*m, {{7, 1.0, 0.0}}, &s), std::out_of_range);
}

// Two engaged drums reach the ball in the same step: the mouth it sits
// better in traps it, not the lower robot index.
TEST(SimulationTest, TwoMouthsAtTheBallTheBetterPlacedTrapsIt) {
  WorldSpec spec = OneRobot();
  const double hold = spec.robot.hold_distance(spec.ball.radius);
  spec.teams[0].start_poses = {{0.0, 0.0, 0.0}, {2 * hold + 0.02, 0.0, kPi}};
  const auto m = Model::Create(spec);
  State s(*m);
  // At robot 1's hold point (0.01 m off robot 0's, the other side).
  PlaceBall(*m, {hold + 0.02, 0.0}, {0.0, 0.0}, &s);
  SetBallHandler(*m, 0, true, 10.0, &s);
  SetBallHandler(*m, 1, true, 10.0, &s);
  Step(*m, &s);
  EXPECT_EQ(GetBallTruth(*m, s).held_by, 1);
}

TEST(SimulationTest, LobLiftsTheBall) {
  const auto m = Model::Create(OneRobot());
  State s(*m);
  const double front = m->spec().robot.hold_distance(m->spec().ball.radius);
  PlaceBall(*m, {front, 0.0}, {0.0, 0.0}, &s);
  Step(*m, &s);
  ASSERT_EQ(Kick(*m, 0, 1.0, 0.6, &s), KickResult::kKicked);
  double max_z = 0.0;
  for (int i = 0; i < 200; ++i) {
    Step(*m, &s);
    max_z = std::max(max_z, GetBallTruth(*m, s).position[2]);
  }
  // v sin(0.6) = 4.5 m/s up: about 1 m high.
  EXPECT_GT(max_z, 0.8);
}

TEST(SimulationTest, HandlerGrabsHoldsAndLosesOnHardTurn) {
  const auto m = Model::Create(OneRobot());
  State s(*m);
  const RobotSpec& r = m->spec().robot;
  PlaceBall(*m, {1.0, 0.0}, {0.0, 0.0}, &s);
  SetBallHandler(*m, 0, true, 10.0, &s);
  SetWheelVelocities(*m, 0, Wheels(r, 0.5, 0.0, 0.0), &s);
  Simulate(*m, 2.0, &s);
  ASSERT_EQ(GetBallTruth(*m, s).held_by, 0);
  // Dribble forward, then a gentle turn: the ball stays.
  SetWheelVelocities(*m, 0, Wheels(r, 1.5, 0.0, 0.0), &s);
  Simulate(*m, 2.0, &s);
  EXPECT_EQ(GetBallTruth(*m, s).held_by, 0);
  SetWheelVelocities(*m, 0, Wheels(r, 0.0, 0.0, 1.5), &s);
  Simulate(*m, 1.0, &s);
  EXPECT_EQ(GetBallTruth(*m, s).held_by, 0);
  const RobotTruth t = GetRobotTruth(*m, s, 0);
  const BallTruth b = GetBallTruth(*m, s);
  const double d = std::hypot(b.position[0] - t.pose.x, b.position[1] - t.pose.y);
  EXPECT_NEAR(d, r.hold_distance(m->spec().ball.radius), 0.03);
  // A hard turn throws it out.
  SetWheelVelocities(*m, 0, Wheels(r, 0.0, 0.0, 15.0), &s);
  Simulate(*m, 1.0, &s);
  EXPECT_EQ(GetBallTruth(*m, s).held_by, -1);
  bool lost = false;
  for (const WorldEvent& e : s.events()) lost |= e.kind == WorldEvent::Kind::kLost;
  EXPECT_TRUE(lost);
}

TEST(SimulationTest, HandlerLosesTheBallWhenARobotRunsIntoIt) {
  WorldSpec spec = OneRobot();
  spec.teams[0].start_poses = {{0.0, 0.0, 0.0}, {0.35, 2.0, -kPi / 2}};
  const auto m = Model::Create(spec);
  State s(*m);
  PlaceBall(*m, {0.5, 0.0}, {0.0, 0.0}, &s);
  SetBallHandler(*m, 0, true, 10.0, &s);
  SetWheelVelocities(*m, 0, Wheels(spec.robot, 0.3, 0.0, 0.0), &s);
  Simulate(*m, 1.0, &s);
  SetWheelVelocities(*m, 0, {0.0, 0.0, 0.0}, &s);
  ASSERT_EQ(GetBallTruth(*m, s).held_by, 0);
  // The other robot drives across the mouth at 2 m/s and knocks the ball out.
  SetWheelVelocities(*m, 1, Wheels(spec.robot, 2.0, 0.0, 0.0), &s);
  Simulate(*m, 2.0, &s);
  EXPECT_NE(GetBallTruth(*m, s).held_by, 0);
}

TEST(SimulationTest, SameSeedSameWorld) {
  const auto m = Model::Create(WorldSpec::Match(5));
  State a(*m), b(*m);
  for (State* s : {&a, &b}) {
    for (int i = 0; i < m->num_robots(); ++i) {
      SetWheelVelocities(*m, i, Wheels(m->spec().robot, 2.0, 0.3 * i, 0.5), s);
    }
    PlaceBall(*m, {0.0, 0.0}, {1.0, -2.0}, s);
    Simulate(*m, 3.0, s);
  }
  for (int i = 0; i < m->num_robots(); ++i) {
    EXPECT_EQ(GetRobotTruth(*m, a, i).pose, GetRobotTruth(*m, b, i).pose);
    EXPECT_EQ(ReadEncoders(*m, a, i), ReadEncoders(*m, b, i));
  }
  EXPECT_EQ(GetBallTruth(*m, a).position, GetBallTruth(*m, b).position);
}

TEST(SimulationTest, RobotsCollideWithEachOtherAndTheBoards) {
  WorldSpec spec = OneRobot();
  spec.teams[0].start_poses = {{0.0, 0.0, 0.0}, {1.5, 0.0, kPi}};
  const auto m = Model::Create(spec);
  State s(*m);
  SetWheelVelocities(*m, 0, Wheels(spec.robot, 1.0, 0.0, 0.0), &s);
  SetWheelVelocities(*m, 1, Wheels(spec.robot, 1.0, 0.0, 0.0), &s);
  Simulate(*m, 2.0, &s);
  const double gap = GetRobotTruth(*m, s, 1).pose.x - GetRobotTruth(*m, s, 0).pose.x;
  EXPECT_GT(gap, 2 * spec.robot.body_radius - 0.02);
  // Drive towards the boards behind our goal line for a long time: stopped there.
  PlaceRobot(*m, 0, {-8.0, 3.0, kPi}, &s);
  Simulate(*m, 5.0, &s);
  const double limit = -(spec.field.half_length() + spec.field.run_off);
  EXPECT_GT(GetRobotTruth(*m, s, 0).pose.x, limit);
  EXPECT_THROW(SetWheelVelocities(*m, 2, {}, &s), std::out_of_range);
}

}  // namespace
}  // namespace petrel::sim
