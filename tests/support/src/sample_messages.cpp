#include "petrel/testing/sample_messages.h"

namespace petrel::testing {

using wisdom::Time;

wisdom::WorldInfo SampleWorldInfo(const std::string& team, int robot, int seed) {
  const double s = seed;
  wisdom::WorldInfo w;
  w.team = team;
  w.robot = robot;
  w.sequence = 1000 + seed;
  w.stamp = Time(123456789 + seed);
  w.pose = {1.5 + robot, -2.25 + s, 0.75};
  for (int i = 0; i < 9; ++i) w.pose_covariance[i] = 0.01 * (i + 1) + s;
  w.velocity = {0.5, -0.25 * s};
  w.angular_velocity = -1.25;
  w.target_pose = {-1.0 + robot, 2.5, -0.5 * s};
  w.battery_level = 87.5 - s;
  w.motors_on = true;
  w.running = true;
  w.kicker_operational = true;
  w.has_ball = seed % 2 == 1;
  w.is_goalkeeper = robot == 1;
  w.ball = {true, {3.0, 1.0 + s}, {-0.5, 0.25}, 0.875, std::chrono::milliseconds(40)};
  for (int i = 0; i < 3 + seed % 3; ++i) {
    w.obstacles.push_back({{1.0 * i, -1.0 * i}, {0.1 * i, 0.2}, 0.26, 0.5 + 0.1 * i});
  }
  w.role = "RoleAttacker";
  w.behavior = "BehaviorBaseAttack";
  w.sync.set(wisdom::SyncFlag::kReady2Receive);
  w.sync.set(wisdom::SyncFlag::kDoingLongPass);
  w.sync = wisdom::SyncFlags(w.sync.bits() | (1u << 20));  // a flag beyond the known ones
  w.custom_flags = {"FormationWide", "PressHigh"};
  if (seed % 2 == 1) {  // odd seeds: a chosen pass; even: none yet
    w.pass_outlook.valid = true;
    w.pass_outlook.choice = wisdom::RelationalBehavior::kLongPass;
    w.pass_outlook.p_short = 0.25;
    w.pass_outlook.p_long = 0.3125;
    w.pass_outlook.taker_cell = 3;
    w.pass_outlook.receiver_cell = 4;
    w.pass_outlook.receiver = robot + 1;
    w.pass_outlook.at = wisdom::Seconds(90.0 + seed);
  }
  return w;
}

template <>
wisdom::WorldInfo Sample<wisdom::WorldInfo>(int seed) {
  return SampleWorldInfo("ping", 1, seed);
}

template <>
wisdom::CommitmentMessage Sample<wisdom::CommitmentMessage>(int seed) {
  wisdom::CommitmentMessage m;
  m.team = "ping";
  m.sender = 1;
  m.addressee = 3;
  m.kind = wisdom::CommitmentKind::kConfirm;
  m.behavior = wisdom::RelationalBehavior::kCustom;
  m.custom_behavior = "GiveAndGo";
  m.attempt = 77 + seed;
  m.requester = 1;
  m.partner_rank = 1;
  m.sequence = 5 + seed;
  m.stamp = Time(987654321 + seed);
  return m;
}

template <>
wisdom::RefereeCommand Sample<wisdom::RefereeCommand>(int seed) {
  wisdom::RefereeCommand r;
  r.command = wisdom::RefereeCommandKind::kSubstitution;
  r.target_team = "cyan";
  r.robot = 4;
  r.sequence = 42 + seed;
  r.stamp = Time(55555 + seed);
  return r;
}

template <>
wisdom::WheelVelocityCommand Sample<wisdom::WheelVelocityCommand>(int seed) {
  return {10u + static_cast<unsigned>(seed), Time(1000 + seed), {1.5, -2.5, 3.25 * seed}};
}

template <>
wisdom::KickerCommand Sample<wisdom::KickerCommand>(int seed) {
  return {11u + static_cast<unsigned>(seed), Time(2000 + seed), 0.625, 0.125 * seed};
}

template <>
wisdom::BallHandlerCommand Sample<wisdom::BallHandlerCommand>(int seed) {
  return {12u + static_cast<unsigned>(seed), Time(3000 + seed), true, 12.5 * seed};
}

template <>
wisdom::OdometryReading Sample<wisdom::OdometryReading>(int seed) {
  return {13u + static_cast<unsigned>(seed),
          Time(4000 + seed),
          {1000, -2000, 3000000000LL * seed},
          -0.375 * seed,
          95.5 - seed};
}

template <>
wisdom::CameraFrame Sample<wisdom::CameraFrame>(int seed) {
  // A full VGA frame: large enough to need fragmentation and a big SHM segment.
  wisdom::CameraFrame f;
  f.sequence = 15 + seed;
  f.stamp = Time(6000 + seed);
  f.width = 640;
  f.height = 480;
  f.encoding = "rgb8";
  f.data.resize(640 * 480 * 3);
  for (std::size_t i = 0; i < f.data.size(); ++i) {
    f.data[i] = static_cast<std::uint8_t>((i * 31 + seed) & 0xFF);
  }
  return f;
}

template <>
wisdom::CameraDetections Sample<wisdom::CameraDetections>(int seed) {
  wisdom::CameraDetections d;
  d.sequence = 16 + seed;
  d.stamp = Time(7000 + seed);
  d.detections = {{wisdom::DetectionKind::kBall, 2.5, 0.25, 0.9},
                  {wisdom::DetectionKind::kObstacle, 4.0, -1.0, 0.7},
                  {wisdom::DetectionKind::kLinePoint, 1.0 * seed, 3.0, 0.5}};
  return d;
}

template <>
comms::SimClockTick Sample<comms::SimClockTick>(int seed) {
  return {17u + static_cast<unsigned>(seed), Time(8000 + seed), 52.5, seed % 2 == 0};
}

template <>
comms::GroundTruth Sample<comms::GroundTruth>(int seed) {
  comms::GroundTruth g;
  g.step = 18 + seed;
  g.sim_time = Time(9000 + seed);
  g.robots = {{"cyan", 1, {1.0, 2.0, 0.5}, {0.1, 0.2}, 0.3},
              {"magenta", 2, {-1.0, -2.0, -0.5}, {-0.1, -0.2}, -0.3 * seed}};
  g.ball.position = {1.0, -1.0, 0.11};
  g.ball.velocity = {2.0, 0.5, 0.0};
  g.ball.held_by_team = "cyan";
  g.ball.held_by_robot = 1;
  return g;
}

template <>
comms::SimTickDone Sample<comms::SimTickDone>(int seed) {
  return {Time(20'000'000 + seed), 7u + static_cast<unsigned>(seed)};
}

template <>
comms::BallPlacement Sample<comms::BallPlacement>(int seed) {
  return {5u + static_cast<unsigned>(seed), Time(9500 + seed), {-2.5, 1.25 * seed}};
}

template <>
wisdom::NetStateMessage Sample<wisdom::NetStateMessage>(int seed) {
  wisdom::NetStateMessage m;
  m.team = "cyan";
  m.robot = 2 + seed;
  m.sequence_number = 40 + seed;
  m.stamp = Time(7000 + seed);
  m.tick = 300 + seed;
  m.nets = {{"TacticBase", "TacticBase", {{"RoleAttacker", 1}}, 0, {"t_attack"}, 0},
            {"TacticBase/RoleAttacker",
             "RoleAttacker",
             {{"p1", 1}, {"not.HasBall", 2}},
             3,
             {"t1", "t2"},
             4 + static_cast<std::uint32_t>(seed)}};
  return m;
}

}  // namespace petrel::testing
