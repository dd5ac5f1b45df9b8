#pragma once
// State's insides, visible to sim's sources only.

#include <Eigen/Core>
#include <array>
#include <random>
#include <vector>

#include "model_impl.h"
#include "petrel/sim/simulation.h"
#include "petrel/sim/state.h"

namespace petrel::sim {

// Device state of one robot.
struct RobotDevices {
  std::array<double, 3> wheel_command{};  // set points [rad/s]
  std::array<double, 3> wheel_angle{};    // integrated wheel rotation [rad]
  double gyro_bias = 0.0;                 // [rad/s]
  bool handler_engaged = false;
  double drum_rad_s = 0.0;
  double next_kick_time = 0.0;  // the kicker is charged again at this time [s]
  double battery_j = 0.0;       // energy left in the drive battery [J]
};

class State::Impl {
 public:
  const Model* model = nullptr;
  internal::MjDataPtr data;
  std::vector<RobotDevices> robots;
  int ball_holder = -1;        // robot index, or -1
  double no_grab_until = 0.0;  // after a kick or a loss, nobody grabs until then [s]
  int no_grab_robot = -1;      // ... this robot (or everybody if -1)
  std::uint64_t steps = 0;
  std::mt19937_64 rng;
  std::vector<WorldEvent> events;

  void Record(WorldEvent::Kind kind, int robot) { events.push_back({kind, data->time, robot}); }
};

namespace internal {

// Checks that @p state belongs to @p model. @throws std::invalid_argument otherwise.
State::Impl& Checked(const Model& model, State* state);
const State::Impl& Checked(const Model& model, const State& state);
// @throws std::out_of_range if @p robot is not a robot index of @p model.
void CheckRobot(const Model& model, int robot);

// Wheel-speed matrix of the base: wheel surface speeds = J * (vx, vy, wz) in the robot frame.
Eigen::Matrix3d WheelJacobian(const RobotSpec& spec);

// Body twist (vx, vy, wz) of robot @p robot in its own frame, from MuJoCo's velocities.
Eigen::Vector3d BodyTwist(const Model::Impl& m, const mjData& d, int robot);

// Ball handlers before the physics step: grab, hold (applying forces) or lose the ball.
void UpdateBallHandlers(const Model& model, State::Impl* s);

}  // namespace internal
}  // namespace petrel::sim
