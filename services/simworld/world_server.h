#pragma once
/// @file
/// The simulated world on the bus: steps the MuJoCo world with a fixed
/// timestep and, for every robot, serves the device topics of a real robot
/// (wheel, kicker and ball-handler commands in; encoders, gyro and camera out),
/// plus the world's clock and ground truth. Used by the simworld executable,
/// the multi-robot tests and the benchmarks.

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "petrel/comms/participant.h"
#include "petrel/comms/wakeup.h"
#include "petrel/sim/model.h"
#include "petrel/sim/renderer.h"
#include "petrel/sim/simulation.h"
#include "petrel/sim/state.h"
#include "petrel/sim/synthetic_camera.h"

namespace petrel::simworld {

/// What the robots' cameras deliver.
enum class CameraMode {
  kNone,       ///< no camera topics
  kSynthetic,  ///< CameraDetections projected from the world (sim::SyntheticCamera)
  kRendered,   ///< CameraFrame images rendered through EGL (sim::Renderer)
};
/// "none", "synthetic", "rendered"; @throws std::invalid_argument otherwise.
CameraMode ParseCameraMode(const std::string& name);

struct WorldServerConfig {
  sim::WorldSpec spec;
  comms::ParticipantConfig participant;  ///< the world's participant (domain, transport)
  CameraMode camera = CameraMode::kSynthetic;
  double sensor_period = 0.01;        ///< encoders, gyro and clock [s]
  double camera_period = 1.0 / 30.0;  ///< camera frames or detections [s]
  double truth_period = 0.02;         ///< ground truth [s]
  double command_timeout = 0.5;       ///< motor boards stop without commands this long [s]
  sim::SyntheticCameraSpec synthetic;
  /// The lockstep gate: the world does not step past a clock tick's time +
  /// lockstep_slack until every robot said it is done with that time
  /// (SimTickDone), so robots keep their control rate however fast the world
  /// runs. Real-time limits keep a missing robot from stopping the world:
  /// one never heard is waited for lockstep_wait_s from the start, one that
  /// stops answering lockstep_stall_s, one whose process is gone not at all.
  bool lockstep = false;
  double lockstep_slack = 0.0;    ///< sim seconds the world may run ahead of a tick
  double lockstep_wait_s = 60.0;  ///< real seconds to wait for a robot's first answer
  double lockstep_stall_s = 2.0;  ///< real seconds to wait for a robot that answered before
  /// The teams whose robots the gate waits for (empty: every team). Robots of
  /// other teams have no process (bodies that stand, e.g. opponents of the
  /// thesis' Test03) and are not waited for.
  std::vector<std::string> lockstep_teams;
};

/// Running averages of where the time goes.
struct WorldServerStats {
  std::uint64_t steps = 0;
  double physics_s = 0.0;  ///< wall time in sim::Step
  double io_s = 0.0;       ///< wall time taking commands and publishing
  std::uint64_t frames = 0;
  double frame_s = 0.0;                  ///< wall time rendering or synthesising camera output
  std::uint64_t ball_placements = 0;     ///< BallPlacement requests carried out
  std::uint64_t placements_refused = 0;  ///< requests off the floor (reported once)
  double gate_wait_s = 0.0;              ///< wall time waiting for robots (lockstep)
  std::uint64_t gate_waits = 0;          ///< clock ticks the gate waited on
  std::uint64_t gate_skipped = 0;        ///< robots the gate stopped waiting for (each once)
  /// Lockstep: sim time and wall time since the start when the last robot's
  /// process went (the end of the game; -1 while any is there).
  double robots_gone_t_s = -1.0, robots_gone_wall_s = -1.0;
};

/// The world service. Single-threaded: call Step from one thread. The ball
/// moves only by physics and by the referee's BallPlacement requests (a
/// referee puts it on each set piece's spot): the world never puts it back
/// by itself.
class WorldServer {
 public:
  /// Builds the world and its endpoints. @throws sim::SimError or
  /// comms::CommsError.
  explicit WorldServer(const WorldServerConfig& config);
  ~WorldServer();
  WorldServer(const WorldServer&) = delete;
  WorldServer& operator=(const WorldServer&) = delete;

  /// Applies the robots' newest commands, advances the world by one timestep
  /// and publishes what is due (at the end of the step, stamped with its time).
  void Step();
  /// Steps until the sim time has advanced by @p seconds; with @p real_time_factor
  /// > 0 it paces itself to that many sim seconds per wall second (at most:
  /// the lockstep gate may hold it back).
  void Run(double seconds, double real_time_factor = 0.0);

  /// Sim time [s].
  double time() const { return state_->time(); }
  const sim::Model& model() const { return *model_; }
  sim::State& state() { return *state_; }
  const WorldServerConfig& config() const { return config_; }
  const WorldServerStats& stats() const { return stats_; }
  comms::Participant& participant() { return *participant_; }

  /// Hook for the benchmarks: called with each rendered frame (rendered mode).
  /// Nullable: nullptr removes it.
  void set_frame_hook(std::function<void(int robot, const wisdom::CameraFrame&)> hook) {
    frame_hook_ = std::move(hook);
  }
  /// Waits (real time, for discovery) until every robot's command writers and
  /// sensor readers have matched the world's endpoints. True if all matched.
  bool WaitForRobots(std::chrono::milliseconds timeout);

 private:
  struct Robot;
  void TakeCommands();
  void Publish();
  // Lockstep: waits until the world may step on (every robot done with the
  // clock ticks it must not outrun).
  void Gate();
  bool RobotsDone(wisdom::Time tick);

  WorldServerConfig config_;
  std::shared_ptr<const sim::Model> model_;
  std::unique_ptr<sim::State> state_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<comms::Participant> participant_;
  std::vector<std::unique_ptr<Robot>> robots_;
  std::unique_ptr<comms::Writer<comms::SimClockTick>> clock_writer_;
  std::unique_ptr<comms::Writer<comms::GroundTruth>> truth_writer_;
  std::unique_ptr<comms::Reader<comms::BallPlacement>> placement_reader_;
  std::vector<comms::BallPlacement> placements_;
  std::vector<sim::KickOrder> kick_orders_;  // the step's kicks (TakeCommands)
  comms::SimClockTick last_tick_;
  std::chrono::steady_clock::time_point last_tick_wall_;
  std::deque<wisdom::Time> ungated_;  // clock ticks published, not yet answered by every robot
  comms::Wakeup gate_wakeup_;
  double next_sensor_ = 0.0, next_camera_ = 0.0, next_truth_ = 0.0;
  WorldServerStats stats_;
  std::chrono::steady_clock::time_point started_;
  std::function<void(int, const wisdom::CameraFrame&)> frame_hook_;
  sim::Image image_;
};

}  // namespace petrel::simworld
