#pragma once
/// @file
/// The world server and every simulated robot in one process, over real DDS
/// on loopback, advanced in lockstep on the sim clock: deterministic runs of
/// whole robots for tests and benchmarks. Each robot is a robot::Robot (the
/// composition petrel-robot runs) with its own participant, talking to the
/// world only through its device topics, exactly as a robot process would;
/// teammates talk through a robot::LocalTeamNetwork per team. A robot runs the
/// team's nets, or (commanded mode, the default) the action a test commands.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "petrel/atlas/camera_model.h"
#include "petrel/atlas/dds_devices.h"
#include "petrel/atlas/vision.h"
#include "petrel/robot/local_team_network.h"
#include "petrel/robot/robot.h"
#include "sim_to_atlas.h"
#include "team_frame.h"
#include "world_server.h"

namespace petrel::simworld {

/// A body configuration matching the simulated robot of @p spec: base
/// geometry, encoder resolution, hold distance, kicker speed, radius, start.
atlas::BodyConfig BodyConfigOf(const sim::WorldSpec& spec, const sim::RobotHandle& robot);

struct LockstepOptions {
  double control_period = 0.02;  ///< [s] of sim time between control ticks
  /// Run the team's nets (robot.yaml, keeper.yaml in this folder); empty: the
  /// robots run what Robot::Command() says.
  std::string nets;
  int goalkeeper = -1;  ///< the keeper's number in every team (runs keeper.yaml); -1: none
  robot::LocalNetworkParams network;  ///< each team's network
};

class LockstepHarness {
 public:
  /// Builds the world of @p config and one Robot per robot of its spec, and
  /// waits (real time) for DDS discovery. @throws std::runtime_error if the
  /// endpoints do not match within 10 s; cortex::LoadError for nets that do
  /// not load.
  explicit LockstepHarness(const WorldServerConfig& config, const LockstepOptions& options = {});
  ~LockstepHarness();

  /// Advances the sim by @p seconds, ticking every robot every control period.
  void Advance(double seconds);
  /// Advances until @p done() or @p timeout sim seconds; true if done() held.
  bool AdvanceUntil(const std::function<bool()>& done, double timeout);

  WorldServer& world() { return *world_; }
  int num_robots() const { return static_cast<int>(robots_.size()); }
  robot::Robot& robot(int index);
  /// The referee box: @p command reaches every robot of both teams at its next tick.
  void Referee(const wisdom::RefereeCommand& command);
  /// True pose of robot @p index in its own team's field frame.
  wisdom::Pose2D TruePose(int index) const;
  /// True ball position in robot @p index's team frame.
  wisdom::Vec2 TrueBall(int index) const;
  /// Robot index of robot @p number of team @p team (0 or 1).
  int IndexOf(int team_index, int number) const;
  /// Places robot @p index at @p pose (its team frame) in the world and resets
  /// its localization there.
  void PlaceRobot(int index, const wisdom::Pose2D& pose);
  /// Places the ball at @p p (robot @p frame_of's team frame) with velocity @p v.
  void PlaceBall(const wisdom::Vec2& p, const wisdom::Vec2& v = {}, int frame_of = 0);

 private:
  struct Robot;
  LockstepOptions options_;
  wisdom::ManualClock clock_;
  std::unique_ptr<WorldServer> world_;
  std::vector<std::unique_ptr<robot::LocalTeamNetwork>> networks_;  // per team
  std::vector<std::unique_ptr<Robot>> robots_;
  double next_control_ = 0.0;
};

}  // namespace petrel::simworld
