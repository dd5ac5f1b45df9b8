#pragma once
/// @file
/// Topics of the simulated world itself: its clock and its ground truth. Ground
/// truth is for tests and evaluation only; robot logic never subscribes to it.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "petrel/wisdom/clock.h"
#include "petrel/wisdom/geometry.h"

namespace petrel::comms {

/// The simulator's clock, published every step (or every few steps).
struct SimClockTick {
  std::uint64_t step = 0;
  wisdom::Time sim_time{0};
  double real_time_factor = 0.0;  ///< measured sim seconds per wall second
  bool paused = false;
  friend bool operator==(const SimClockTick& a, const SimClockTick& b) {
    return a.step == b.step && a.sim_time == b.sim_time &&
           a.real_time_factor == b.real_time_factor && a.paused == b.paused;
  }
};

/// A robot's word to the simulator that it is done with sim time @c sim_time:
/// it has ticked at that time if a tick was due, and sent what that tick
/// commands. simworld's lockstep gate (docs/sim.md) steps on only when every
/// robot is done; written in the robot's own device partition.
struct SimTickDone {
  wisdom::Time sim_time{0};
  std::uint64_t ticks = 0;  ///< the robot's control ticks so far
  friend bool operator==(const SimTickDone& a, const SimTickDone& b) {
    return a.sim_time == b.sim_time && a.ticks == b.ticks;
  }
};

/// True state of one robot.
struct BodyTruth {
  std::string team;
  int robot = 0;
  wisdom::Pose2D pose;
  wisdom::Vec2 velocity;
  double angular_velocity = 0.0;
  friend bool operator==(const BodyTruth& a, const BodyTruth& b) {
    return a.team == b.team && a.robot == b.robot && a.pose == b.pose && a.velocity == b.velocity &&
           a.angular_velocity == b.angular_velocity;
  }
};

/// True state of the ball.
struct BallTruth {
  std::array<double, 3> position{};  ///< [m], z up
  std::array<double, 3> velocity{};  ///< [m/s]
  std::string held_by_team;          ///< empty when free
  int held_by_robot = -1;            ///< -1 when free
  friend bool operator==(const BallTruth& a, const BallTruth& b) {
    return a.position == b.position && a.velocity == b.velocity &&
           a.held_by_team == b.held_by_team && a.held_by_robot == b.held_by_robot;
  }
};

/// The referee's request to the simulator: put the ball at rest on a spot (a
/// set piece, a dropped ball). Written by the automatic referee, read by simworld.
struct BallPlacement {
  std::uint64_t sequence_number = 0;
  wisdom::Time stamp{0};  ///< the referee's time of the request (sim time)
  wisdom::Vec2 position;  ///< world frame (the first team's field frame) [m]
  friend bool operator==(const BallPlacement& a, const BallPlacement& b) {
    return a.sequence_number == b.sequence_number && a.stamp == b.stamp && a.position == b.position;
  }
};

/// At most this many robots travel in one GroundTruth.
inline constexpr std::size_t kMaxTruthBodies = 16;

/// Everything the world knows, at one step.
struct GroundTruth {
  std::uint64_t step = 0;
  wisdom::Time sim_time{0};
  std::vector<BodyTruth> robots;
  BallTruth ball;
  friend bool operator==(const GroundTruth& a, const GroundTruth& b) {
    return a.step == b.step && a.sim_time == b.sim_time && a.robots == b.robots && a.ball == b.ball;
  }
};

}  // namespace petrel::comms
