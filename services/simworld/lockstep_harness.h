#pragma once
/// @file
/// The world server and every robot's atlas runtime in one process, over real
/// DDS on loopback, advanced in lockstep on the sim clock: deterministic runs
/// of whole robots for tests and benchmarks. Each robot has its own
/// participant and talks to the world only through its device topics, exactly
/// as a robot process would.

#include <functional>
#include <memory>
#include <vector>

#include "match_watch.h"
#include "petrel/atlas/action_library.h"
#include "petrel/atlas/camera_model.h"
#include "petrel/atlas/dds_devices.h"
#include "petrel/atlas/robot_runtime.h"
#include "petrel/atlas/vision.h"
#include "world_server.h"

namespace petrel::simworld {

/// The camera model atlas needs for the sim's rig.
atlas::PanoramicCameraParams CameraParamsOf(const sim::CameraRigSpec& rig);
/// A robot configuration matching the simulated robot of @p spec: base
/// geometry, encoder resolution, hold distance, kicker speed, radius.
atlas::RobotConfig RobotConfigOf(const sim::WorldSpec& spec, const sim::RobotHandle& robot);

class LockstepHarness {
 public:
  /// Builds the world of @p config and one runtime per robot of its spec, and
  /// waits (real time) for DDS discovery. @throws std::runtime_error if the
  /// endpoints do not match within 10 s.
  explicit LockstepHarness(const WorldServerConfig& config, double control_period = 0.02);
  ~LockstepHarness();

  /// Advances the sim by @p seconds, ticking every robot every control period.
  void Advance(double seconds);
  /// Advances until @p done() or @p timeout sim seconds; true if done() held.
  bool AdvanceUntil(const std::function<bool()>& done, double timeout);

  WorldServer& world() { return *world_; }
  int num_robots() const { return static_cast<int>(robots_.size()); }
  atlas::RobotRuntime& robot(int index);
  /// Role, set piece, partner and pass of robot @p index from now on
  /// (teammates' WorldInfo is filled in every tick).
  void SetInputs(int index, const atlas::TeamInputs& inputs);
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
  std::unique_ptr<WorldServer> world_;
  atlas::ActionLibrary library_;
  std::vector<std::unique_ptr<Robot>> robots_;
  double control_period_;
  double next_control_ = 0.0;
};

}  // namespace petrel::simworld
